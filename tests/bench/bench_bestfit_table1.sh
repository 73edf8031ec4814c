#!/usr/bin/env bash
# Benchmark: T_bestfit of Panozzo et al. 2013 Table 1, two binaries side by
# side (issue 17 item 7: at least 20x faster than the paper on every row).
# Every Table 1 example is fitted on its lattice form diagram and on its
# force-flow Gamma_+ (made once, by the first binary's form-diagram, so both
# fit the same diagram); each fit runs REPEATS times per binary, alternating
# the binaries, and the table shows the fastest report.fit_seconds of each
# with the paper's T_bestfit / ours.
#
#   tests/bench/bench_bestfit_table1.sh BEFORE AFTER [REPEATS]   (default 3 repeats)
# GAMMA_DIR=DIR reuses the force-flow diagrams DIR/NAME.gamma.in.json of an earlier run (kept there).
set -uo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
before=$(realpath "${1:?usage: bench_bestfit_table1.sh BEFORE AFTER [REPEATS]}")
after=$(realpath "${2:?usage: bench_bestfit_table1.sh BEFORE AFTER [REPEATS]}")
repeats=${3:-3}
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
examples=(teaser stairs_straight stairs_smooth bumps tristar double_torus spiral jeronimos)
for name in "${examples[@]}"; do
  input="$root/examples/bestfit/$name.json"
  ln -s "$input" "$out/$name.lattice.in.json"
  if [ -n "${GAMMA_DIR:-}" ] && [ -f "$GAMMA_DIR/$name.gamma.in.json" ]; then
    cp "$GAMMA_DIR/$name.gamma.in.json" "$out/"
  else
    "$before" form-diagram "$input" -o "$out/$name.gamma.in.json" >/dev/null 2>&1 || rm -f "$out/$name.gamma.in.json"
    [ -n "${GAMMA_DIR:-}" ] && [ -f "$out/$name.gamma.in.json" ] && mkdir -p "$GAMMA_DIR" && cp "$out/$name.gamma.in.json" "$GAMMA_DIR/"
  fi
  for row in lattice gamma; do
    [ -f "$out/$name.$row.in.json" ] || continue
    for ((k = 0; k < repeats; ++k)); do
      for side in before after; do
        binary=$before; [ "$side" = after ] && binary=$after
        "$binary" bestfit "$out/$name.$row.in.json" -o "$out/$name.$row.$side.$k.json" >/dev/null 2>&1 || true
      done
    done
  done
done
python3 - "$out" "$repeats" "${examples[@]}" <<'PY'
import json, sys
out, repeats, names = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
# Panozzo et al. 2013 Table 1, T_bestfit (s).
paper = {"teaser": ("Teaser", 24.0), "stairs_straight": ("Stairs (t)", 10.1), "stairs_smooth": ("Stairs (b)", 13.4),
         "bumps": ("Bumps", 14.3), "tristar": ("Tristar", 17.0), "double_torus": ("Db. torus", 25.0),
         "spiral": ("Spiral", 6.3), "jeronimos": ("Jeronimos", 20.3)}
def fastest(name, row, side):
    best = None
    for k in range(repeats):
        try:
            r = json.load(open(f"{out}/{name}.{row}.{side}.{k}.json"))["report"]
        except Exception:
            continue
        if best is None or r["fit_seconds"] < best["fit_seconds"]:
            best = r
    return best
print("| Example | row | paper T_bestfit (s) | before (s) | after (s) | paper / before | paper / after | d_H before | d_H after |")
print("|---|---|---:|---:|---:|---:|---:|---:|---:|")
for name in names:
    label, t_paper = paper[name]
    for row in ("lattice", "gamma"):
        a, b = fastest(name, row, "before"), fastest(name, row, "after")
        if a is None and b is None:
            print(f"| {label} | {row} | {t_paper} | failed | failed | | | | |")
            continue
        cell = lambda r: f"{r['fit_seconds']:.2f}" if r else "failed"
        ratio = lambda r: f"{t_paper / r['fit_seconds']:.0f}x" if r else ""
        dh = lambda r: f"{r['hausdorff_normalized']:.5f}" if r else ""
        print(f"| {label} | {row} | {t_paper} | {cell(a)} | {cell(b)} | {ratio(a)} | {ratio(b)} | {dh(a)} | {dh(b)} |")
PY
