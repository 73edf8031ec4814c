#!/usr/bin/env bash
# Benchmark: the rigid-body simulation's speed against real time (issue 14
# item 6: at least 10x on the ~1,200-block vault) per Bullet setting, on the
# 24-ring staggered vault (1,214 blocks) and on the block scenes given, with
# the verdict and the largest displacement so a faster setting that lets the
# assembly fall shows as such. One bench_stand process per setting; the
# speed is simulated seconds over the process's CPU seconds in the
# simulation (setup included), so other work on the machine does not count.
#
#   tests/bench/bench_simulate_table.sh BENCH_STAND [SIM_SECONDS [SCENE.json ...]]
#
# SIM_SECONDS (default 1) is the simulated time of every setting. SETTINGS
# overrides the list (space separated; bench_stand's BENCH_STAND_SIM items,
# "HZ,ITERATIONS,clip|gjk,SLEEP,WARMSTART[,...][,KEY=VALUE...]"). The first
# item is main's setting before the sixth pass (no contact cache, Bullet's
# split-impulse threshold, warm start 0.85), the second today's default.
set -uo pipefail
bench=$(realpath "${1:?usage: bench_simulate_table.sh BENCH_STAND [SIM_SECONDS [SCENE.json ...]]}")
seconds=${2:-1}
shift 2 2>/dev/null || shift $#
settings=${SETTINGS:-"1000,200,clip,0,0.85,0.25,3,0,cache=0,split=-1 1000,200,clip,0,1 1000,50,clip,0,1 240,100,clip,0,1,ramp=0.5 240,30,clip,0,1,ramp=0.5 60,20,clip,0,1,ramp=0.5"}
echo "| assembly | setting | steps | simulated s | CPU s | x real time (CPU) | verdict | blocks moved | largest / t | narrow phases run / skipped |"
echo "|---|---|---:|---:|---:|---:|---|---:|---:|---:|"
for setting in $settings; do
  # bench_stand's simulation rows end: ... steps simulated setup wall ms/step x verdict moved max/t contacts
  # compound asleep all-asleep cpu x-by-cpu pairs manifolds runs reuses.
  BENCH_STAND_FULL=1 BENCH_STAND_NO_LP=1 BENCH_STAND_SIM="$setting" "$bench" 24 "$seconds" "$@" 2>/dev/null | awk -v setting="$setting" '
    index($0, setting) == 0 || /^stand |^staggered/ { next }
    { n = NF; name = $1; for (i = 2; i < n - 19; ++i) name = name " " $i;
      printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s / %s |\n", name, setting, $(n-18), $(n-17), $(n-5), $(n-4),
             $(n-12), $(n-11), $(n-10), $(n-1), $n) }'
done
