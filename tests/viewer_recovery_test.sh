#!/usr/bin/env bash
# Real-window test of the recovery of unsaved changes (run under xvfb-run by tests/viewer.cmake):
#   1. `voussoir view` on a scene; an edit (a vertex clicked into a support); the autosave writes the
#      scene's own recovery file; the viewer is killed (kill -9, as a crash);
#   2. the viewer again on the same scene asks to restore; the Restore button is clicked; Ctrl+S saves;
#      the saved scene equals the recovery file (the edit is in it) and the recovery file is gone;
#   3. a recovery file of another scene is never offered for this one.
# usage: viewer_recovery_test.sh VOUSSOIR SCENE.json WORKDIR
set -euo pipefail
VOUSSOIR="$1"; SCENE="$2"; WORK="$3"; NAME=viewer_recovery_test
source "$(dirname "$0")/support/viewer_window.sh"
fresh_work "$SCENE"
RECOVERY="$WORK/recovery"
ARGS=(--recovery-dir "$RECOVERY" --autosave-seconds 0.3 --screenshot-dir "$WORK")

# 1. Edit, autosave, crash.
start_viewer "$WORK/first.jsonl" "$WORK/viewer1.out" "$WORK/scene.json" "${ARGS[@]}"
read -r VX VY <<<"$(central_vertex_position)"
VERTEX=$(last_event ready "e['circle_handle']['vertex']")
xdotool key --window "$WID" 3   # supports mode
sleep 0.3
click "$VX" "$VY"
wait_for 20 '"event":"toggle_support"'
wait_for 20 '"event":"autosave"'
kill -9 "$PID"; wait "$PID" 2>/dev/null || true; PID=
FILES=("$RECOVERY"/scene-*.json)
[ "${#FILES[@]}" -eq 1 ] && [ -f "${FILES[0]}" ] || fail "expected one recovery file scene-<hash>.json in $RECOVERY"
cp "${FILES[0]}" "$WORK/kept.json"
python3 - "$WORK/kept.json" "$VERTEX" <<'PY' || fail "the recovery file does not hold the edit"
import json, sys
assert int(sys.argv[2]) in json.load(open(sys.argv[1]))["supports"]
PY

# 3 (first half). Another scene with the same stem elsewhere: not offered.
mkdir -p "$WORK/other"; cp "$SCENE" "$WORK/other/scene.json"
start_viewer "$WORK/other.jsonl" "$WORK/viewer_other.out" "$WORK/other/scene.json" "${ARGS[@]}"
sleep 1
[ "$(count '"event":"question"')" -eq 0 ] || fail "a recovery file of another scene was offered"
xdotool key --window "$WID" ctrl+q 2>/dev/null || true
wait_exit 20

# 2. Start again: restore, save, compare.
start_viewer "$WORK/second.jsonl" "$WORK/viewer2.out" "$WORK/scene.json" "${ARGS[@]}"
wait_for 20 '"title":"Restore unsaved changes"'
click_answer restore
wait_for 20 '"answer":"restore"'
xdotool key --window "$WID" ctrl+s
wait_for 20 '"event":"save"'
[ ! -e "${FILES[0]}" ] || fail "the recovery file is still there after saving"
xdotool key --window "$WID" ctrl+q 2>/dev/null || true
wait_exit 20
python3 - "$WORK/kept.json" "$WORK/scene.json" "$SCENE" <<'PY' || fail "the saved scene is not the recovered one"
import json, sys
kept, saved, original = (json.load(open(p)) for p in sys.argv[1:])
assert kept == saved, "saved scene differs from the recovery file"
assert saved["supports"] != original["supports"], "the edit is not in the saved scene"
print(f"{sys.argv[0]}: supports {len(original['supports'])} -> {len(saved['supports'])}, saved == recovery file")
PY
echo "$NAME: OK"
