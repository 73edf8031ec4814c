#!/usr/bin/env bash
# Benchmark: `voussoir stand` (the rigid-block LP, then the least friction)
# with two bench_stand binaries side by side (issue 14 item 6: the LP on the
# ~1,200-block vault within 1 s). Runs BEFORE and AFTER alternately REPEATS
# times on the 24-ring staggered vault (1,214 blocks) and on the block scenes
# given, and prints one table with every run's row from each binary.
#
#   tests/bench/bench_stand_table.sh BEFORE/bench_stand AFTER/bench_stand [REPEATS [SCENE.json ...]]
# BENCH_STAND_NO_VAULT=1: the scenes only (the vault's least friction takes
# most of a run), so the vault and the scenes fit separate build-queue slots.
set -uo pipefail
before=$(realpath "${1:?usage: bench_stand_table.sh BEFORE AFTER [REPEATS [SCENE.json ...]]}")
after=$(realpath "${2:?usage: bench_stand_table.sh BEFORE AFTER [REPEATS [SCENE.json ...]]}")
repeats=${3:-3}
shift 3 2>/dev/null || shift $#
echo "| binary | run | assembly | blocks | unknowns | verdict | LP s | least-mu s | least-mu LPs | total s | least mu |"
echo "|---|---|---|---:|---:|---|---:|---:|---:|---:|---:|"
for ((k = 1; k <= repeats; ++k)); do
  for side in before after; do
    binary=$before; [ "$side" = after ] && binary=$after
    # bench_stand's rows, read from the right: name (words) blocks unknowns
    # verdict (1 or 3 words) LP-s margins-s LPs total-s least-mu.
    "$binary" 24 0 "$@" 2>/dev/null | awk -v side="$side" -v run="$k" '
      /^stand |^staggered|^ |^$/ { next }
      { n = NF; mu = $n; if ($(n-1) == ">") { mu = "> " $n; --n }
        w = ($(n-5) == "stand" && $(n-6) == "not") ? 3 : 1;
        verdict = (w == 3) ? "does not stand" : $(n-5);
        name = $1; for (i = 2; i <= n - 7 - w; ++i) name = name " " $i;
        printf("| %s | %d | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", side, run, name, $(n-6-w), $(n-5-w),
               verdict, $(n-4), $(n-3), $(n-2), $(n-1), mu) }'
  done
done
