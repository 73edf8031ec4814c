#!/usr/bin/env bash
# Self-weight that follows the surface (`equilibrium` and `vertical --zmax`
# with --self-weight) on COMPAS's square grids of 437 to 26,237 vertices:
# solves, Newton steps, load residual, job and process seconds. Prints a
# Markdown table (docs/tna.md).
#   scripts/bench-self-weight.sh [BUILD_DIR [WORK_DIR]]
# The Python environment is COMPAS_VENV (default ~/.cache/voussoir-venv); it is
# made, with compas_tna 0.9.0 from the package index, when it has no compas_tna.
# SIZES="20 40 80 160" (grid cells per side), REPEATS=3.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
work=${2:-$root/out/bench-self-weight}
venv=${COMPAS_VENV:-$HOME/.cache/voussoir-venv}
source "$root/scripts/require-built.sh"
require_built "$build" voussoir
if ! "$venv/bin/python" -c "import compas_tna" 2>/dev/null; then
  echo "making $venv with compas_tna 0.9.0 (pip)" >&2
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet "compas_tna==0.9.0"
fi
mkdir -p "$work"
read -r -a sizes <<< "${SIZES:-20 40 80 160}"
"$venv/bin/python" "$root/scripts/bench-self-weight.py" --voussoir "$build/bin/voussoir" --work "$work" \
  --sizes "${sizes[@]}" --repeats "${REPEATS:-3}"
