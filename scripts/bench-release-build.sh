#!/usr/bin/env bash
# What the Release build of scripts/test.sh costs: configures a fresh folder as
# scripts/test.sh does (scripts/configure-release.sh; CC=gcc CXX=g++ for GCC),
# with the extra CMake arguments given,
# builds everything with ccache off and prints one table row
# (scripts/time-build.sh). Run it through the build queue on an idle machine.
# The folder is kept (its `voussoir` serves scripts/example-outputs.sh);
# KEEP=0 removes it afterwards.
#   usage: scripts/bench-release-build.sh FOLDER [CMAKE_ARGS...]
#   e.g.   scripts/bench-release-build.sh /tmp/release-files -DVOUSSOIR_UNITY_BUILD=OFF
#          CC=gcc CXX=g++ scripts/bench-release-build.sh /tmp/release-gcc -DVOUSSOIR_UNITY_BUILD=OFF
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$1
shift
# Only a fresh folder or an earlier build folder is removed, never the sources.
if [ -e "$BUILD" ] && [ ! -f "$BUILD/CMakeCache.txt" ]; then
  echo "bench-release-build: $BUILD exists and is not a build folder (no CMakeCache.txt); give a new folder" >&2
  exit 2
fi
rm -rf "$BUILD"
bash "$ROOT/scripts/configure-release.sh" "$BUILD" "$@" >/dev/null
compiler=$(sed -n 's/^set(CMAKE_CXX_COMPILER_ID "\(.*\)")$/\1/p' "$BUILD"/CMakeFiles/*/CMakeCXXCompiler.cmake | head -1)
bash "$ROOT/scripts/time-build.sh" "$BUILD" "Release, $compiler ${*:-(no arguments)}"
[ "${KEEP:-1}" = 1 ] || rm -rf "$BUILD"
