#!/usr/bin/env bash
# Real-window test of a COMPAS FormDiagram in `voussoir view` (run under
# xvfb-run by tests/viewer.cmake): opens a copy of INPUT (a compas_tna file),
# runs horizontal then vertical to zmax (--run-step twice), then
#   - Ctrl+S opens the save dialog proposing FORM.voussoir.json (not FORM.json);
#   - typing FORM.json there is refused (a COMPAS file is never overwritten);
#   - accepting the proposal saves the Voussoir scene;
#   - Ctrl+Shift+E exports a COMPAS FormDiagram to the proposed FORM.compas.json;
#   - exporting there again asks before replacing the file: Cancel (Escape)
#     keeps it byte for byte, Replace (R) writes the export.
# Checks, independently of the viewer: the COMPAS input byte-unchanged, the
# saved scene's highest unsupported vertex at zmax and its vertical residual
# sum_j q_ij (z_i - z_j) - F_i at round-off, and `voussoir import-compas` of
# the export (exit 0) giving the saved scene's heights back.
# usage: viewer_compas_test.sh VOUSSOIR INPUT.json WORKDIR
set -euo pipefail
VOUSSOIR="$1"; INPUT="$2"; WORK="$3"; NAME=viewer_compas_test
source "$(dirname "$0")/support/viewer_window.sh"
fresh_work "$INPUT" form.json
ZMAX=2
start_viewer "$WORK/steps.jsonl" "$WORK/viewer.out" "$WORK/form.json" --recovery-dir "$WORK/recovery" \
  --run-step horizontal --run-step vertical --step-parameter vertical.zmax=$ZMAX
[ "$(count '"compas":true,"event":"open"')" -eq 1 ] || fail "the file was not opened as a COMPAS file"
wait_for 60 '"event":"step_finished"' 2
[ "$(count '"event":"step_finished".*"success":true')" -eq 2 ] || fail "a step failed"

xdotool key --window "$WID" ctrl+s
wait_for 20 '"event":"dialog","path"' 1
[ "$(last_event dialog "e['path']")" = "$WORK/form.voussoir.json" ] || fail "Ctrl+S did not propose form.voussoir.json"
type_path "$WORK/form.json"
xdotool key --window "$WID" Return
for _ in $(seq 50); do grep -q 'could not save: .*is a COMPAS file' "$WORK/viewer.out" && break; sleep 0.2; done
grep -q 'could not save: .*is a COMPAS file' "$WORK/viewer.out" || fail "saving over the COMPAS file was not refused"
[ "$(count '"event":"save"')" -eq 0 ] || fail "a save over the COMPAS file was logged"

sleep 0.3
xdotool key --window "$WID" ctrl+s
wait_for 20 '"event":"dialog","path"' 2
[ "$(last_event dialog "e['path']")" = "$WORK/form.voussoir.json" ] || fail "the second Ctrl+S proposed another path"
sleep 0.5
xdotool key --window "$WID" Return
wait_for 20 '"event":"save"'

sleep 0.3
xdotool key --window "$WID" ctrl+shift+e
wait_for 20 '"event":"dialog","path"' 3
[ "$(last_event dialog "e['title']")" = "Export COMPAS" ] || fail "Ctrl+Shift+E did not open Export COMPAS"
[ "$(last_event dialog "e['path']")" = "$WORK/form.compas.json" ] || fail "Export COMPAS did not propose form.compas.json"
sleep 0.5
xdotool key --window "$WID" Return
wait_for 20 '"event":"export_compas"'
[ "$(count '"event":"question"')" -eq 0 ] || fail "the export to a new file asked"

# The same export again would replace that file: asked, cancelled, asked, replaced.
echo '{"kept": true}' >"$WORK/form.compas.json"
for answer in Escape r; do
  sleep 0.3
  xdotool key --window "$WID" ctrl+shift+e
  wait_for 20 '"event":"dialog","path"' $([ $answer = Escape ] && echo 4 || echo 5)
  sleep 0.5
  xdotool key --window "$WID" Return
  wait_for 20 '"event":"question".*"title":"Replace file"' $([ $answer = Escape ] && echo 1 || echo 2)
  sleep 0.3
  xdotool key --window "$WID" $answer
  wait_for 20 '"event":"answer","question":"replace"' $([ $answer = Escape ] && echo 1 || echo 2)
  if [ $answer = Escape ]; then
    [ "$(last_event answer "e['answer']")" = cancel ] || fail "Escape did not cancel the replace question"
    [ "$(cat "$WORK/form.compas.json")" = '{"kept": true}' ] || fail "the cancelled export replaced the file"
    [ "$(count '"event":"export_compas"')" -eq 1 ] || fail "the cancelled export was logged"
  fi
done
wait_for 20 '"event":"export_compas"' 2
[ "$(last_event answer "e['answer']")" = replace ] || fail "R did not replace"
grep -q '"kept"' "$WORK/form.compas.json" && fail "the replaced file still holds the old text"
xdotool key --window "$WID" ctrl+q 2>/dev/null || true  # the window may be gone before the key release is sent
wait_exit 20
cmp -s "$INPUT" "$WORK/form.json" || fail "the COMPAS input file was written"

"$VOUSSOIR" import-compas "$WORK/form.compas.json" -o "$WORK/reimported.json" >"$WORK/import.out" ||
  fail "import-compas of the export failed (exit $?)"

python3 "$(dirname "$0")/support/check_scene_at_zmax.py" "$WORK/form.voussoir.json" "$ZMAX" viewer_compas_test ||
  fail "the saved scene is not in equilibrium at zmax"
python3 - "$WORK/form.voussoir.json" "$WORK/reimported.json" "$ZMAX" <<'PY' || fail "the saved scene or its COMPAS export changed"
import json, sys
scene = json.load(open(sys.argv[1]))
back = json.load(open(sys.argv[2]))
zmax = float(sys.argv[3])
v, q = scene["vertices"], scene["force_densities"]
moved = max(max(abs(a - b) for a, b in zip(p, r)) for p, r in zip(v, back["vertices"]))
print(f"viewer_compas_test: export re-imported: {len(back['vertices'])} vertices, largest coordinate change {moved:.3g}")
assert "compas" in scene, "the saved scene lost the COMPAS record"
assert len(back["vertices"]) == len(v) and back["supports"] == scene["supports"]
assert moved <= 1e-12 * max(1.0, zmax), moved
assert back["force_densities"] == q
PY
echo "$NAME: OK"
