#!/usr/bin/env bash
# Real-window test of the Display section's controls (run under xvfb-run by
# tests/viewer.cmake) on SCENE: opens the section, then clicks the colour scale
# linear -> log -> quantile, then Grid off, then Axes off, taking an F12
# screenshot after each (once the viewer has logged the change, and the file is
# written). Checks on the panes' pixels (their rectangles from the ready event):
#   - log and quantile each recolour the networks: the form pane changes;
#   - Grid off changes the 3D pane only (form and force panes identical);
#   - Axes off changes the 3D pane's bottom right corner (the triad) and nothing
#     outside it, nor the other panes.
# usage: viewer_display_test.sh VOUSSOIR SCENE WORKDIR
set -euo pipefail
VOUSSOIR="$1"; SCENE="$2"; WORK="$3"; NAME=viewer_display_test
source "$(dirname "$0")/support/viewer_window.sh"
fresh_work "$SCENE"
SIZE=1600x900 start_viewer "$WORK/display.jsonl" "$WORK/viewer.out" "$WORK/scene.json" --screenshot-dir "$WORK/shots"

# control_y NAME: the top of the Display control last logged under NAME (window pixels; empty if none).
control_y() { last_event controls "round(e['rects']['$1'][1]) if '$1' in e['rects'] else ''"; }

# scroll_to NAME: wheel over the panel's body until that control is in view. After each batch of notches it
# waits until the logged scroll has taken all of them (75 px each, ImGui's 5 lines of the 15 px font, clamped
# to the body's range), so the rectangles read next are the ones drawn after the scroll, not those of a frame
# between notches (the frame that scrolls logs panel_scroll after the controls it moved).
scroll_to() {
  local y k s
  for _ in $(seq 40); do
    y=$(control_y "$1")
    [ -n "$y" ] || fail "no Display control $1 was logged"
    [ "$y" -gt 860 ] || [ "$y" -lt "$BODY" ] || return 0
    # A few notches at once while it is far, one when it is near; down (button 5) scrolls by +75 px.
    k=$(( (y > 860 ? y - 860 : BODY - y) / 75 + 1 ))
    s=$(last_event panel_scroll "round(e['scroll'])"); s=$(( ${s:-0} + (y > 860 ? 75 : -75) * k ))
    xdotool mousemove --window "$WID" 150 $((BODY + 100))
    xdotool click --window "$WID" --repeat "$k" --delay 30 $([ "$y" -gt 860 ] && echo 5 || echo 4)
    wait_scroll "$s"
  done
  fail "could not scroll the Display control $1 into view (y $(control_y "$1"))"
}

# wait_scroll S: until the last panel_scroll event is at S clamped to [0, its scroll_max].
wait_scroll() {
  local deadline=$((SECONDS + 60))
  until [ "$(last_event panel_scroll "round(e['scroll']) == max(0, min($1, round(e['scroll_max'])))")" = True ]; do
    [ $SECONDS -lt $deadline ] || fail "timed out waiting for the panel's scroll at $1 (last: $(last_event panel_scroll "e"))"
    kill -0 "$PID" 2>/dev/null || fail "viewer exited early"
    sleep 0.2
  done
}

# click_control NAME PATTERN: scrolls the Display control NAME into view, clicks it, and waits for PATTERN
# in the log before the mouse leaves it (the viewer reads the pointer where it is when its frame starts, so
# a pointer moved away before that frame would click elsewhere), then moves off it: no tooltip in the next
# screenshot.
click_control() {
  scroll_to "$1"
  local x y
  read -r x y <<<"$(last_event controls "' '.join(str(round(v)) for v in (e['rects']['$1'][0] + min(8, e['rects']['$1'][2] / 2), e['rects']['$1'][1] + e['rects']['$1'][3] / 2))")"
  click "$x" "$y"
  wait_for 60 "$2"
  xdotool mousemove --window "$WID" 5 5
}

