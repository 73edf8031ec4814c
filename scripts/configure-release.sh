#!/usr/bin/env bash
# The one Release configuration of the project's scripts (test.sh, run.sh,
# require-built.sh, bench-release-build.sh): Ninja, clang 14 (which
# scripts/install-deps.sh installs for the sanitizer stage too) and the engine
# libraries in unity batches (VOUSSOIR_UNITY_BUILD). On a clean build that is
# about 40 % less CPU than GCC 12 file by file, and every example's output is
# byte-identical (docs/testing.md, "The Release build's compiler"). A folder
# already configured keeps its compiler (CMake caches it; CC and CXX choose it
# for a new one); CMAKE_ARGS come last and win, e.g. -DVOUSSOIR_UNITY_BUILD=OFF
# for a folder edited file by file (a batch recompiles its 8 files on each edit).
#   usage: scripts/configure-release.sh BUILD_DIR [CMAKE_ARGS...]
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$1
shift
CC=${CC:-clang} CXX=${CXX:-clang++} cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DVOUSSOIR_UNITY_BUILD=ON "$@"
