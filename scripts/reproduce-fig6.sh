#!/usr/bin/env bash
# Reproduces Liu et al. 2013 Fig. 6 (docs/processing.md, "Reproductions"):
# builds bench_processing and voussoir if they are missing, then prints the
# paper's figure beside ours.
#   usage: scripts/reproduce-fig6.sh [BUILD_DIR [PNG_DIR]]
#   (defaults: $VOUSSOIR_BUILD_DIR or ./build; ./out/liu-fig6)
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-${VOUSSOIR_BUILD_DIR:-$ROOT/build}}
source "$ROOT/scripts/require-built.sh"
require_built "$BUILD" bench_processing voussoir
PNG_DIR=${2:-${PNG_DIR:-$PWD/out/liu-fig6}}
mkdir -p "$PNG_DIR"
"$BUILD/bin/bench_processing" fig6 "$PNG_DIR"
echo
echo "CLI on the example scene (examples/processing/fig6_grid.json):"
OUT=$(mktemp -d)
"$BUILD/bin/voussoir" remesh "$ROOT/examples/processing/fig6_grid.json" -o "$OUT/analytic.json" --potential fig6
"$BUILD/bin/voussoir" remesh "$ROOT/examples/processing/fig6_grid.json" -o "$OUT/estimated.json"
rm -rf "$OUT"
