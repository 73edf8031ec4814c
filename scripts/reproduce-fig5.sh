#!/usr/bin/env bash
# Reproduces Liu et al. 2013 Fig. 5 (docs/processing.md, "Reproductions"):
# builds bench_processing and voussoir if they are missing, then prints the
# paper's figure beside ours.
#   usage: scripts/reproduce-fig5.sh [BUILD_DIR]   (default: $VOUSSOIR_BUILD_DIR or ./build)
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-${VOUSSOIR_BUILD_DIR:-$ROOT/build}}
source "$ROOT/scripts/require-built.sh"
require_built "$BUILD" bench_processing voussoir
"$BUILD/bin/bench_processing" fig5
echo
echo "CLI on the example scene (examples/processing/fig5_spiky.json, H = 1):"
OUT=$(mktemp -d)
"$BUILD/bin/voussoir" smooth "$ROOT/examples/processing/fig5_spiky.json" -o "$OUT/cimc.json" --mean-curvature 1 -q
"$BUILD/bin/voussoir" smooth "$ROOT/examples/processing/fig5_spiky.json" -o "$OUT/averaging.json" --mean-curvature 1 --averaging --iterations 500 -q
rm -rf "$OUT"
