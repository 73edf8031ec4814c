#!/usr/bin/env bash
# Panozzo et al. 2013 Table 1, the whole pipeline: for every best-fit example
# (examples/bestfit/*.json of the table, plus the double torus) the lattice
# form diagram's best-fit, the force-flow form diagram Gamma_+ (Sec. 4) and
# its best-fit (Sec. 5), and the staggered blocks cut from the force-flow
# surface (Sec. 6), printed beside the paper's row.
# Usage: scripts/table1.sh [path/to/voussoir [example...]]   (default build/bin/voussoir, every row;
#        examples by file name, e.g. stairs_straight stairs_smooth)
# Environment: FORM_DIAGRAM_OPTIONS, extra options for every form-diagram run (e.g.
#   "--anticlastic-ratio 0.3333"); BLOCKS=0 skips the blocks (their columns print "skipped");
#   TABLE1_OUT=DIR keeps every diagram, fit and log in DIR (else a temporary folder, removed).
set -uo pipefail
read -r -a form_options <<<"${FORM_DIAGRAM_OPTIONS:-}"
blocks="${BLOCKS:-1}"
root="$(cd "$(dirname "$0")/.." && pwd)"
binary="${1:-$root/build/bin/voussoir}"
[ -x "$binary" ] || { echo "table1: no voussoir binary at $binary (build first, or pass its path)" >&2; exit 1; }
if [ -n "${TABLE1_OUT:-}" ]; then
  out="$TABLE1_OUT"; mkdir -p "$out"
else
  out="$(mktemp -d)"; trap 'rm -rf "$out"' EXIT
