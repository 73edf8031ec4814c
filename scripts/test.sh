#!/usr/bin/env bash
# Sets up (Debian packages, test tools), builds everything and runs the whole
# test suite with ctest. Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh
if [ -f scripts/install-test-tools.sh ]; then bash scripts/install-test-tools.sh; fi

BUILD_DIR=${VOUSSOIR_BUILD_DIR:-build}
JOBS=$(nproc)
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$BUILD_DIR" -j"$JOBS"
cd "$BUILD_DIR"
ctest --output-on-failure -j"$JOBS" --timeout 900
