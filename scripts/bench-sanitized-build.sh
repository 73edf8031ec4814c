#!/usr/bin/env bash
# What a sanitized build costs: configures a fresh folder as scripts/sanitize.sh
# does (clang 14, ASan + UBSan + libFuzzer's coverage, -O1 -gline-tables-only),
# with the extra CMake arguments given, builds the targets of
# SANITIZE_SCOPE=all (every library, `voussoir`, the core's test programs, the
# four harnesses) with ccache off, and prints one table row: build steps,
# wall time, user and system CPU, peak RSS. Run it through the build queue on
# an idle machine; the folder is removed afterwards unless KEEP=1.
#   usage: scripts/bench-sanitized-build.sh FOLDER [CMAKE_ARGS...]
#   e.g.   scripts/bench-sanitized-build.sh /tmp/san-unity -DVOUSSOIR_UNITY_BUILD=ON
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$1
shift
rm -rf "$BUILD"
CC=clang CXX=clang++ cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" \
  -DVOUSSOIR_FUZZ=ON -DVOUSSOIR_BUILD_TESTS=ON -DVOUSSOIR_BUILD_BENCHMARKS=OFF "$@" >/dev/null
targets=(--target voussoir fuzz_scene_reader fuzz_target_readers fuzz_compas_reader fuzz_commands)
for source in "$ROOT"/tests/core/test_*.cpp; do targets+=("$(basename "$source" .cpp)"); done
steps=$(ninja -C "$BUILD" -n "${targets[@]:1}" | grep -c '^\[')
export CCACHE_DISABLE=1
load=$(cut -d' ' -f1-3 /proc/loadavg)
/usr/bin/time -f "%e %U %S %M" -o "$BUILD/time.txt" cmake --build "$BUILD" -j"$(nproc)" "${targets[@]}" \
  >"$BUILD/build-log.txt" || { tail -30 "$BUILD/build-log.txt" >&2; exit 1; }
read -r wall user system rss <"$BUILD/time.txt"
echo "| CMake arguments | steps | wall (s) | user CPU (s) | system CPU (s) | peak RSS (MB) | load before |"
echo "|---|---:|---:|---:|---:|---:|---|"
echo "| ${*:-(none)} | $steps | $wall | $user | $system | $((rss / 1024)) | $load |"
[ "${KEEP:-0}" = 1 ] || rm -rf "$BUILD"
