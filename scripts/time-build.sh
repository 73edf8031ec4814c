#!/usr/bin/env bash
# Builds the given targets (every target when none) in a configured FOLDER
# with ccache off and prints one table row: build steps, wall time, user and
# system CPU, peak RSS and the load average before and after. Shared by
# scripts/bench-release-build.sh and scripts/bench-sanitized-build.sh.
#   usage: scripts/time-build.sh FOLDER LABEL [TARGET...]
set -euo pipefail
BUILD=$1
LABEL=$2
shift 2
targets=()
[ $# -eq 0 ] || targets=(--target "$@")
export CCACHE_DISABLE=1
load=$(cut -d' ' -f1-3 /proc/loadavg)
/usr/bin/time -f "%e %U %S %M" -o "$BUILD/time.txt" cmake --build "$BUILD" -j"$(nproc)" "${targets[@]}" \
  >"$BUILD/build-log.txt" || { tail -30 "$BUILD/build-log.txt" >&2; exit 1; }
read -r wall user system rss <"$BUILD/time.txt"
# ninja numbers its steps [N/TOTAL] (a dry run stops at CMake's re-check of the globs)
steps=$(grep -o '^\[[0-9]*/[0-9]*\]' "$BUILD/build-log.txt" | tail -1 | sed 's|.*/||; s|]||' || true)
echo "| build | steps | wall (s) | user CPU (s) | system CPU (s) | peak RSS (MB) | load before / after |"
echo "|---|---:|---:|---:|---:|---:|---|"
echo "| $LABEL | $steps | $wall | $user | $system | $((rss / 1024)) | $load / $(cut -d' ' -f1-3 /proc/loadavg) |"
