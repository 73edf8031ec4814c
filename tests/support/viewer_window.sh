# Shared by the real-window tests of `voussoir view` (sourced; run under xvfb-run):
# start the viewer with an edit log, wait for logged events, read fields of
# them, click the buttons of a question the viewer logged, close the window as
# a window manager would. The caller sets NAME (for messages) and WORK.

fail() {
  echo "$NAME: FAIL: $*" >&2
  echo "--- viewer output:" >&2; tail -20 "$WORK"/viewer*.out >&2 2>/dev/null || true
  echo "--- edit log:" >&2; tail -20 "$LOG" >&2 2>/dev/null || true
  [ -n "${PID:-}" ] && kill "$PID" 2>/dev/null
  exit 1
}

# fresh_work SCENE [NAME]: WORK emptied (with WORK/shots for screenshots), a state folder of its own (recovery
# files and the recent-files list stay in the test's folder), SCENE copied to WORK/NAME (default scene.json).
fresh_work() {
  rm -rf "$WORK"; mkdir -p "$WORK/shots"
  export XDG_STATE_HOME="$WORK/state"
  cp "$1" "$WORK/${2:-scene.json}"
}

# start_viewer LOG OUT ARGS...: the viewer (at SIZE, default 1280x720) in the background (PID), its
# window (WID) once ready.
start_viewer() {
  LOG="$1"; local out="$2"; shift 2
  "$VOUSSOIR" view --size "${SIZE:-1280x720}" --log-edits "$LOG" "$@" >"$out" 2>&1 &
  PID=$!
  wait_for 90 '"event":"ready"'
  WID=$(xdotool search --sync --onlyvisible --name '^Voussoir' | head -1)
  [ -n "$WID" ] || fail "no viewer window"
  xdotool windowfocus --sync "$WID" 2>/dev/null || true
}

# count PATTERN: lines of LOG matching it.
count() {
  local n
  n=$(grep -c "$1" "$LOG" 2>/dev/null) || true
  echo "${n:-0}"
}

# wait_for SECONDS PATTERN [N]: until LOG has N (default 1) lines matching PATTERN.
wait_for() {
  local deadline=$((SECONDS + $1)) wanted="${3:-1}"
  until [ "$(count "$2")" -ge "$wanted" ]; do
    [ $SECONDS -lt $deadline ] || fail "timed out waiting for $2 (x$wanted) in $LOG"
    kill -0 "$PID" 2>/dev/null || fail "viewer exited early"
    sleep 0.2
  done
}

# last_event EVENT EXPRESSION: a Python expression of the last such event `e` in LOG.
last_event() {
  python3 - "$LOG" "$1" "$2" <<'PY'
import json, sys
log, name, expression = sys.argv[1:]
event = None
for line in open(log):
    e = json.loads(line)
    if e.get("event") == name:
        event = e
e = event
print(eval(expression) if e is not None else "")
PY
}

# type_path PATH: replaces the open path dialog's text. ImGui reads keys once a
# frame, and a software-rendered frame under load can take longer than 0.2 s:
# ctrl+a is pressed twice, each held 0.4 s (below X's 660 ms auto-repeat
# delay, and `a` released before ctrl so no `a` is typed).
type_path() {
  sleep 0.5
  for _ in 1 2; do
    xdotool keydown ctrl; xdotool keydown a; sleep 0.4; xdotool keyup a; xdotool keyup ctrl; sleep 0.1
  done
  xdotool type --window "$WID" "$1"
}

# click X Y: a left click at window coordinates (press and release a frame apart).
click() {
  xdotool mousemove --window "$WID" "$1" "$2"
  sleep 0.2
  xdotool mousedown 1
  sleep 0.15
  xdotool mouseup 1
}

# click_answer BUTTON: clicks that button of the question last logged.
click_answer() {
  local x y
  read -r x y <<<"$(last_event question "' '.join(str(round(v)) for v in (e['buttons']['$1'][0] + e['buttons']['$1'][2] / 2, e['buttons']['$1'][1] + e['buttons']['$1'][3] / 2))")"
  [ -n "$x" ] || fail "no question with a $1 button was logged"
  click "$x" "$y"
}

# close_window: WM_DELETE_WINDOW to the viewer's window, as a window manager's close button sends it.
close_window() { python3 "$(dirname "${BASH_SOURCE[0]}")/x11_close_window.py" "$WID" || fail "could not send WM_DELETE_WINDOW"; }

# wait_exit SECONDS: the viewer quits with exit code 0.
wait_exit() {
  for _ in $(seq $(($1 * 5))); do kill -0 "$PID" 2>/dev/null || break; sleep 0.2; done
  kill -0 "$PID" 2>/dev/null && fail "the viewer did not quit"
  wait "$PID" || fail "the viewer exited with code $?"
  PID=
}

# central_vertex_position: window coordinates of the central unsupported vertex in the form view (from
# the ready event's circle handle, which is on its power circle).
central_vertex_position() {
  last_event ready "' '.join(str(round(v)) for v in (e['circle_handle']['x'] - (max(0.0, e['circle_handle']['weight']) ** 0.5) * e['circle_handle']['pixels_per_unit'], e['circle_handle']['y']))"
}
