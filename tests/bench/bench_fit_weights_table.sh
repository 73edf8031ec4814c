#!/bin/bash
# Before/after table of `voussoir fit-weights` (docs/power-diagrams.md,
# "Performance of fit-weights"): one row per binary, scene and start.
#   bench_fit_weights_table.sh SOURCE_DIR WORK_DIR LABEL=BINARY [LABEL=BINARY ...]
# Scenes: the weighted-grid vaults of tests/data/make_power_grid_vault.py at
# 32 and 100 (1,024 and 10,000 vertices; heights from `equilibrium`), the
# example fit_weights_input.json, and the from-weights meshes of the
# examples the tests fit (convex_vault, vault_supported_hole,
# vault_hidden_vertices, vault_unsupported_concave_segment). Starts: the
# file's weights and --from-zero. Each run is capped at TIMEOUT seconds (240).
# Hold /tmp/voussoir-build.lock while running it (timings).
set -u
source_dir=$1 work=$2
shift 2
timeout_seconds=${TIMEOUT:-240}
mkdir -p "$work"
first_binary=${1#*=}
for n in 32 100; do
  [ -f "$work/g$n.json" ] || { python3 "$source_dir/tests/data/make_power_grid_vault.py" $n "$work/g$n.json" &&
    "$first_binary" equilibrium "$work/g$n.json" -o "$work/g$n.json" > /dev/null; }
done
cp "$source_dir/examples/power/fit_weights_input.json" "$work/fit_weights_input.json"
scenes="g32 g100 fit_weights_input"
for name in convex_vault vault_supported_hole vault_hidden_vertices vault_unsupported_concave_segment; do
  "$first_binary" from-weights "$source_dir/examples/power/$name.json" -o "$work/$name.json" > /dev/null && scenes="$scenes $name"
done
printf "| binary | scene | start | vertices | updates | Ceres solves | Ceres iterations | seconds | relative objective | min star / margin | mesh difference / diagonal | result |\n"
printf "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|\n"
for scene in $scenes; do
  for start in file zero; do
    for pair in "$@"; do
      label=${pair%%=*} binary=${pair#*=}
      flags=""; [ $start = zero ] && flags="--from-zero"
      out="$work/out_${label}_${scene}_${start}.json"
      rm -f "$out"
      timeout "$timeout_seconds" "$binary" fit-weights "$work/$scene.json" $flags -o "$out" > "$out.log" 2>&1
      code=$?
      python3 - "$work/$scene.json" "$out" "$code" "$label" "$scene" "$start" "$timeout_seconds" <<'EOF'
import json, statistics, sys
scene_path, out_path, code, label, scene, start, limit = sys.argv[1:]
code = int(code)
s = json.load(open(scene_path))
vertices = len(s["vertices"])
if code != 0:
    what = "timeout > %s s" % limit if code == 124 else "exit %d" % code
    print("| %s | %s | %s | %d | | | | | | | | %s |" % (label, scene, start, vertices, what))
    sys.exit(0)
r = json.load(open(out_path))["report"]
# the margin: star_margin (1e-8) x the median of |F_i| / sum_j |z_i - z_j| over unsupported vertices
supported = set(s["supports"])
edges = s.get("edges") or []
if not edges:
    seen = set()
    for f in s["faces"]:
        for k in range(len(f)):
            a, b = sorted((f[k], f[(k + 1) % len(f)]))
            if (a, b) not in seen:
                seen.add((a, b)); edges.append([a, b])
dz = [0.0] * vertices
for a, b in edges:
    d = abs(s["vertices"][a][2] - s["vertices"][b][2]); dz[a] += d; dz[b] += d
ratios = [abs(s["loads"][i]) / dz[i] for i in range(vertices) if i not in supported and dz[i] > 0]
margin = 1e-8 * statistics.median_high(ratios) if ratios else float("nan")
difference = r.get("reproduced_max_height_difference_over_diagonal", float("nan"))
print("| %s | %s | %s | %d | %d | %d | %d | %.2f | %.2g | %.4g | %.2g | success |" % (
    label, scene, start, vertices, r["outer_iterations"], r["newton_steps"], r["ceres_iterations"], r["seconds"],
    r["relative_objective"], r["min_hodge_star"] / margin, difference))
EOF
    done
  done
done
