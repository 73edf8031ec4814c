#!/usr/bin/env bash
# The sanitizer stage of CI (.ci/run runs it after scripts/test.sh), in one
# clang build folder with AddressSanitizer + UndefinedBehaviorSanitizer at -O1:
#  1. the engine core (scene model, reader and writer, loads, vertical
#     equilibrium, self-weight, supports) and its test programs (tests/core/),
#     built and run; any sanitizer report fails the stage;
#  2. a short libFuzzer run of the scene reader (scripts/fuzz.sh) from the same
#     folder, seeded from examples/ and tests/data/ and the regressions.
# The core is compiled once for both (the fuzzer's coverage instrumentation is
# harmless in the tests). Left out for CI's 20-minute budget: the module
# libraries (power, processing, bestfit, fields, remeshing, blocks, stability,
# tna, compas), the CLI and the viewer, whose sanitized build alone takes far
# longer than the budget leaves (docs/testing.md has the figures); the full set
# builds in a folder configured as below with VOUSSOIR_BUILD_TESTS=ON and
# every target.
#   usage: scripts/sanitize.sh [BUILD_DIR [FUZZ_SECONDS]]   (defaults: ./build-sanitize, 30)
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-$ROOT/build-sanitize}
FUZZ_SECONDS=${2:-30}
# clang, its sanitizer runtimes and libFuzzer are Debian packages of the one
# install script; it does nothing when they are there.
bash "$ROOT/scripts/install-deps.sh"
start=$(date +%s)
[ -f "$BUILD/build.ninja" ] || CC=clang CXX=clang++ cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" \
  -DVOUSSOIR_FUZZ=ON -DVOUSSOIR_BUILD_TESTS=ON -DVOUSSOIR_BUILD_BENCHMARKS=OFF >/dev/null
TESTS=()
for source in "$ROOT"/tests/core/test_*.cpp; do TESTS+=("$(basename "$source" .cpp)"); done
targets=(--target fuzz_scene_reader)
for t in "${TESTS[@]}"; do targets+=(--target "$t"); done
cmake --build "$BUILD" -j"$(nproc)" "${targets[@]}" >"$BUILD/build-log.txt" || { tail -40 "$BUILD/build-log.txt" >&2; exit 1; }
echo "sanitize: built the core, ${#TESTS[@]} test programs and fuzz_scene_reader in $(( $(date +%s) - start )) s"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for t in "${TESTS[@]}"; do
  ( cd "$ROOT" && "$BUILD/bin/$t" --gtest_brief=1 ) > "$BUILD/$t.log" 2>&1 ||
    { tail -40 "$BUILD/$t.log" >&2; echo "sanitize: $t failed" >&2; exit 1; }
  echo "sanitize: $t passed, no sanitizer report"
done
HARNESSES=fuzz_scene_reader bash "$ROOT/scripts/fuzz.sh" "$FUZZ_SECONDS" "$BUILD" "$BUILD/fuzz"
echo "sanitize: done in $(( $(date +%s) - start )) s"
