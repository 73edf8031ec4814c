#!/usr/bin/env bash
# Real-window test of the side panel at 1600x900 (run under xvfb-run by tests/viewer.cmake), on
# examples/power/vault_hidden_vertices.json:
#   - a new status message (F12 writes a screenshot and says where, over two lines) moves nothing below
#     the status line: the first rows of the panel's body are the same pixels before and after;
#   - the hover read-out of a vertex is a box beside the cursor, inside the window;
#   - the wheel over the panel scrolls its body; F1 shows the keyboard help;
#   - a height-field mesh given as dropped (--drop) becomes the scene's best-fit target, and is saved.
# usage: viewer_panel_test.sh VOUSSOIR SOURCE_DIR WORKDIR
set -euo pipefail
VOUSSOIR="$1"; SOURCE="$2"; WORK="$3"; NAME=viewer_panel_test
source "$(dirname "$0")/support/viewer_window.sh"
fresh_work "$SOURCE/examples/power/vault_hidden_vertices.json"
SIZE=1600x900
start_viewer "$WORK/panel.jsonl" "$WORK/viewer.out" "$WORK/scene.json" --screenshot-dir "$WORK/shots"
read -r PANEL BODY <<<"$(last_event ready "' '.join(str(round(v)) for v in (e['panel']['width'], e['panel']['body_top']))")"
[ "$BODY" -gt 100 ] || fail "no panel body top in the ready event"
xdotool mousemove --window "$WID" 5 895  # not over a view: no read-out
sleep 0.5
import -window root "$WORK/before.png"
xdotool key --window "$WID" F12
for _ in $(seq 50); do grep -q "view: screenshot" "$WORK/viewer.out" && break; sleep 0.1; done
sleep 0.5
import -window root "$WORK/after.png"
# The edit section's first rows (the frame-time line further down changes every frame).
crop() { convert "$1" -crop "${PANEL}x160+0+${BODY}" +repage "$2"; }
crop "$WORK/before.png" "$WORK/body_before.png"
crop "$WORK/after.png" "$WORK/body_after.png"
MOVED=$(compare -metric AE "$WORK/body_before.png" "$WORK/body_after.png" null: 2>&1 || true)
[ "$MOVED" = "0" ] || fail "the panel's body moved when the status line changed ($MOVED pixels differ)"
STATUS_CHANGED=$(compare -metric AE "$WORK/before.png" "$WORK/after.png" null: 2>&1 || true)
[ "${STATUS_CHANGED%% *}" != "0" ] || fail "the status line did not change (no screenshot message?)"

# Hover a vertex of the form view: the read-out beside the cursor, inside the window.
read -r VX VY <<<"$(central_vertex_position)"
VERTEX=$(last_event ready "e['circle_handle']['vertex']")
SHOWN=$(count '"event":"hover_readout"')
xdotool mousemove --window "$WID" "$VX" "$VY"; sleep 0.2
xdotool mousemove --window "$WID" $((VX + 1)) "$VY"
wait_for 20 '"event":"hover_readout"' $((SHOWN + 1))
python3 - "$LOG" "$VERTEX" <<'PY' || fail "the hover read-out is not beside the cursor inside the 1600x900 window"
import json, sys
e = [json.loads(l) for l in open(sys.argv[1]) if '"hover_readout"' in l][-1]
x, y, w, h = e["rect"]; mx, my = e["mouse"]
assert e["kind"] == "vertex" and e["index"] == int(sys.argv[2]), e
assert 0 <= x and x + w <= 1600 and 0 <= y and y + h <= 900, e
assert abs(x - mx) < 80 and abs(y - my) < 80, e
print(f"read-out of vertex {e['index']} at ({x:.0f}, {y:.0f}) {w:.0f}x{h:.0f}, cursor ({mx:.0f}, {my:.0f})")
PY

# The wheel over the panel's body scrolls it; F1 toggles the help.
xdotool mousemove --window "$WID" 150 $((BODY + 200))
for _ in 1 2 3; do xdotool click --window "$WID" 5; sleep 0.1; done
wait_for 20 '"event":"panel_scroll"'
[ "$(last_event panel_scroll "int(e['scroll'] > 0 and e['scroll_max'] > 0)")" = "1" ] || fail "the panel did not scroll"
xdotool key --window "$WID" F1
wait_for 20 '"event":"help","shown":true'
xdotool key --window "$WID" F1
wait_for 20 '"event":"help","shown":false'
xdotool key --window "$WID" ctrl+q 2>/dev/null || true
wait_exit 20

# A dropped target mesh: the best-fit input keeps its domain and gets the mesh as its target.
cp "$SOURCE/examples/bestfit/bumps.json" "$WORK/bumps.json"
start_viewer "$WORK/drop.jsonl" "$WORK/viewer_drop.out" "$WORK/bumps.json" --drop "$SOURCE/examples/bestfit/dome.obj"
wait_for 20 '"event":"drop"'
wait_for 20 '"label":"best-fit target"'
xdotool key --window "$WID" ctrl+s
wait_for 20 '"event":"save"'
xdotool key --window "$WID" ctrl+q 2>/dev/null || true
wait_exit 20
python3 - "$WORK/bumps.json" "$SOURCE/examples/bestfit/bumps.json" <<'PY' || fail "the saved scene does not have the dropped target"
import json, os, sys
saved, original = (json.load(open(p)) for p in sys.argv[1:])
assert os.path.basename(saved["bestfit"]["target"]["mesh"]) == "dome.obj", saved["bestfit"]["target"]
assert saved["bestfit"]["domain"] == original["bestfit"]["domain"]
PY
echo "$NAME: OK"
