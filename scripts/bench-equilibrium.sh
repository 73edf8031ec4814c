#!/usr/bin/env bash
# Vertical equilibrium vs one bare CHOLMOD factorisation of the same matrix,
# on square grids of 10^3 .. 10^6 vertices; each row is two separate
# processes run back to back. Prints a Markdown table (docs/performance.md).
#   scripts/bench-equilibrium.sh [BUILD_DIR]
set -euo pipefail
BUILD_DIR=${1:-build}
source "$(dirname "$0")/require-built.sh"
require_built "$BUILD_DIR" bench_equilibrium
BENCH="$BUILD_DIR/bin/bench_equilibrium"
echo "| vertices | voussoir equilibrium (s) | bare CHOLMOD factorisation (s) | ratio | peak RSS voussoir / bare (MB) | max relative residual |"
echo "|---:|---:|---:|---:|---:|---:|"
for n in 1000 10000 100000 1000000; do
  repeats=5; [ "$n" -ge 1000000 ] && repeats=2
  read -r _ v t_bare m_bare _ < <("$BENCH" bare "$n" "$repeats")
  read -r _ _ t_ours m_ours residual < <("$BENCH" voussoir "$n" "$repeats")
  ratio=$(python3 -c "print(f'{$t_ours/$t_bare:.2f}')")
  printf "| %s | %.4f | %.4f | %s | %.0f / %.0f | %s |\n" "$v" "$t_ours" "$t_bare" "$ratio" "$m_ours" "$m_bare" "$residual"
done
