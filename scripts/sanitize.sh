#!/usr/bin/env bash
# The sanitizer stage of CI (.ci/run builds it beside scripts/test.sh's tests,
# then runs it), in one clang build folder with AddressSanitizer +
# UndefinedBehaviorSanitizer at -O1 (-gline-tables-only: file and line in
# reports at a fraction of -g's cost; UBSan not in the header-only libraries'
# templates: third_party/sanitizer-ignorelist.txt), the engine libraries in unity batches
# (VOUSSOIR_UNITY_BUILD: about half the CPU of compiling them file by file under
# the sanitizers; docs/testing.md). Any sanitizer report fails the stage.
#
# SANITIZE_SCOPE=ci (this script's default):
#  1. builds every engine library, the `voussoir` executable, the core's test
#     program (tests_core: tests/core/) and the harnesses of the scene reader, the target
#     readers (OBJ/PLY/OFF/PNG and formulas) and the COMPAS reader;
#  2. runs the core's tests;
#  3. runs the command-line test programs of the ordinary build (tests/cli/ and
#     tests/test_*.cpp, built by scripts/test.sh in ORDINARY_BUILD) named in
#     CI_CLI_TESTS below against the sanitized `voussoir` (VOUSSOIR_TEST_BINARY):
#     every command end to end through every module;
#  4. a short libFuzzer run of the scene and COMPAS readers (scripts/fuzz.sh,
#     side by side), seeded from examples/ and tests/data/ and the regressions,
#     and the target readers' harness once over its regression inputs.
# SANITIZE_SCOPE=core is the stage without 3 and without `voussoir`, for a
# budget that cannot hold 3: .ci/run's (docs/testing.md).
# SANITIZE_SCOPE=all adds fuzz_commands and runs every command-line test
# program. Left out of all: the other modules' unit test programs and the viewer
# window (the same folder builds them: `cmake --build BUILD_DIR --target tests_FOLDER`).
# The engine is compiled once for all (the fuzzer's coverage instrumentation
# is harmless in the tests). The ci and core scopes fuzz the readers only, so the
# folder is configured with VOUSSOIR_FUZZ_SCOPE=readers: coverage on the readers'
# libraries only, and the code whose run time the tests hardly see at -O0 (the
# root CMakeLists.txt says which); SANITIZE_SCOPE=all reconfigures it `all`.
# SANITIZE_STEPS=build stops after the build; SANITIZE_STEPS=run runs the tests
# and the fuzzing of a folder built so.
#   usage: scripts/sanitize.sh [BUILD_DIR [FUZZ_SECONDS_EACH [ORDINARY_BUILD]]]
#   defaults: ./build-sanitize, 20, ./build
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-$ROOT/build-sanitize}
FUZZ_SECONDS=${2:-20}
ORDINARY=${3:-$ROOT/build}
SCOPE=${SANITIZE_SCOPE:-ci}
STEPS=${SANITIZE_STEPS:-all}
case "$STEPS" in build|run|all) ;; *) echo "sanitize: SANITIZE_STEPS is build, run or all, not '$STEPS'" >&2; exit 1 ;; esac
FUZZ_SCOPE=readers
[ "$SCOPE" != all ] || FUZZ_SCOPE=all
# clang, its sanitizer runtimes and libFuzzer are Debian packages of the one
# install script; it does nothing when they are there.
[ "$STEPS" = run ] || bash "$ROOT/scripts/install-deps.sh"
start=$(date +%s)
if [ ! -f "$BUILD/build.ninja" ]; then
  CC=clang CXX=clang++ cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" \
    -DVOUSSOIR_FUZZ=ON -DVOUSSOIR_FUZZ_SCOPE=$FUZZ_SCOPE -DVOUSSOIR_BUILD_TESTS=ON -DVOUSSOIR_BUILD_BENCHMARKS=OFF \
    -DVOUSSOIR_UNITY_BUILD=ON >/dev/null
