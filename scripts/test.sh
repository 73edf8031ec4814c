#!/usr/bin/env bash
# Sets up (Debian packages, test tools), builds everything and runs the whole
# test suite with ctest. Exits non-zero on any failure.
# TEST_STEPS=build stops after the build, TEST_STEPS=test runs ctest in a
# folder built so (.ci/run builds the sanitizer stage between the two).
set -euo pipefail
cd "$(dirname "$0")/.."

STEPS=${TEST_STEPS:-all}
case "$STEPS" in build|test|all) ;; *) echo "test.sh: TEST_STEPS is build, test or all, not '$STEPS'" >&2; exit 1 ;; esac
BUILD_DIR=${VOUSSOIR_BUILD_DIR:-build}
JOBS=$(nproc)
if [ "$STEPS" != test ]; then
  bash scripts/install-deps.sh
  if [ -f scripts/install-test-tools.sh ]; then bash scripts/install-test-tools.sh; fi
  bash scripts/configure-release.sh "$BUILD_DIR"
  cmake --build "$BUILD_DIR" -j"$JOBS"
fi
[ "$STEPS" != build ] || exit 0
cd "$BUILD_DIR"
ctest --output-on-failure -j"$JOBS" --timeout 900
