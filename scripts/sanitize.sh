#!/usr/bin/env bash
# The sanitizer stage of the tests (.ci/run through scripts/test.sh):
#  1. the engine core (scene model, reader and writer, loads, vertical
#     equilibrium) and its tests (tests/core/) built with AddressSanitizer and
#     UndefinedBehaviorSanitizer (GCC) and run;
#  2. a short libFuzzer run of the scene reader (clang, the same sanitizers;
#     scripts/fuzz.sh), seeded from examples/ and tests/data/.
# Left out for the time budget (the whole build twice would not fit in CI's
# 20 minutes): the module libraries (power, processing, bestfit, fields,
# remeshing, blocks, stability), the CLI and the viewer; run them with
# `cmake -DVOUSSOIR_SANITIZE=ON` in a folder of their own.
#   usage: scripts/sanitize.sh [BUILD_DIR [FUZZ_SECONDS]]   (defaults: ./build-sanitize, 20)
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-$ROOT/build-sanitize}
FUZZ_SECONDS=${2:-20}
TESTS=(test_network test_scene_io test_vertex_loads test_vertical_equilibrium)
[ -f "$BUILD/build.ninja" ] || cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS=-O1 \
  -DVOUSSOIR_SANITIZE=ON -DVOUSSOIR_BUILD_BENCHMARKS=OFF >/dev/null
targets=()
for t in "${TESTS[@]}"; do targets+=(--target "$t"); done
cmake --build "$BUILD" -j"$(nproc)" "${targets[@]}"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for t in "${TESTS[@]}"; do
  "$BUILD/bin/$t" --gtest_brief=1 > "$BUILD/$t.log" 2>&1 || { tail -40 "$BUILD/$t.log" >&2; echo "sanitize: $t failed" >&2; exit 1; }
  echo "sanitize: $t passed, no sanitizer report"
done
HARNESSES=fuzz_scene_reader bash "$ROOT/scripts/fuzz.sh" "$FUZZ_SECONDS" "$BUILD-fuzz" "$BUILD/fuzz"
