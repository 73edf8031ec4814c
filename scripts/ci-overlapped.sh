#!/usr/bin/env bash
# .ci/run's two stages with the sanitized build at nice 10 beside the Release
# tests (ctest leaves part of the two cores idle): measured 854 s against
# 896 s sequential on a clean clone (docs/testing.md). Not what CI runs: the
# viewer's window tests synchronise by fixed waits and then share the cores
# with a compiler.
set -euo pipefail
cd "$(dirname "$0")/.."
export SANITIZE_SCOPE=${SANITIZE_SCOPE:-ci}
TEST_STEPS=build bash scripts/test.sh
mkdir -p build-sanitize
# setsid: the build is its own process group, so it can be stopped whole,
# also when this script is cancelled.
setsid nice -n 10 env SANITIZE_STEPS=build bash scripts/sanitize.sh > build-sanitize/stage-build.txt 2>&1 &
sanitized_build=$!
trap 'kill -- -"$sanitized_build" 2>/dev/null || true' EXIT INT TERM
if ! TEST_STEPS=test bash scripts/test.sh; then
  exit 1
fi
wait "$sanitized_build" || { cat build-sanitize/stage-build.txt >&2; exit 1; }
trap - EXIT INT TERM
cat build-sanitize/stage-build.txt
SANITIZE_STEPS=run bash scripts/sanitize.sh
