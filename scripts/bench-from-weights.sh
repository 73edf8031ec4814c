#!/usr/bin/env bash
# Benchmark of `from-weights` (issue 3 item 8, docs/performance.md "From weights").
#   scripts/bench-from-weights.sh [BUILD_DIR] [SIZES...]
# For every size N, runs tests/bench/bench_from_weights alternately in
# "baseline" mode (bare CGAL Regular_triangulation_2 insertion + one CHOLMOD
# factorisation and solve of the same Laplacian) and "from-weights" mode
# (mesh_from_weights), each row in its own process so that the peak RSS is
# per row; REPEATS runs per mode (default 5, 3 at 1M), best time kept.
# Prints a Markdown table with the ratio from-weights / baseline.
set -euo pipefail
BUILD_DIR=${1:-build}
shift || true
SIZES=${*:-1000 10000 100000 1000000}
source "$(dirname "$0")/require-built.sh"
require_built "$BUILD_DIR" bench_from_weights
BENCH="$BUILD_DIR/bin/bench_from_weights"
results=$(mktemp)
trap 'rm -f "$results"' EXIT
for n in $SIZES; do
  repeats=${REPEATS:-5}
  if [[ $n -ge 1000000 && -z ${REPEATS:-} ]]; then repeats=3; fi
  for ((r = 0; r < repeats; ++r)); do
    "$BENCH" "$n" baseline 2>/dev/null >>"$results"
    "$BENCH" "$n" from-weights 2>/dev/null >>"$results"
  done
done
echo "| points | triangles | hidden | baseline s | baseline peak MB | from-weights s | from-weights peak MB | time ratio | max rel. residual |"
echo "|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
awk '
  { key = $2; if ($1 == "baseline") { if (!(key in bt) || $3 < bt[key]) bt[key] = $3; if ($4 > bm[key]) bm[key] = $4 }
    else { if (!(key in ft) || $3 < ft[key]) ft[key] = $3; if ($4 > fm[key]) fm[key] = $4; res[key] = $8 }
    tri[key] = $6; hid[key] = $7; if (!(key in seen)) { seen[key] = 1; order[++count] = key } }
  END { for (i = 1; i <= count; ++i) { k = order[i];
          printf "| %d | %d | %d | %.3f | %.0f | %.3f | %.0f | %.2f | %s |\n", k, tri[k], hid[k], bt[k], bm[k], ft[k], fm[k], ft[k] / bt[k], res[k] } }
' "$results"
