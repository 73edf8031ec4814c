#!/usr/bin/env bash
# Builds the libFuzzer harnesses (tests/fuzz/; clang 14, AddressSanitizer and
# UndefinedBehaviorSanitizer) in their own folder and runs each for a given
# time on a corpus seeded from examples/ and tests/data/. Prints one line per
# harness: runs, coverage, corpus size, and whether it found anything; a
# finding is left in OUT/<harness>/ (copy it to tests/fuzz/regressions/<name>/
# so tests/test_fuzz_regressions.cpp keeps it fixed).
#   usage: scripts/fuzz.sh [SECONDS_PER_HARNESS [BUILD_DIR [OUT]]]
#   defaults: 60 s, ./build-fuzz, ./out/fuzz; HARNESSES="fuzz_scene_reader ..." to choose,
#   NICE=10 to leave the machine to other work, SKIP_BUILD=1 when the harnesses are built.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
SECONDS_PER=${1:-60}
BUILD=${2:-$ROOT/build-fuzz}
OUT=${3:-$PWD/out/fuzz}
HARNESSES=${HARNESSES:-fuzz_scene_reader fuzz_target_readers fuzz_compas_reader fuzz_commands}
bash "$ROOT/scripts/install-deps.sh"  # clang, libFuzzer and the sanitizer runtimes
[ -f "$BUILD/build.ninja" ] || CC=clang CXX=clang++ cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DVOUSSOIR_FUZZ=ON -DVOUSSOIR_BUILD_TESTS=OFF -DVOUSSOIR_BUILD_BENCHMARKS=OFF >/dev/null
targets=()
for h in $HARNESSES; do targets+=(--target "$h"); done
[ "${SKIP_BUILD:-0}" = 1 ] || cmake --build "$BUILD" -j"$(nproc)" "${targets[@]}" >/dev/null

seed() {  # seed HARNESS DIR: the harness's seeds
  local harness=$1 dir=$2
  mkdir -p "$dir"
  case "$harness" in
    fuzz_scene_reader)
      find "$ROOT/examples" "$ROOT/tests/data" -name '*.json' -size -2M -exec cp {} "$dir/" \; ;;
    fuzz_compas_reader)
      cp "$ROOT"/tests/data/compas/*.json "$dir/" ;;
    fuzz_target_readers)
      printf '\0v 0 0 0\nv 1 0 0\nv 1 1 1\nv 0 1 0\nf 1 2 3\nf 1 3 4\n' > "$dir/obj"
      printf '\1ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 1\n3 0 1 2\n' > "$dir/ply"
      printf '\2OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 1\n0 1 0\n3 0 1 2\n3 0 2 3\n' > "$dir/off"
      printf '\4sin(x) * cos(y) + 1 - x^2' > "$dir/formula"
      { printf '\0'; cat "$ROOT/examples/bestfit/dome.obj"; } > "$dir/dome_obj"
      if [ -f "$ROOT/examples/bestfit/heightmap.png" ]; then { printf '\3'; cat "$ROOT/examples/bestfit/heightmap.png"; } > "$dir/png"; fi ;;
    fuzz_commands)  # tests/fuzz/command_seeds.txt: COMMAND|OPTIONS|SCENE; a seed is the command's byte, OPTIONS, NUL, SCENE
      local names=(equilibrium smooth remesh edit form-diagram bestfit export from-weights fit-weights weights-from-reciprocal
                   blocks stand horizontal vertical import-compas export-compas pattern) k=0 name options scene index
      grep -v '^#' "$ROOT/tests/fuzz/command_seeds.txt" | while IFS='|' read -r name options scene; do
        for index in "${!names[@]}"; do [ "${names[$index]}" = "$name" ] && break; done
        { printf "\\$(printf '%03o' "$index")%s\0" "$options"; [ -z "$scene" ] || cat "$ROOT/$scene"; } > "$dir/seed_$k"
        k=$((k + 1))
      done ;;
  esac
  for f in "$ROOT/tests/fuzz/regressions/${harness#fuzz_}"/*; do [ -f "$f" ] && cp "$f" "$dir/"; done
  return 0
}

status=0
echo "| harness | seconds | runs | coverage (cov) | features (ft) | corpus | findings |"
echo "|---|---:|---:|---:|---:|---:|---|"
for h in $HARNESSES; do
  corpus="$OUT/$h/corpus"; findings="$OUT/$h/findings"
  mkdir -p "$corpus" "$findings"
  seed "$h" "$OUT/$h/seeds"
  set +e
  dict=() timeout=10
  if [ "$h" = fuzz_commands ]; then
    timeout=30  # the harness caps each input's work (tests/fuzz/command_input.h): one past this is a finding
    # the options' names, so that mutations find them
    grep -oh 'add_\(option\|flag\)("[^"]*"' "$ROOT"/app/cli/command_*.cpp | sed 's/.*("//; s/"$//' | tr ',' '\n' |
      grep '^-' | sort -u | sed 's/.*/"&"/' > "$OUT/$h/options.dict"
    dict=(-dict="$OUT/$h/options.dict")
  fi
  nice -n "${NICE:-0}" "$BUILD/bin/$h" -max_total_time="$SECONDS_PER" -max_len=65536 -timeout="$timeout" -rss_limit_mb=2048 \
    -report_slow_units=10 \
    "${dict[@]}" -artifact_prefix="$findings/" -print_final_stats=1 "$corpus" "$OUT/$h/seeds" > "$OUT/$h/log.txt" 2>&1
  code=$?
  set -e
  runs=$(grep -ao 'stat::number_of_executed_units: *[0-9]*' "$OUT/$h/log.txt" | grep -o '[0-9]*$' || echo "?")
  cov=$(grep -ao 'cov: [0-9]*' "$OUT/$h/log.txt" | tail -1 | grep -o '[0-9]*' || echo "?")
  ft=$(grep -ao 'ft: [0-9]*' "$OUT/$h/log.txt" | tail -1 | grep -o '[0-9]*' || echo "?")
  size=$(ls "$corpus" | wc -l)
  # A slow unit (over 10 s) is reported beside the verdict, not a finding: timeouts (-timeout), crashes, leaks and OOMs are.
  found=$(ls "$findings" | grep -vc '^slow-unit-' || true)
  slow=$(ls "$findings" | grep -c '^slow-unit-' || true)
  slowest=$(grep -ao 'Slowest unit: [0-9]* s' "$OUT/$h/log.txt" | tail -1 | grep -o '[0-9]* s' || true)
  verdict="none"
  if [ "$code" -ne 0 ] || [ "$found" -gt 0 ]; then verdict="$found in $findings (exit $code; see $OUT/$h/log.txt)"; status=1; fi
  [ "$slow" -eq 0 ] || verdict="$verdict; $slow slow unit(s) over 10 s (slowest $slowest), not findings"
  echo "| $h | $SECONDS_PER | $runs | $cov | $ft | $size | $verdict |"
done
exit $status
