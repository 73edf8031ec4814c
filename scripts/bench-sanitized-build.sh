#!/usr/bin/env bash
# What a sanitized build costs: configures a fresh folder as scripts/sanitize.sh
# does (clang 14, ASan + UBSan + libFuzzer's coverage, -O1 -gline-tables-only),
# with the extra CMake arguments given, builds the targets of
# SANITIZE_SCOPE=all (every library, `voussoir`, the core's test programs, the
# four harnesses) with ccache off, and prints one table row
# (scripts/time-build.sh). Run it through the build queue on an idle machine;
# the folder is removed afterwards unless KEEP=1.
# TARGETS="a b" builds those targets instead; INCREMENTAL=1 builds in a folder
# kept from an earlier run (KEEP=1) without reconfiguring it, so that a build
# longer than a queue slot can be measured in parts (the row counts the steps
# of this part only).
#   usage: scripts/bench-sanitized-build.sh FOLDER [CMAKE_ARGS...]
#   e.g.   scripts/bench-sanitized-build.sh /tmp/san-unity -DVOUSSOIR_UNITY_BUILD=ON
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$1
shift
if [ "${INCREMENTAL:-0}" != 1 ] || [ ! -f "$BUILD/build.ninja" ]; then
  rm -rf "$BUILD"
  CC=clang CXX=clang++ cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" \
    -DVOUSSOIR_FUZZ=ON -DVOUSSOIR_BUILD_TESTS=ON -DVOUSSOIR_BUILD_BENCHMARKS=OFF "$@" >/dev/null
fi
if [ -n "${TARGETS:-}" ]; then
  read -r -a targets <<<"$TARGETS"
else
  targets=(voussoir fuzz_scene_reader fuzz_target_readers fuzz_compas_reader fuzz_commands tests_core)
fi
bash "$ROOT/scripts/time-build.sh" "$BUILD" "sanitized ${*:-(no arguments)}${TARGETS:+ (targets: $TARGETS)}" "${targets[@]}"
[ "${KEEP:-0}" = 1 ] || rm -rf "$BUILD"
