#!/usr/bin/env bash
# Real-window test of the blocks view (run under xvfb-run by tests/blocks_export.cmake):
# opens a scene with blocks in `voussoir view`, checks the blocks pane is shown,
# hovers the middle of it with xdotool and asserts that the hovered block's
# highlight (magenta) appears in the blocks pane and its plan footprint in the
# form pane, where there was none before; then quits with Ctrl+Q.
# usage: viewer_blocks_window_test.sh VOUSSOIR SCENE.json WORKDIR
set -euo pipefail
VOUSSOIR="$1"; SCENE="$2"; WORK="$3"
rm -rf "$WORK"; mkdir -p "$WORK"
export XDG_STATE_HOME="$WORK/state"  # the viewer's recent-files list stays in the test's folder
LOG="$WORK/edits.jsonl"
fail() {
  echo "viewer_blocks_window_test: FAIL: $*" >&2
  tail -20 "$WORK/viewer.out" >&2 2>/dev/null || true
  [ -n "${PID:-}" ] && kill "$PID" 2>/dev/null
  exit 1
}
"$VOUSSOIR" view "$SCENE" --size 1280x720 --log-edits "$LOG" --recovery "$WORK/recovery.json" \
  --screenshot-dir "$WORK" >"$WORK/viewer.out" 2>&1 &
PID=$!
deadline=$((SECONDS + 90))
until grep -q '"event":"ready"' "$LOG" 2>/dev/null; do
  [ $SECONDS -lt $deadline ] || fail "timed out waiting for the viewer"
  kill -0 "$PID" 2>/dev/null || fail "viewer exited early"
  sleep 0.5
done
WID=$(xdotool search --sync --onlyvisible --name '^Voussoir' | head -1)
[ -n "$WID" ] || fail "no viewer window"
# Pane rectangles (x y w h) of the form and blocks views from the ready event.
read -r FX FY FW FH BX BY BW BH <<<"$(python3 -c "
import json
for line in open('$LOG'):
    e = json.loads(line)
    if e.get('event') == 'ready':
        p = e['panes']
        print(*[round(v) for v in p[1] + p[3]])
")"
[ "${BW:-0}" -gt 100 ] || fail "the blocks pane is not shown (width ${BW:-none})"
# Fraction of a pane's pixels in the highlight colour.
magenta() { convert "$1" -crop "$4x$5+$2+$3" +repage -fuzz 15% -fill black +opaque "rgb(255,31,140)" \
              -fill white -opaque "rgb(255,31,140)" -format "%[fx:mean]" info:; }
sleep 1
import -window root "$WORK/before.png"
X=$((BX + BW / 2)); Y=$((BY + BH / 2))
xdotool mousemove --window "$WID" "$X" "$Y"; sleep 0.3
xdotool mousemove --window "$WID" $((X + 2)) "$Y"; sleep 1
import -window root "$WORK/hover.png"
xdotool key --window "$WID" ctrl+q || true
for _ in $(seq 1 20); do kill -0 "$PID" 2>/dev/null || break; sleep 0.5; done
kill -0 "$PID" 2>/dev/null && fail "the viewer did not quit"
wait "$PID" || fail "the viewer exited with an error"
python3 - "$(magenta "$WORK/before.png" $FX $FY $FW $FH)" "$(magenta "$WORK/hover.png" $FX $FY $FW $FH)" \
          "$(magenta "$WORK/before.png" $BX $BY $BW $BH)" "$(magenta "$WORK/hover.png" $BX $BY $BW $BH)" \
          <<'PY' || fail "no hover highlight"
import sys
form_before, form, blocks_before, blocks = map(float, sys.argv[1:])
print(f"magenta: form pane {form_before:.5f} before, {form:.5f} hovering; "
      f"blocks pane {blocks_before:.5f} before, {blocks:.5f} hovering")
# Red supports and a pink block come near the highlight colour: it must add at least 0.1% of each pane.
sys.exit(0 if form > form_before + 1e-3 and blocks > blocks_before + 1e-3 else 1)
PY
echo "viewer_blocks_window_test: OK"
