#!/usr/bin/env bash
# Benchmark: best-fit at scale (issue 17 item 6): the Bumps target of
# examples/bestfit/bumps.json (Panozzo et al. 2013 Fig. 4 / Table 1) on its
# domain at finer and finer spacings, each fit a process of its own so that
# its peak RSS is its own.
#
#   tests/bench/bench_bestfit_scale.sh BINARY [SPACING...]      (default 0.05 0.03 0.015)
# The example's max_iterations is dropped, so the step budget follows the mesh
# (300 sqrt(V_U / 100)); MAX_ITERATIONS=N passes --max-iterations N.
# Row: spacing, vertices, steps, why the descent stopped, seconds per step
# (descent and last pass over the steps: fit_seconds - reciprocal_seconds),
# fit seconds (T_bestfit), seconds with the figures, CPU seconds of the
# process (user + system: a figure that load from other work inflates less
# than wall time), d_H / diagonal, exit status, peak RSS (MB), and the
# process's wall seconds. EXTRA='{"key": value}' merges fields into the
# bestfit block (e.g. '{"max_bends_per_step": 0}').
set -uo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
binary=$(realpath "${1:?usage: bench_bestfit_scale.sh BINARY [SPACING...]}")
shift
spacings=("$@")
[ ${#spacings[@]} -gt 0 ] || spacings=(0.05 0.03 0.015)
limit=()
extra=${EXTRA:-"{}"}
[ -n "${MAX_ITERATIONS:-}" ] && limit=(--max-iterations "$MAX_ITERATIONS")
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
echo "| spacing | vertices | steps | stop | s per step | fit (s) | with figures (s) | CPU (s) | d_H | exit | peak RSS (MB) | wall (s) |"
echo "|---|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|"
python3 - "$root/examples/bestfit/bumps.json" "$out/bumps.json" "$extra" <<'PY'
import json, sys
scene = json.load(open(sys.argv[1]))
scene["bestfit"].pop("max_iterations", None)
scene["bestfit"].update(json.loads(sys.argv[3]))
json.dump(scene, open(sys.argv[2], "w"))
PY
for spacing in "${spacings[@]}"; do
  rm -f "$out/fit.json"
  /usr/bin/time -f "%M %U %S %e" -o "$out/rss" "$binary" bestfit "$out/bumps.json" --spacing "$spacing" \
    "${limit[@]}" -o "$out/fit.json" >"$out/stdout" 2>"$out/stderr"
  status=$?
  python3 - "$out/fit.json" "$out/rss" "$spacing" "$status" <<'PY'
import json, sys
path, rss_path, spacing, status = sys.argv[1:]
fields = open(rss_path).read().split()[-4:]
wall = fields[3] if len(fields) == 4 else "-"
peak = f"{int(fields[0]) / 1024:.0f}" if fields and fields[0].isdigit() else "-"
try:
    cpu = f"{float(fields[1]) + float(fields[2]):.1f}"
except (IndexError, ValueError):
    cpu = "-"
try:
    scene = json.load(open(path))
    r = scene["report"]
except Exception:
    print(f"| {spacing} | - | - | failed | - | - | - | {cpu} | - | {status} | {peak} | {wall} |")
    sys.exit(0)
steps = r["iterations"]
per_step = (r["fit_seconds"] - r["reciprocal_seconds"]) / steps if steps else 0
print(f"| {spacing} | {len(scene['vertices']):,} | {steps:,} | {r['stop_reason']} | {per_step:.4f} | "
      f"{r['fit_seconds']:.1f} | {r['seconds']:.1f} | {cpu} | {r['hausdorff_normalized']:.5f} | {status} | {peak} | {wall} |")
PY
  [ "$status" = 0 ] || sed 's/^/  stderr: /' "$out/stderr" | tail -3
done
