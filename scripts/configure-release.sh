#!/usr/bin/env bash
# The one Release configuration of the project's scripts (test.sh, run.sh,
# require-built.sh, bench-release-build.sh): Ninja, clang 14 (which
# scripts/install-deps.sh installs for the sanitizer stage too) and the engine
# libraries in unity batches (VOUSSOIR_UNITY_BUILD). On a clean build that is
# about 40 % less CPU than GCC 12 file by file, and every example's output is
# byte-identical (docs/testing.md, "The Release build's compiler"). A new
# folder gets clang (unless CC or CXX is given) and the batches; a folder
# already configured keeps its compiler and options (CMake caches them), so one
# set to -DVOUSSOIR_UNITY_BUILD=OFF (edited file by file: a batch recompiles its
# 8 files on each edit) or made with GCC stays so. CMAKE_ARGS come last and win.
#   usage: scripts/configure-release.sh BUILD_DIR [CMAKE_ARGS...]
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$1
shift
first=()
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  first=(-DVOUSSOIR_UNITY_BUILD=ON)
  [ -n "${CC:-}${CXX:-}" ] || export CC=clang CXX=clang++
elif ! grep -qs 'set(CMAKE_CXX_COMPILER_ID "Clang")' "$BUILD"/CMakeFiles/*/CMakeCXXCompiler.cmake; then
  echo "configure-release: $BUILD keeps the compiler it was made with (not clang); remove it for the scripts' clang build" >&2
fi
cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release "${first[@]}" "$@"
