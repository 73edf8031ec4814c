#!/usr/bin/env bash
# Reproduces Liu et al. 2013 Fig. 8 (docs/processing.md, "Reproductions"):
# builds bench_processing and voussoir if they are missing, then prints the
# paper's figure beside ours.
#   usage: scripts/reproduce-fig8.sh [BUILD_DIR]   (default: $VOUSSOIR_BUILD_DIR or ./build)
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-${VOUSSOIR_BUILD_DIR:-$ROOT/build}}
source "$ROOT/scripts/require-built.sh"
require_built "$BUILD" bench_processing voussoir
"$BUILD/bin/bench_processing" fig8
