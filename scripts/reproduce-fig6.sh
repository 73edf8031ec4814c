#!/usr/bin/env bash
# Reproduces Liu et al. 2013 Fig. 6 (docs/processing.md, "Reproductions"):
# builds bench_processing and voussoir (holding the shared build lock), then
# prints the paper's figure beside ours.
#   usage: scripts/reproduce-fig6.sh [BUILD_DIR]   (default: $VOUSSOIR_BUILD_DIR or ./build)
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-${VOUSSOIR_BUILD_DIR:-$ROOT/build}}
flock /tmp/voussoir-build.lock bash -c "cmake -S '$ROOT' -B '$BUILD' -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null && cmake --build '$BUILD' -j2 --target bench_processing voussoir >/dev/null"
PNG_DIR=${PNG_DIR:-$BUILD/processing-figures}
mkdir -p "$PNG_DIR"
"$BUILD/bin/bench_processing" fig6 "$PNG_DIR"
echo
echo "CLI on the example scene (examples/processing/fig6_grid.json):"
OUT=$(mktemp -d)
"$BUILD/bin/voussoir" remesh "$ROOT/examples/processing/fig6_grid.json" -o "$OUT/analytic.json" --potential fig6
"$BUILD/bin/voussoir" remesh "$ROOT/examples/processing/fig6_grid.json" -o "$OUT/estimated.json"
rm -rf "$OUT"
