#!/usr/bin/env bash
# Benchmark: the rigid-body simulation's speed against real time (issue 14
# item 6: at least 10x on the ~1,200-block vault) per Bullet setting, on the
# 24-ring staggered vault (1,214 blocks) and on the block scenes given, with
# the verdict and the largest displacement so a faster setting that lets the
# assembly fall shows as such. One bench_stand process per setting.
#
#   tests/bench/bench_simulate_table.sh BENCH_STAND [SIM_SECONDS [SCENE.json ...]]
#
# SIM_SECONDS (default 1) is the simulated time of the coarse settings; steps
# finer than 1/500 s run 0.05 s (bench_stand). SETTINGS overrides the list:
# "HZ,ITERATIONS,clip|gjk,SLEEP,WARMSTART[,WORLD_T] ..." (space separated).
set -uo pipefail
bench=$(realpath "${1:?usage: bench_simulate_table.sh BENCH_STAND [SIM_SECONDS [SCENE.json ...]]}")
seconds=${2:-1}
shift 2 2>/dev/null || shift $#
settings=${SETTINGS:-"1000,200,clip,0,0.85 1000,200,clip,0,1 1000,50,clip,0,1 1000,200,gjk,0,0.85 240,50,clip,0,1 120,50,clip,1,1 60,20,gjk,1,1"}
echo "| assembly | step (s) | iterations | contacts | sleeping | warm start | steps | simulated s | ms / step | x real time | verdict | blocks moved | largest / t |"
echo "|---|---:|---:|---|---|---:|---:|---:|---:|---:|---|---:|---:|"
for setting in $settings; do
  # bench_stand's simulation rows: NAME (words) SETTING steps simulated setup wall ms/step x verdict moved max/t contacts compound.
  BENCH_STAND_NO_LP=1 BENCH_STAND_SIM="$setting" "$bench" 24 "$seconds" "$@" 2>/dev/null | awk -v setting="$setting" '
    index($0, setting) == 0 || /^stand |^staggered/ { next }
    { n = NF; name = $1; for (i = 2; i < n - 11; ++i) name = name " " $i;
      split(setting, s, ",");
      printf("| %s | 1/%s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", name, s[1], s[2],
             s[3] == "clip" ? "clipping" : "GJK", s[4] == 1 ? "yes" : "no", s[5], $(n-10), $(n-9), $(n-6), $(n-5),
             $(n-4), $(n-3), $(n-2)) }'
done