elif ! grep -qx "VOUSSOIR_FUZZ_SCOPE:STRING=$FUZZ_SCOPE" "$BUILD/CMakeCache.txt"; then
  cmake "$BUILD" -DVOUSSOIR_FUZZ_SCOPE=$FUZZ_SCOPE >/dev/null
fi
TESTS=(tests_core)  # tests/core/test_*.cpp, one program
HARNESSES="fuzz_scene_reader fuzz_target_readers fuzz_compas_reader"
# The command-line test programs SANITIZE_SCOPE=ci runs against the sanitized voussoir, the
# slowest first (one per core); PROGRAM:FILTER runs a GoogleTest filter's
# cases only. What is left out, and why (seconds under the sanitizers), is
# CI_CLI_LEFT_OUT, printed by the stage; docs/testing.md has the figures.
CI_CLI_TESTS=${CI_CLI_TESTS:-test_viewer_render test_cli_faults:-Faults.InputRemovedDuringARunDoesNotAffectIt \
  test_cli_blocks test_cli_bestfit:DescentStop.* test_cli_hostile_input test_fuzz_regressions test_cli_compas \
  test_cli_weights_from_reciprocal test_cli_scene_fields test_cli_tna test_cli_fit_weights test_cli_processing \
  test_cli_equilibrium test_cli_stability test_cli_export test_cli_from_weights}
CI_CLI_LEFT_OUT="test_cli_bestfit but its DescentStop case (4 cases, 141 s: best-fit runs about 90x slower than in
Release), Faults.InputRemovedDuringARunDoesNotAffectIt (a whole best-fit run, 156 s), test_weight_fit_bestfit_examples
(ten best-fit runs); and test_paper_gradient_descent, test_reachable_targets, test_settle_loads, which run in process,
never start voussoir"
CLI_TESTS=()
case "$SCOPE" in
  all)
    HARNESSES="$HARNESSES fuzz_commands"
    for source in "$ROOT"/tests/cli/test_*.cpp "$ROOT"/tests/test_*.cpp; do CLI_TESTS+=("$(basename "$source" .cpp)"); done ;;
  ci) read -r -a CLI_TESTS <<<"$CI_CLI_TESTS" ;;
  core) ;;
  *) echo "sanitize: SANITIZE_SCOPE is ci, core or all, not '$SCOPE'" >&2; exit 1 ;;
esac
for entry in "${CLI_TESTS[@]}"; do
  [ -x "$ORDINARY/bin/${entry%%:*}" ] || { echo "sanitize: $ORDINARY/bin/${entry%%:*} is missing: run scripts/test.sh first" >&2; exit 1; }
done
if [ "$STEPS" != run ]; then
  targets=()
  for t in "${TESTS[@]}" $HARNESSES; do targets+=(--target "$t"); done
  [ "$SCOPE" = core ] || targets+=(--target voussoir)
  cmake --build "$BUILD" -j"$(nproc)" "${targets[@]}" >"$BUILD/build-log.txt" || { tail -40 "$BUILD/build-log.txt" >&2; exit 1; }
  echo "sanitize ($SCOPE): built the core tests (${TESTS[*]}), $HARNESSES$([ "$SCOPE" = core ] || echo " and voussoir") in $(( $(date +%s) - start )) s"
fi
[ "$STEPS" != build ] || exit 0
# handle_sigbus stays at ASan's default (1): with 2 ASan would take SIGBUS away from the handler for files
# truncated while mapped (core/mapped_file.cpp), and the tests of that case would end the process.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for t in "${TESTS[@]}"; do
  ( cd "$ROOT" && "$BUILD/bin/$t" --gtest_brief=1 ) > "$BUILD/$t.log" 2>&1 ||
    { tail -40 "$BUILD/$t.log" >&2; echo "sanitize: $t failed" >&2; exit 1; }
