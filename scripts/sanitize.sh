#!/usr/bin/env bash
# The sanitizer stage of CI (.ci/run runs it after scripts/test.sh), in one
# clang build folder with AddressSanitizer + UndefinedBehaviorSanitizer at -O1
# (-gline-tables-only: file and line in reports at a fraction of -g's cost),
# the engine libraries in unity batches (VOUSSOIR_UNITY_BUILD: about half the
# CPU of compiling them file by file under the sanitizers; docs/testing.md).
# Any sanitizer report fails the stage.
#
# SANITIZE_SCOPE=ci (the default, what .ci/run runs):
#  1. builds the engine core, its test programs (tests/core/) and the harnesses
#     of the scene reader, the target readers (voussoir_bestfit and
#     voussoir_power: OBJ/PLY/OFF/PNG and formulas) and the COMPAS reader
#     (voussoir_compas);
#  2. runs the core's test programs;
#  3. a short libFuzzer run of the scene and COMPAS readers (scripts/fuzz.sh),
#     seeded from examples/ and tests/data/ and the regressions, and the target
#     readers' harness once over its regression inputs.
# SANITIZE_SCOPE=all adds every other module library, the `voussoir`
# executable and fuzz_commands, and runs the command-line test programs of the
# ordinary build (tests/cli/ and tests/test_*.cpp, built by scripts/test.sh in
# ORDINARY_BUILD) against the sanitized `voussoir` (VOUSSOIR_TEST_BINARY):
# every command end to end through every module. It is left out of CI for the
# 20-minute budget: its build is about 600 s of wall time even in unity
# batches (docs/testing.md has the figures), which with the ordinary build and
# tests (540-680 s) passes the ~1,000 s CI is kept under. Left out too: the
# modules' own unit test programs and the viewer (the same folder builds them:
# `cmake --build BUILD_DIR --target test_NAME`).
# The engine is compiled once for all (the fuzzer's coverage instrumentation
# is harmless in the tests).
#   usage: scripts/sanitize.sh [BUILD_DIR [FUZZ_SECONDS_EACH [ORDINARY_BUILD]]]
#   defaults: ./build-sanitize, 20, ./build
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-$ROOT/build-sanitize}
FUZZ_SECONDS=${2:-20}
ORDINARY=${3:-$ROOT/build}
SCOPE=${SANITIZE_SCOPE:-ci}
# clang, its sanitizer runtimes and libFuzzer are Debian packages of the one
# install script; it does nothing when they are there.
bash "$ROOT/scripts/install-deps.sh"
start=$(date +%s)
[ -f "$BUILD/build.ninja" ] || CC=clang CXX=clang++ cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" \
  -DVOUSSOIR_FUZZ=ON -DVOUSSOIR_BUILD_TESTS=ON -DVOUSSOIR_BUILD_BENCHMARKS=OFF -DVOUSSOIR_UNITY_BUILD=ON >/dev/null
TESTS=()
for source in "$ROOT"/tests/core/test_*.cpp; do TESTS+=("$(basename "$source" .cpp)"); done
HARNESSES="fuzz_scene_reader fuzz_target_readers fuzz_compas_reader"
CLI_TESTS=()
if [ "$SCOPE" = all ]; then
  HARNESSES="$HARNESSES fuzz_commands"
  for source in "$ROOT"/tests/cli/test_*.cpp "$ROOT"/tests/test_*.cpp; do
    name=$(basename "$source" .cpp)
    [ -x "$ORDINARY/bin/$name" ] || { echo "sanitize: $ORDINARY/bin/$name is missing: run scripts/test.sh first" >&2; exit 1; }
    CLI_TESTS+=("$name")
  done
fi
targets=()
for t in "${TESTS[@]}" $HARNESSES; do targets+=(--target "$t"); done
[ "$SCOPE" = all ] && targets+=(--target voussoir)
cmake --build "$BUILD" -j"$(nproc)" "${targets[@]}" >"$BUILD/build-log.txt" || { tail -40 "$BUILD/build-log.txt" >&2; exit 1; }
echo "sanitize ($SCOPE): built ${#TESTS[@]} core test programs, $HARNESSES$([ "$SCOPE" = all ] && echo " and voussoir") in $(( $(date +%s) - start )) s"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for t in "${TESTS[@]}"; do
  ( cd "$ROOT" && "$BUILD/bin/$t" --gtest_brief=1 ) > "$BUILD/$t.log" 2>&1 ||
    { tail -40 "$BUILD/$t.log" >&2; echo "sanitize: $t failed" >&2; exit 1; }
done
echo "sanitize: ${#TESTS[@]} core test programs passed, no sanitizer report ($(( $(date +%s) - start )) s)"
if [ "$SCOPE" = all ]; then
  # Two programs at a time, each voussoir run sanitized: a report aborts that
  # run, which its test sees as a crash or a wrong output.
  cli_start=$(date +%s)
  failed=$(printf '%s\n' "${CLI_TESTS[@]}" | VOUSSOIR_TEST_BINARY="$BUILD/bin/voussoir" \
    LSAN_OPTIONS="suppressions=$ROOT/scripts/lsan-suppressions.txt" xargs -P "$(nproc)" -I{} sh -c \
    'cd "$1/tests" && "$1/bin/$2" --gtest_brief=1 > "$3/$2.log" 2>&1 || echo "$2"' _ "$ORDINARY" {} "$BUILD")
  for t in $failed; do tail -40 "$BUILD/$t.log" >&2; echo "sanitize: $t failed against the sanitized voussoir" >&2; done
  [ -z "$failed" ] || exit 1
  echo "sanitize: ${#CLI_TESTS[@]} command-line test programs passed against the sanitized voussoir in $(( $(date +%s) - cli_start )) s"
fi
[ "$SCOPE" = all ] || echo "sanitize: command-line test programs under the sanitizers: none in CI (the budget; SANITIZE_SCOPE=all runs all of them, docs/testing.md)"
# The target readers run once over their regression inputs (a fixed set)
# rather than fuzzed: after a 300 s clean run, a 3 s run found an OpenMesh
# OFF reservation of 17 GB (docs/testing.md); OpenMesh's readers may hold
# more, which would fail CI runs at random until fixed.
FUZZED="$HARNESSES"
if [ "$SCOPE" = ci ]; then
  FUZZED=${FUZZED/fuzz_target_readers /}
  "$BUILD/bin/fuzz_target_readers" "$ROOT"/tests/fuzz/regressions/target_readers/* > "$BUILD/target_readers_regressions.log" 2>&1 ||
    { tail -40 "$BUILD/target_readers_regressions.log" >&2; echo "sanitize: fuzz_target_readers failed on a regression input" >&2; exit 1; }
  echo "sanitize: fuzz_target_readers ran its regression inputs, no sanitizer report"
fi
HARNESSES="$FUZZED" SKIP_BUILD=1 bash "$ROOT/scripts/fuzz.sh" "$FUZZ_SECONDS" "$BUILD" "$BUILD/fuzz"
echo "sanitize: done in $(( $(date +%s) - start )) s"