# shot NAME: an F12 screenshot, moved to WORK/NAME.png once the viewer says it is written.
shot() {
  local before deadline=$((SECONDS + 60))
  before=$(grep -c "screenshot $WORK/shots" "$WORK/viewer.out" || true)
  xdotool key --window "$WID" F12
  until [ "$(grep -c "screenshot $WORK/shots" "$WORK/viewer.out" || true)" -gt "$before" ]; do
    [ $SECONDS -lt $deadline ] || fail "timed out waiting for the screenshot line for $1 in $WORK/viewer.out"
    kill -0 "$PID" 2>/dev/null || fail "viewer exited early"
    sleep 0.1
  done
  local file
  file=$(grep -o "screenshot $WORK/shots/[^ ]*\.png" "$WORK/viewer.out" | tail -1 | cut -d' ' -f2)
  [ -n "$file" ] && [ -f "$file" ] || fail "no screenshot for $1"
  mv "$file" "$WORK/$1.png"
}

# A pane (0 3D, 1 form, 2 force) from the ready event: WxH+X+Y for convert -crop.
pane() { last_event ready "'%dx%d+%d+%d' % tuple(round(v) for v in (e['panes'][$1][2], e['panes'][$1][3], e['panes'][$1][0], e['panes'][$1][1]))"; }
# differ A B GEOMETRY: pixels of the region that differ between two screenshots.
differ() {
  local n
  n=$(compare -metric AE -extract "$3" "$WORK/$1.png" "$WORK/$2.png" null: 2>&1 || true)
  echo "${n%% *}"
}

BODY=$(last_event ready "round(e['panel']['body_top'])")
xdotool mousemove --window "$WID" 5 5  # over the panel, away from the views: no hover
wait_for 60 '"event":"controls"'
click_control header '"open":true'
wait_for 60 '"rects":{.*"quantile"'
shot linear
click_control log '"event":"display".*"scale":"log"'
shot log
click_control quantile '"event":"display".*"scale":"quantile"'
shot quantile
click_control grid '"event":"display".*"grid":false'
shot no_grid
click_control axes '"axes":false,"event":"display"'
shot no_axes
xdotool key --window "$WID" ctrl+q
wait_exit 20

SURFACE=$(pane 0); FORM=$(pane 1); FORCE=$(pane 2)
# The triad's corner of the 3D pane (the bottom right 90 x 90 pixels) and the rest above it.
read -r PX PY PW PH <<<"$(last_event ready "' '.join(str(round(v)) for v in e['panes'][0])")"
CORNER="90x90+$((PX + PW - 90))+$((PY + PH - 90))"
ABOVE="${PW}x$((PH - 90))+${PX}+${PY}"
report() { echo "$NAME: $1: $2 pixels differ"; }
n=$(differ linear log "$FORM"); report "form pane, linear -> log" "$n"
[ "$n" -gt 200 ] || fail "the log scale did not recolour the form pane ($n pixels)"
n=$(differ log quantile "$FORM"); report "form pane, log -> quantile" "$n"
[ "$n" -gt 200 ] || fail "the quantile scale did not recolour the form pane ($n pixels)"
n=$(differ quantile no_grid "$SURFACE"); report "3D pane, grid off" "$n"
[ "$n" -gt 200 ] || fail "Grid off did not change the 3D pane ($n pixels)"
for region in "$FORM" "$FORCE"; do
  n=$(differ quantile no_grid "$region"); report "pane $region, grid off" "$n"
  [ "$n" = 0 ] || fail "Grid off changed a 2D pane ($region: $n pixels)"
done
n=$(differ no_grid no_axes "$CORNER"); report "3D pane's corner, axes off" "$n"
[ "$n" -gt 50 ] || fail "Axes off did not remove the triad ($n pixels)"
for region in "$ABOVE" "$FORM" "$FORCE"; do
  n=$(differ no_grid no_axes "$region"); report "region $region, axes off" "$n"
  [ "$n" = 0 ] || fail "Axes off changed more than the triad ($region: $n pixels)"
done
echo "$NAME: OK"
