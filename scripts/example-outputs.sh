#!/usr/bin/env bash
# Runs the power, processing, equilibrium, TNA, blocks and best-fit commands on
# every example and writes their outputs to OUT_DIR with the timings removed
# (every "seconds" key, and "N s" in the printed lines), so that two builds can
# be compared byte for byte:
#
#   scripts/example-outputs.sh build-before/bin/voussoir /tmp/before
#   scripts/example-outputs.sh build/bin/voussoir /tmp/after
#   diff -r /tmp/before /tmp/after && echo identical
#
# Each run leaves NAME.json (the output scene, timings removed; absent when the
# command wrote nothing), NAME.out (stdout and stderr, timings masked) and
# NAME.rc (the exit code). BESTFIT=0 skips the best-fit examples (minutes).
set -uo pipefail
VOUSSOIR=$(realpath "${1:?usage: example-outputs.sh VOUSSOIR OUT_DIR}")
OUT=${2:?usage: example-outputs.sh VOUSSOIR OUT_DIR}
cd "$(dirname "$0")/.."
mkdir -p "$OUT"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

strip_json='walk(if type == "object" then with_entries(select(.key | test("seconds") | not)) else . end)'

# run NAME COMMAND INPUT [OPTIONS...]: the output goes to $TMP/NAME.json, kept for later runs.
run() {
  local name=$1 command=$2 input=$3
  shift 3
  "$VOUSSOIR" "$command" "$input" -o "$TMP/$name.json" "$@" >"$TMP/$name.log" 2>&1
  echo $? >"$OUT/$name.rc"
  sed -E -e "s|$TMP|TMP|g" -e 's/[-+0-9.e]+ s\b/T s/g' -e 's/\(fields [^)]*\)/(T)/' "$TMP/$name.log" >"$OUT/$name.out"
  if [ -f "$TMP/$name.json" ]; then jq -S "$strip_json" "$TMP/$name.json" >"$OUT/$name.json"; fi
  echo "$name: exit $(cat "$OUT/$name.rc")"
}

# Power weights (Liu et al. 2013 Sec. 3): the mesh, then the weights back.
for scene in examples/power/convex_vault.json examples/power/vault_hidden_vertices.json \
  examples/power/vault_supported_hole.json examples/power/vault_unsupported_concave_segment.json \
  examples/square_vault.json examples/processing/*.json; do
  name=fw_$(basename "$scene" .json)
  run "$name" from-weights "$scene"
  run "${name}_flip" from-weights "$scene" --flip
  run "${name}_density" from-weights "$scene" --load-density 0.1
  if [ -f "$TMP/$name.json" ]; then
    run "${name}_fit" fit-weights "$TMP/$name.json"
    run "${name}_fit_zero" fit-weights "$TMP/$name.json" --from-zero
    run "${name}_wfr" weights-from-reciprocal "$TMP/$name.json"
    run "${name}_wfr_q" weights-from-reciprocal "$TMP/$name.json" --reciprocal force_densities
    run "${name}_wfr_pin" weights-from-reciprocal "$TMP/$name.json" --fixed-vertex 3 --fixed-weight 0.5 \
      --fixed-triangle 2 --circumcenter 0.1 0.2
    run "${name}_equilibrium" equilibrium "$TMP/$name.json"
  fi
done
run fit_weights_input fit-weights examples/power/fit_weights_input.json
run reciprocal_input weights-from-reciprocal examples/power/reciprocal_input.json
run reciprocal_input_q weights-from-reciprocal examples/power/reciprocal_input.json --reciprocal force_densities
run reciprocal_input_nokernel weights-from-reciprocal examples/power/reciprocal_input.json \
  --kernel-check-max-vertices 0
run reciprocal_input_badtri weights-from-reciprocal examples/power/reciprocal_input.json --fixed-triangle 100000
run reciprocal_input_nodiagram weights-from-reciprocal examples/square_vault.json --reciprocal force_diagram \
  --angle-tolerance 1e-12

# Processing (Liu et al. 2013 Sec. 4-5), the commands of examples/processing/README.md.
P=examples/processing
run smooth_mean smooth $P/fig5_spiky.json --mean-curvature 1
run smooth_averaging smooth $P/fig5_spiky.json --averaging --iterations 500
run remesh_fig6 remesh $P/fig6_grid.json --potential fig6
run remesh_estimated remesh $P/fig6_grid.json
run edit_vertex edit $P/edit_grid.json --vertex 84 --change 0.02 --sigma 0.02 --keep-topology
run edit_vertex_flip edit $P/edit_grid.json --vertex 84 --change 0.02 --sigma 0.02
run edit_feature edit $P/edit_grid.json --feature "0.2,0.5;0.8,0.5" --change 0.003
run edit_refused edit $P/edit_grid.json --vertex 84 --change -5
run edit_segment edit $P/segment_arc.json --segment-point "0:0.5,-1.3"

# Equilibrium and TNA.
for scene in examples/square_vault.json examples/circular_vault.json examples/blocks/barrel_vault.json; do
  name=$(basename "$scene" .json)
  run "eq_$name" equilibrium "$scene"
  run "eq_${name}_self" equilibrium "$scene" --self-weight 0.5
  run "vertical_$name" vertical "$scene" --zmax 1
  run "vertical_${name}_self" vertical "$scene" --zmax 1 --self-weight 0.5
  run "horizontal_$name" horizontal "$scene"
done
run blocks_barrel blocks examples/blocks/barrel_vault.json
# Does it stand (rigid-block LP): the verdict and least friction, a load factor, and at a friction below
# the least one the relaxed LP's failing blocks.
run stand_barrel stand "$TMP/blocks_barrel.json"
run stand_barrel_load stand "$TMP/blocks_barrel.json" --load-block 5 --load 1,0,0
run stand_barrel_failing stand "$TMP/blocks_barrel.json" --friction 0.02 --inscribed-pyramid

# Best fit (Panozzo et al. 2013), a few iterations of each example.
if [ "${BESTFIT:-1}" != 0 ]; then
  for scene in examples/bestfit/*.json; do
    name=bestfit_$(basename "$scene" .json)
    run "$name" bestfit "$scene" --max-iterations 3
    run "formdiagram_$(basename "$scene" .json)" form-diagram "$scene" --pattern lattice
  done
fi
echo "$(ls "$OUT"/*.rc | wc -l) runs, $(ls "$OUT"/*.json 2>/dev/null | wc -l) scenes written, in $OUT"
