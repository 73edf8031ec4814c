#!/usr/bin/env bash
# Real-window test of `voussoir view` (run under xvfb-run by tests/viewer.cmake):
# starts the viewer on a weighted scene, drags the central power circle with
# xdotool, saves (Ctrl+S), undoes (Ctrl+Z), quits (Ctrl+Q, then D: discard the undo), and asserts that
#   - the logged weight edit changed the weight and the surface heights,
#   - the saved scene has the new weight and different heights,
#   - a screenshot after the drag differs from one before it,
#   - with --keep-topology (QP edit), the saved triangulation is the original one.
# usage: viewer_window_test.sh VOUSSOIR SCENE.json WORKDIR [EXTRA VIEWER ARGUMENTS...]
set -euo pipefail
VOUSSOIR="$1"; SCENE="$2"; WORK="$3"; shift 3
rm -rf "$WORK"; mkdir -p "$WORK"
NAME=viewer_window_test
source "$(dirname "$0")/support/viewer_window.sh"
export XDG_STATE_HOME="$WORK/state"  # recovery files and the recent-files list stay in the test's folder
cp "$SCENE" "$WORK/scene.json"
cp "$SCENE" "$WORK/original.json"
logged() { grep -q "$1" "$LOG" 2>/dev/null; }

start_viewer "$WORK/edits.jsonl" "$WORK/viewer.out" "$WORK/scene.json" --screenshot-dir "$WORK" "$@"
sleep 1
import -window root "$WORK/before.png"

read -r HX HY W0 <<<"$(python3 -c "
import json,sys
for line in open('$LOG'):
    e = json.loads(line)
    if e.get('event') == 'ready': h = e['circle_handle']; print(round(h['x']), round(h['y']), h['weight'])
")"
drag_circle() {
  echo "dragging the power circle at ($HX, $HY), weight $W0"
  xdotool mousemove --window "$WID" "$HX" "$HY"
  sleep 0.5
  xdotool mousedown 1
  for step in 1 2 3 4 5 6 7 8 9 10 11 12; do
    xdotool mousemove --window "$WID" $((HX + 3 * step)) "$HY"
    sleep 0.15
  done
  sleep 0.5
  xdotool mouseup 1
}
drag_circle
# Injected input under Xvfb can be lost (a press the window never sees): one
# more gesture before failing; a viewer that ignores drags fails both.
for _ in $(seq 20); do logged '"event":"weight_drag"' && break; sleep 0.5; done
if ! logged '"event":"weight_drag"'; then
  echo "viewer_window_test: no weight_drag event after the first gesture; repeating it" >&2
  drag_circle
fi
wait_for 60 '"event":"weight_drag"'
# Move away so the hover highlight does not hide the change, let it redraw.
xdotool mousemove --window "$WID" 5 700
sleep 2
import -window root "$WORK/after.png"

xdotool key --window "$WID" ctrl+s
wait_for 30 '"event":"save"'
xdotool key --window "$WID" ctrl+z
wait_for 30 '"event":"undo"'
# The undo left unsaved changes: Ctrl+Q asks, D discards them and quits. The
# viewer may close its window before xdotool sends the key releases
# (BadWindow): what matters is that it quits.
xdotool key --window "$WID" ctrl+q
wait_for 30 '"title":"Unsaved changes"'
xdotool key --window "$WID" d 2>/dev/null || true
wait_exit 30

DIFFERENT=$(compare -metric AE "$WORK/before.png" "$WORK/after.png" null: 2>&1 || true)
echo "pixels that differ between the screenshots: $DIFFERENT"
python3 - "$LOG" "$WORK/original.json" "$WORK/scene.json" "$DIFFERENT" <<'PY'
import json, sys
log, original, saved, different = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
events = [json.loads(l) for l in open(log)]
drag = [e for e in events if e.get("event") == "weight_drag"][0]
assert abs(drag["weight_after"] - drag["weight_before"]) > 1e-6 * max(1.0, abs(drag["weight_before"])), drag
assert drag["max_height_change"] > 1e-6, drag
a, b = json.load(open(original)), json.load(open(saved))
v = drag["vertex"]
assert abs(b["weights"][v] - a["weights"][v]) > 1e-9, "saved weight unchanged"
dz = max(abs(p[2] - q[2]) for p, q in zip(a["vertices"], b["vertices"]))
assert dz > 1e-6, "saved surface unchanged"
assert float(different.split()[0]) > 100, "screenshots do not differ"
if drag["solver"].startswith("keep topology"):
    # The QP edit (Liu Eq. 15) keeps the triangulation.
    assert sorted(map(sorted, a["faces"])) == sorted(map(sorted, b["faces"])), "topology changed"
print(f"viewer_window_test: OK: weight {drag['weight_before']:.4g} -> {drag['weight_after']:.4g}, "
      f"max |dz| {drag['max_height_change']:.3g} ({drag['solver']}, {drag['solve_ms']:.2f} ms), "
      f"saved max |dz| {dz:.3g}, {different.split()[0]} pixels differ")
PY
