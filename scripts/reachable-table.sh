#!/usr/bin/env bash
# Best-fit on the families of reachable targets (issue 17 item 1, docs/bestfit.md "Reachable targets"):
# writes them with bench_reachable_targets, fits each (a) on its own plan and (b) on a generated diagram
# with one or two voussoir binaries, and prints exit code and d_H / diagonal per binary; on (b) also the
# generated diagram's #V and the d_H of the target's own heights interpolated on the last binary's fit plan.
# usage: [GEN_FACTOR=F] [RISE=R] scripts/reachable-table.sh BUILD_DIR [REFINE [SEEDS [OTHER_VOUSSOIR]]]
#   GEN_FACTOR: the generated diagram's spacing over the target's comparable spacing (1); RISE: the targets' rise (0.35)
set -euo pipefail
BUILD=${1:-build}; REFINE=${2:-1}; SEEDS=${3:-1}; OTHER=${4:-}; GEN_FACTOR=${GEN_FACTOR:-1}; RISE=${RISE:-0.35}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
"$BUILD/bin/bench_reachable_targets" "$WORK" "$REFINE" "$SEEDS" "$GEN_FACTOR" "$RISE" >"$WORK/list.txt"
grep "not generated" "$WORK/list.txt" || true
BINARIES=("$BUILD/bin/voussoir")
[ -n "$OTHER" ] && BINARIES=("$OTHER" "${BINARIES[@]}")
figures() {  # exit, d_H, steps, seconds of one fit
  local bin=$1 in=$2 out=$3 code=0 start end
  start=$(date +%s.%N)
  "$bin" bestfit "$in" -o "$out" >/dev/null 2>"$out.err" || code=$?
  end=$(date +%s.%N)
  if [ "$code" = 0 ]; then
    python3 -c "import json,sys; r=json.load(open(sys.argv[1]))['report']; print('%d %.2e %d %.2f' % (0, r['hausdorff_normalized'], r['iterations'], float(sys.argv[2])))" "$out" "$(echo "$end - $start" | bc)"
  else
    local dh; dh=$(grep -o 'hausdorff_normalized [0-9.e+-]*' "$out.err" | tail -1 | awk '{print $2}')
    printf '%d %s - %.2f\n' "$code" "${dh:--}" "$(echo "$end - $start" | bc)"
  fi
}
header="| target | #V | fit"; rule="|---|---:|---|"
for b in "${BINARIES[@]}"; do header+=" | exit | d_H | steps | s"; rule+="---:|---:|---:|---:|"; done
header+=" | fit #V | interpolant d_H"; rule+="---:|---:|"
echo "$header |"; echo "$rule"
while read -r name nv _; do
  [ "$nv" = "not" ] && continue
  for part in own gen; do
    row="| $name | $nv | $part"
    for b in "${BINARIES[@]}"; do
      read -r code dh steps secs < <(figures "$b" "$WORK/${name}_$part.json" "$WORK/out.json")
      row+=" | $code | $dh | $steps | $secs"
    done
    if [ "$part" = gen ] && [ "$code" = 0 ]; then
      fit_v=$(python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['vertices']))" "$WORK/out.json")
      row+=" | $fit_v | $("$BUILD/bin/bench_reachable_targets" --interpolant "$WORK/$name.obj" "$WORK/out.json")"
    else
      row+=" | | "
    fi
    echo "$row |"
  done
done <"$WORK/list.txt"