fi
# Blocks 1 % of the plan's diagonal thick (the paper printed 8 mm blocks of a 45 cm model: 1.3 %).
thickness_of() {
  python3 -c "import json,sys; v=json.load(open(sys.argv[1]))['vertices']; xs=[p[0] for p in v]; ys=[p[1] for p in v]; print(0.01*((max(xs)-min(xs))**2+(max(ys)-min(ys))**2)**0.5)" "$1"
}
# The paper's block size is not stated and its figures are not in the text we
# have: the comparable size is the one at which the paper's #B blocks tile
# our plan, H = sqrt(A / (2 #B)) (a staggered block is two quads of Q of
# edge H), A the fitted surface's plan area.
paper_blocks_of() {
  case "$1" in teaser) echo 248;; stairs_straight) echo 131;; stairs_smooth) echo 148;; bumps) echo 49;;
    tristar) echo 358;; double_torus) echo 334;; spiral) echo 222;; jeronimos) echo 1164;; esac
}
block_size_of() {
  python3 -c "
import json,sys
s=json.load(open(sys.argv[1])); v=s['vertices']
a=sum(0.5*sum(v[f[k]][0]*v[f[(k+1)%len(f)]][1]-v[f[(k+1)%len(f)]][0]*v[f[k]][1] for k in range(len(f))) for f in s['faces'])
print((a/(2*int(sys.argv[2])))**0.5)" "$1" "$2"
}
# The force-flow diagram at the paper's |E_U| (Table 1's first column: the
# edges of Gamma, supported edges removed): the default h first, then secant
# steps h <- h sqrt(|E_U| / |E_U|_paper) (|E_U| goes as 1/h^2) until |E_U| is
# within 5 %, at most four steps. Prints the h of each step.
paper_edges_of() {
  case "$1" in teaser) echo 1436;; stairs_straight) echo 518;; stairs_smooth) echo 871;; bumps) echo 418;;
    tristar) echo 444;; double_torus) echo 1151;; spiral) echo 249;; jeronimos) echo 1004;; esac
}
unsupported_edges_of() {
  python3 -c "
import json,sys
s=json.load(open(sys.argv[1])); sup=set(s['supports']); edges=set()
for f in s['faces']:
    for k in range(len(f)): a,b=f[k],f[(k+1)%len(f)]; edges.add((min(a,b),max(a,b)))
print(sum(1 for a,b in edges if not (a in sup and b in sup)))" "$1"
}
form_diagram_at_paper_edges() {
  local input=$1 output=$2 log=$3 goal=$4 edges h
  "$binary" form-diagram "$input" -o "$output" "${form_options[@]}" >"$log" 2>&1 || return 1
  for step in 1 2 3 4; do
    edges="$(unsupported_edges_of "$output")"
    h="$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['report']['form_diagram']['edge_length'])" "$output")"
    echo "$h $edges"
    python3 -c "import sys; sys.exit(0 if abs($edges / $goal - 1) <= 0.05 else 1)" && return 0
    h="$(python3 -c "print($h * ($edges / $goal) ** 0.5)")"
    # A step that fails keeps the last diagram written (outputs are written whole or not at all).
    "$binary" form-diagram "$input" -o "$output" --edge-length "$h" "${form_options[@]}" >"$log" 2>&1 || return 0
  done
  echo "$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['report']['form_diagram']['edge_length'])" "$output") $(unsupported_edges_of "$output")"
}
examples=(teaser stairs_straight stairs_smooth bumps tristar double_torus spiral jeronimos)
if [ $# -gt 1 ]; then
  shift
  examples=("$@")
  for name in "${examples[@]}"; do
    [ -n "$(paper_edges_of "$name")" ] || { echo "table1: no Table 1 row named $name (one of teaser stairs_straight stairs_smooth bumps tristar double_torus spiral jeronimos)" >&2; exit 2; }
  done
fi
for name in "${examples[@]}"; do
  input="$root/examples/bestfit/$name.json"
  "$binary" bestfit "$input" -o "$out/$name.lattice.json" >"$out/$name.lattice.log" 2>&1 || true
  if form_diagram_at_paper_edges "$input" "$out/$name.gamma.json" "$out/$name.gamma.log" "$(paper_edges_of "$name")" \
      >"$out/$name.h_steps.txt"; then
    "$binary" bestfit "$out/$name.gamma.json" -o "$out/$name.fit.json" >"$out/$name.fit.log" 2>&1 || true
  fi
  # Blocks from the force-flow surface when it was fitted, else from the lattice one.
  surface="$out/$name.fit.json"
  [ -f "$surface" ] || surface="$out/$name.lattice.json"
  if [ "$blocks" != 0 ] && [ -f "$surface" ]; then
    "$binary" blocks "$surface" -o "$out/$name.blocks.json" --thickness "$(thickness_of "$surface")" >"$out/$name.blocks.log" 2>&1 || true
    "$binary" blocks "$surface" -o "$out/$name.quads.json" --pattern quads --thickness "$(thickness_of "$surface")" >"$out/$name.quads.log" 2>&1 || true
    size="$(block_size_of "$surface" "$(paper_blocks_of "$name")")"
    echo "$size" >"$out/$name.paper_size.txt"
    "$binary" blocks "$surface" -o "$out/$name.paper_blocks.json" --block-size "$size" --field-samples 10000 --thickness "$(thickness_of "$surface")" >"$out/$name.paper_blocks.log" 2>&1 || true
    # One size for every row, read from the printed Teaser (Panozzo Sec. 7: 55 x 40 cm, 8 mm blocks; the
    # example is that plan at 1:10): its 248 blocks give H = 0.2 = 0.0294 of the plan diagonal (2.5 x 8 mm).
    "$binary" blocks "$surface" -o "$out/$name.print_blocks.json" --block-size "$(python3 -c "print(2.94 * $(thickness_of "$surface"))")" --field-samples 10000 --thickness "$(thickness_of "$surface")" >"$out/$name.print_blocks.log" 2>&1 || true
  fi
done
[ -n "${FORM_DIAGRAM_OPTIONS:-}" ] && echo "form-diagram options: $FORM_DIAGRAM_OPTIONS"
python3 - "$out" "$blocks" "${examples[@]}" <<'PY'
import json, os, sys
out, blocks_on, names = sys.argv[1], sys.argv[2] != "0", sys.argv[3:]
# Panozzo et al. 2013 Table 1: |E_U|, T_Gamma+, T_bestfit, T_tess, #B, Err., d_H.
paper = {"teaser": ("Teaser", 1436, 6.8, 24.0, 10.9, 248, 1.2e-6, 0.01),
         "stairs_straight": ("Stairs (t)", 518, 2.6, 10.1, 5.0, 131, 5.6e-6, 0.05),
         "stairs_smooth": ("Stairs (b)", 871, 2.9, 13.4, 5.7, 148, 1.4e-8, 0.04),
         "bumps": ("Bumps", 418, 6.3, 14.3, 7.3, 49, 1.1e-4, 0.02),
         "tristar": ("Tristar", 444, 3.1, 17.0, 11.6, 358, 1.3e-9, 0.02),
         "double_torus": ("Db. torus", 1151, 3.6, 25.0, 11.9, 334, 4.7e-10, 0.03),
         "spiral": ("Spiral", 249, 3.1, 6.3, 8.7, 222, 5.8e-12, 0.01),
         "jeronimos": ("Jeronimos", 1004, 6.8, 20.3, 69.2, 1164, 5.6e-4, 0.02)}
def load(path):
    try:
        return json.load(open(path))
    except Exception:
        return None
def last_line(path):
    try:
        lines = [l for l in open(path).read().splitlines() if l.strip()]
        return lines[-1][:110] if lines else ""
    except Exception:
        return ""
def fit_cells(scene):
    if scene is None: return ["failed", "", "", ""]
    r = scene["report"]
    return [str(r["unsupported_edges"]), f"{r['fit_seconds']:.2f}", f"{r['max_relative_residual']:.1e}", f"{r['hausdorff_normalized']:.4f}"]
print("| Example | row | E_U | h (steps) | T_Gamma+ (s) | quads (faces of Gamma) | T_bestfit (s) | Err. | d_H | #B | T_tess (s) | sliding chains (staggered) | sliding chains (quads) | block size H | Q faces / (A/H^2) | #B at H | #B at H / paper | #B at 0.0294 D |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
failures = []
for name in names:
    label, pe, pg, pt, ptess, pb, perr, pdh = paper[name]
    print(f"| {label} | paper | {pe} | | {pg} | | {pt} | {perr:.1e} | {pdh} | {pb} | {ptess} | | | | | {pb} | | {pb} |")
    lattice = load(f"{out}/{name}.lattice.json")
    print(f"| | lattice | " + " | ".join(fit_cells(lattice)[:1]) + " | | | | " + " | ".join(fit_cells(lattice)[1:]) + " | | | | | | | | | |")
    gamma = load(f"{out}/{name}.gamma.json")
    fit = load(f"{out}/{name}.fit.json")
    tg = f"{gamma['report']['form_diagram']['seconds']:.2f}" if gamma else "failed"
    qs = f"{gamma['report']['form_diagram']['gamma_quad_share']:.3f}" if gamma else ""
    sized = load(f"{out}/{name}.paper_blocks.json")
    try:
        size = f"{float(open(f'{out}/{name}.paper_size.txt').read()):.3f}"
    except Exception:
        size = ""
    nb = str(sized["report"]["blocks"]["blocks"]) if sized else "failed"
    nb_ratio = f"{sized['report']['blocks']['blocks'] / pb:.2f}" if sized else ""
    q_ratio = ""
    if sized and size:
        r = sized["report"]["blocks"]
        q_ratio = f"{r['quad_faces'] * r['block_size'] ** 2 / r['plan_area']:.2f}"
    printed = load(f"{out}/{name}.print_blocks.json")
    nbp = str(printed["report"]["blocks"]["blocks"]) if printed else "failed"
    cells = fit_cells(fit)
    try:
        steps = [l.split() for l in open(f"{out}/{name}.h_steps.txt").read().splitlines() if l.strip()]
        hs = f"{float(steps[-1][0]):.4f} ({len(steps)})" if steps else ""
    except Exception:
        hs = ""
    blocks = load(f"{out}/{name}.blocks.json")
    b = blocks["report"]["blocks"] if blocks else None
    quads = load(f"{out}/{name}.quads.json")
    qchains = str(quads["report"]["blocks"]["sliding_chains"]) if quads else "failed"
    bcells = [str(b.get("blocks", "")), f"{b.get('seconds_tessellation', 0):.3f}", str(b.get("sliding_chains", "")), qchains] if b else ["failed", "", "", qchains]
    if not blocks_on:
        bcells, size, q_ratio, nb, nb_ratio, nbp = ["skipped", "", "", ""], "", "", "skipped", "", "skipped"
    print(f"| | force-flow | {cells[0]} | {hs} | {tg} | {qs} | {cells[1]} | {cells[2]} | {cells[3]} | {' | '.join(bcells)} | {size} | {q_ratio} | {nb} | {nb_ratio} | {nbp} |")
    stages = [("form-diagram", gamma), ("bestfit on Gamma_+", fit or not gamma)]
    if blocks_on:
        stages += [("blocks", blocks), ("blocks at the paper's size", sized), ("blocks at 0.0294 D", printed)]
    for stage, ok in stages:
        if not ok:
            log = {"form-diagram": "gamma", "bestfit on Gamma_+": "fit", "blocks": "blocks",
                   "blocks at the paper's size": "paper_blocks", "blocks at 0.0294 D": "print_blocks"}[stage]
            failures.append(f"{label}: {stage}: {last_line(f'{out}/{name}.{log}.log')}")
print("\nH is not independent of the paper: it is derived from the paper's own #B (H = sqrt(A / (2 #B_paper))),")
print("so '#B at H / paper' measures the pattern and Q's size calibration, not the paper's unstated block size.")
print("'#B at 0.0294 D' uses one relative size for every row (D the plan diagonal, read from the printed Teaser).")
if failures:
    print("\nFailures:")
    for f in failures: print("- " + f)
PY
