#!/usr/bin/env bash
# Reproduces Panozzo et al. 2013 Fig. 6 (docs/form-diagrams.md): the
# anticlastic target with two arched open edges (examples/bestfit/
# saddle_open_edges.json) fitted on force-flow form diagrams made with no
# heuristics, with the open-edge constraints, and with all of them, at the
# same vertex count; prints d_H and the largest |z - H| of each beside the
# paper's claim, and writes the form diagrams and surfaces as PNG.
#   usage: scripts/reproduce-panozzo-fig6.sh [path/to/voussoir] [OUT_DIR]
#   (defaults: build/bin/voussoir, a temporary folder whose path is printed)
set -uo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
VOUSSOIR=${1:-$ROOT/build/bin/voussoir}
[ -x "$VOUSSOIR" ] || { echo "reproduce-panozzo-fig6: no voussoir at $VOUSSOIR (build first, or pass its path)" >&2; exit 1; }
OUT=${2:-$(mktemp -d)}
mkdir -p "$OUT"
INPUT=$ROOT/examples/bestfit/saddle_open_edges.json
for heuristics in none open-edges all; do
  "$VOUSSOIR" form-diagram "$INPUT" -o "$OUT/$heuristics.gamma.json" --heuristics "$heuristics" --target-vertices 500 \
    >"$OUT/$heuristics.gamma.log" 2>&1 || { echo "$heuristics: form-diagram failed: $(tail -1 "$OUT/$heuristics.gamma.log")"; continue; }
  "$VOUSSOIR" bestfit "$OUT/$heuristics.gamma.json" -o "$OUT/$heuristics.fit.json" >"$OUT/$heuristics.fit.log" 2>&1 ||
    echo "$heuristics: bestfit failed: $(tail -1 "$OUT/$heuristics.fit.log")"
  [ -f "$OUT/$heuristics.fit.json" ] && "$VOUSSOIR" render "$OUT/$heuristics.fit.json" -o "$OUT/$heuristics.png" --size 1440x480 >/dev/null 2>&1
done
python3 - "$OUT" <<'PY'
import json, os, sys
out = sys.argv[1]
print("Panozzo et al. 2013 Fig. 6 (anticlastic target, two arched open edges); the paper's claim: each heuristic improves the fit")
print("| heuristics | V | faces | quads (faces of Gamma) | singularities | d_H | largest abs(z - H) | residual | status |")
print("|---|---|---|---|---|---|---|---|---|")
for h in ("none", "open-edges", "all"):
    try:
        g = json.load(open(f"{out}/{h}.gamma.json"))["report"]["form_diagram"]
    except Exception:
        print(f"| {h} | form-diagram failed | | | | | | | |"); continue
    cells = f"| {h} | {g['vertices']} | {g['faces']} | {100 * g['gamma_quad_share']:.0f} % | {g['singularities']} |"
    try:
        r = json.load(open(f"{out}/{h}.fit.json"))["report"]
        print(cells + f" {r['hausdorff_normalized']:.4f} | {r['worst_deviation']:.4f} | {r['max_relative_residual']:.1e} | fitted |")
    except Exception:
        log = open(f"{out}/{h}.fit.log").read().strip().splitlines()
        print(cells + f" | | | bestfit failed: {log[-1][:90] if log else ''} |")
print(f"\nPNG (surface, form + force diagrams) in {out}/{{none,open-edges,all}}.png")
PY