done
echo "sanitize: the core tests (${TESTS[*]}) passed, no sanitizer report ($(( $(date +%s) - start )) s)"
if [ ${#CLI_TESTS[@]} -gt 0 ]; then
  # Each voussoir run is sanitized: a report aborts that run, which its test
  # sees as a crash or a wrong output. Each program's log keeps its cases' times.
  cli_start=$(date +%s)
  rm -f "$BUILD/cli-seconds.txt"
  failed=$(printf '%s\n' "${CLI_TESTS[@]}" | VOUSSOIR_TEST_BINARY="$BUILD/bin/voussoir" \
    LSAN_OPTIONS="suppressions=$ROOT/scripts/lsan-suppressions.txt" xargs -P "$(nproc)" -I{} sh -c '
      program=${2%%:*}; filter=*; case $2 in *:*) filter=${2#*:};; esac; t0=$(date +%s)
      (cd "$1/tests" && "$1/bin/$program" --gtest_filter="$filter" > "$3/$program.log" 2>&1) || echo "$program"
      echo "$program $(( $(date +%s) - t0 ))" >> "$3/cli-seconds.txt"' _ "$ORDINARY" {} "$BUILD")
  for t in $failed; do tail -40 "$BUILD/$t.log" >&2; echo "sanitize: $t failed against the sanitized voussoir" >&2; done
  [ -z "$failed" ] || exit 1
  echo "sanitize: ${#CLI_TESTS[@]} command-line test programs passed against the sanitized voussoir in $(( $(date +%s) - cli_start )) s" \
    "(seconds each: $(sort -k2,2nr "$BUILD/cli-seconds.txt" | tr '\n' ' ' | sed 's/ $//; s/\([0-9]\) /\1, /g'))"
fi
case "$SCOPE" in
  ci) echo "sanitize: command-line test programs left out of CI for the budget: $CI_CLI_LEFT_OUT (SANITIZE_SCOPE=all runs them; docs/testing.md)" ;;
  core) echo "sanitize: command-line test programs under the sanitizers: none (SANITIZE_SCOPE=core; docs/testing.md)" ;;
esac
# The target readers run once over their regression inputs (a fixed set)
# rather than fuzzed: after a 300 s clean run, a 3 s run found an OpenMesh
# OFF reservation of 17 GB (docs/testing.md); OpenMesh's readers may hold
# more, which would fail CI runs at random until fixed.
FUZZED="$HARNESSES"
if [ "$SCOPE" != all ]; then
  FUZZED=${FUZZED/fuzz_target_readers /}
  "$BUILD/bin/fuzz_target_readers" "$ROOT"/tests/fuzz/regressions/target_readers/* > "$BUILD/target_readers_regressions.log" 2>&1 ||
    { tail -40 "$BUILD/target_readers_regressions.log" >&2; echo "sanitize: fuzz_target_readers failed on a regression input" >&2; exit 1; }
  echo "sanitize: fuzz_target_readers ran its regression inputs, no sanitizer report"
fi
# The harnesses fuzz side by side, one a core; one table of their rows after.
pids=()
for h in $FUZZED; do
  HARNESSES=$h SKIP_BUILD=1 bash "$ROOT/scripts/fuzz.sh" "$FUZZ_SECONDS" "$BUILD" "$BUILD/fuzz" > "$BUILD/fuzz-$h.txt" 2>&1 &
  pids+=($!)
done
status=0
for pid in "${pids[@]}"; do wait "$pid" || status=1; done
for h in $FUZZED; do grep '^|' "$BUILD/fuzz-$h.txt" || true; done | awk '!seen[$0]++'
if [ "$status" != 0 ]; then
  for h in $FUZZED; do echo "--- $BUILD/fuzz-$h.txt (last 40 lines)" >&2; tail -40 "$BUILD/fuzz-$h.txt" >&2; done
  echo "sanitize: a fuzz run failed or found something (its log above)" >&2
  exit 1
fi
echo "sanitize: done in $(( $(date +%s) - start )) s"
