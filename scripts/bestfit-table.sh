#!/usr/bin/env bash
# Runs every best-fit example (examples/bestfit/*.json) and prints V, E_U,
# Err. (max_relative_residual), d_H (hausdorff_normalized), the reciprocal
# angle and the times beside the row of Panozzo et al. 2013 Table 1. "T fit" is
# steps 1-4 of core/bestfit/bestfit.h (what the paper's T_bestfit times); "T all"
# adds the quality figures (mostly the densely sampled Hausdorff distance).
# Usage: scripts/bestfit-table.sh [path/to/voussoir] [extra bestfit options...]
# Default binary: build-bestfit next to the repository, else build/bin/voussoir.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
binary="${1:-}"
if [ -z "$binary" ]; then
  for candidate in "$root/../build-bestfit/bin/voussoir" "$root/build/bin/voussoir"; do
    [ -x "$candidate" ] && binary="$candidate" && break
  done
fi
[ -x "${binary:-}" ] || { echo "bestfit-table: no voussoir binary (pass its path)" >&2; exit 1; }
shift || true
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
examples=(teaser stairs_straight stairs_smooth bumps tristar spiral jeronimos)
for name in "${examples[@]}"; do
  if ! "$binary" bestfit "$root/examples/bestfit/$name.json" -o "$out/$name.json" "$@" >"$out/$name.log" 2>&1; then
    echo "{\"failed\": true}" >"$out/$name.json"
    tail -1 "$out/$name.log" >&2
  fi
done
python3 - "$out" "${examples[@]}" <<'PY'
import json, sys
out, names = sys.argv[1], sys.argv[2:]
# Panozzo et al. 2013 Table 1: |E_U|, T_bestfit (s), Err., d_H.
paper = {"teaser": ("Teaser", 1436, 24.0, 1.2e-6, 0.01), "stairs_straight": ("Stairs (t)", 518, 10.1, 5.6e-6, 0.05),
         "stairs_smooth": ("Stairs (b)", 871, 13.4, 1.4e-8, 0.04), "bumps": ("Bumps", 418, 14.3, 1.1e-4, 0.02),
         "tristar": ("Tristar", 444, 17.0, 1.3e-9, 0.02), "spiral": ("Spiral", 249, 6.3, 5.8e-12, 0.01),
         "jeronimos": ("Jeronimos", 1004, 20.3, 5.6e-4, 0.02)}
print("| Example | V | E_U | Err. | d_H | angle (deg) | iter. | T fit (s) | T all (s) | paper E_U | paper Err. | paper d_H | paper T_bestfit (s) | T_paper / T fit |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for name in names:
    label, pe, pt, perr, pdh = paper[name]
    scene = json.load(open(f"{out}/{name}.json"))
    if scene.get("failed"):
        print(f"| {label} | failed | | | | | | | | {pe} | {perr:.1e} | {pdh} | {pt} | |")
        continue
    r = scene["report"]
    print(f"| {label} | {r['vertices']} | {r['unsupported_edges']} | {r['max_relative_residual']:.1e} | "
          f"{r['hausdorff_normalized']:.4f} | {r['reciprocal_max_angle_deg']:.1e} | {r['iterations']} | "
          f"{r['fit_seconds']:.2f} | {r['seconds']:.2f} | {pe} | {perr:.1e} | {pdh} | {pt} | {pt / r['fit_seconds']:.0f}x |")
PY
