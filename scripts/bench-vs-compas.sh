#!/usr/bin/env bash
# Voussoir beside COMPAS TNA (compas_tna 0.9.0) on the same form diagrams:
# square grids of 437 to 103,037 vertices and a dome; vertical equilibrium with
# fixed loads (and horizontal equilibrium when this build has `horizontal`);
# then where the JSON time of the largest grid goes. Prints Markdown tables
# (docs/compas.md).
#   scripts/bench-vs-compas.sh [BUILD_DIR [WORK_DIR]]
# The Python environment is COMPAS_VENV (default ~/.cache/voussoir-venv); it is
# made, with compas_tna 0.9.0 from the package index, when it has no compas_tna.
# SIZES="20 40 80 160 320" (grid cells per side), HORIZONTAL_SIZES="20 40 80"
# (empty: no horizontal rows), REPEATS=3.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
work=${2:-$root/out/bench-vs-compas}
venv=${COMPAS_VENV:-$HOME/.cache/voussoir-venv}
source "$root/scripts/require-built.sh"
require_built "$build" voussoir bench_scene_json
if ! "$venv/bin/python" -c "import compas_tna" 2>/dev/null; then
  echo "making $venv with compas_tna 0.9.0 (pip)" >&2
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet "compas_tna==0.9.0"
fi
mkdir -p "$work"
read -r -a sizes <<< "${SIZES:-20 40 80 160 320}"
read -r -a horizontal_sizes <<< "${HORIZONTAL_SIZES-20 40 80}"
"$venv/bin/python" "$root/scripts/bench-vs-compas.py" --voussoir "$build/bin/voussoir" --work "$work" \
  --sizes "${sizes[@]}" --horizontal-sizes "${horizontal_sizes[@]}" --repeats "${REPEATS:-3}"

largest="grid${sizes[-1]}"
echo
echo "JSON in the equilibrium process of $largest: seconds, best of ${REPEATS:-3} (bench_scene_json)"
echo
echo "| file | MB | read | parse and check (simdjson, parse_scene) | solve | serialise | write |"
echo "|---|---:|---:|---:|---:|---:|---:|"
for file in "$work/${largest}_scene.json" "$work/${largest}_voussoir.json"; do
  read -r bytes t_read t_parse t_solve t_serialise t_write < <("$build/bin/bench_scene_json" "$file" "${REPEATS:-3}")
  printf "| %s | %.1f | %s | %s | %s | %s | %s |\n" "$(basename "$file")" "$(python3 -c "print($bytes/1e6)")" \
    "$t_read" "$t_parse" "$t_solve" "$t_serialise" "$t_write"
done
