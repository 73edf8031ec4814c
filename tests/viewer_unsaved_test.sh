#!/usr/bin/env bash
# Real-window test of the unsaved-changes question (run under xvfb-run by tests/viewer.cmake):
# after an edit (a vertex clicked into a support),
#   - Ctrl+Q asks; Cancel (Escape) keeps the viewer running;
#   - Ctrl+O with another scene's path asks before opening it; Cancel keeps the edited scene;
#   - closing the window (WM_DELETE_WINDOW, a window manager's close button) asks; Discard quits;
# the scene file is never written, the edit's recovery file is removed by Discard; a clean scene quits
# on Ctrl+Q without a question.
# usage: viewer_unsaved_test.sh VOUSSOIR SCENE.json WORKDIR
set -euo pipefail
VOUSSOIR="$1"; SCENE="$2"; WORK="$3"; NAME=viewer_unsaved_test
source "$(dirname "$0")/support/viewer_window.sh"
fresh_work "$SCENE"
cp "$SCENE" "$WORK/other.json"
RECOVERY="$WORK/recovery"
start_viewer "$WORK/edits.jsonl" "$WORK/viewer.out" "$WORK/scene.json" --recovery-dir "$RECOVERY" \
  --autosave-seconds 0.3 --screenshot-dir "$WORK"
read -r VX VY <<<"$(central_vertex_position)"
xdotool key --window "$WID" 3
sleep 0.3
click "$VX" "$VY"
wait_for 20 '"event":"toggle_support"'
wait_for 20 '"event":"autosave"'

xdotool key --window "$WID" ctrl+q
wait_for 20 '"title":"Unsaved changes"' 1
xdotool key --window "$WID" Escape
wait_for 20 '"answer":"cancel"' 1
sleep 0.5
kill -0 "$PID" 2>/dev/null || fail "Cancel did not keep the viewer running"

xdotool key --window "$WID" ctrl+o
wait_for 60 '"event":"dialog","path"' 1  # keys typed before the dialog's frame would go to no field
type_path "$WORK/other.json"
xdotool key --window "$WID" Return
wait_for 20 '"title":"Unsaved changes"' 2
click_answer cancel
wait_for 20 '"answer":"cancel"' 2
[ "$(count '"event":"open"')" -eq 1 ] || fail "the other scene was opened although Cancel was clicked"

close_window
wait_for 20 '"event":"close_requested"'
wait_for 20 '"title":"Unsaved changes"' 3
click_answer discard
wait_exit 20
cmp -s "$SCENE" "$WORK/scene.json" || fail "the scene file was written"
[ -z "$(ls -A "$RECOVERY" 2>/dev/null)" ] || fail "Discard left the recovery file: $(ls "$RECOVERY")"

# A scene without changes closes at once.
start_viewer "$WORK/clean.jsonl" "$WORK/viewer_clean.out" "$WORK/scene.json" --recovery-dir "$RECOVERY"
close_window
wait_exit 20
[ "$(count '"event":"question"')" -eq 0 ] || fail "a clean scene asked before closing"
echo "$NAME: OK"
