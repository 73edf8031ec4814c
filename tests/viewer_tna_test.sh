#!/usr/bin/env bash
# Real-window test of the TNA steps in `voussoir view` (run under xvfb-run by
# tests/viewer.cmake): opens INPUT, runs horizontal then vertical to zmax with
# self-weight (--run-step twice, --step-parameter), saves with Ctrl+Shift+S into
# the save dialog, quits, and checks the saved scene independently of the
# viewer: the highest unsupported vertex at zmax, the vertical equilibrium
# residual sum_j q_ij (z_i - z_j) - F_i at round-off, the loads the self-weight
# of the surface (report), and INPUT itself untouched.
# usage: viewer_tna_test.sh VOUSSOIR INPUT.json WORKDIR
set -euo pipefail
VOUSSOIR="$1"; INPUT="$2"; WORK="$3"; NAME=viewer_tna_test
source "$(dirname "$0")/support/viewer_window.sh"
fresh_work "$INPUT" form.json
ZMAX=2.5
start_viewer "$WORK/steps.jsonl" "$WORK/viewer.out" "$WORK/form.json" --recovery-dir "$WORK/recovery" \
  --run-step horizontal --run-step vertical --step-parameter vertical.zmax=$ZMAX \
  --step-parameter vertical.self-weight=1
# The two steps run on the worker thread: waited for by their events, with room for a loaded machine.
wait_for 240 '"event":"step_finished"' 2
[ "$(count '"event":"step_finished".*"success":true')" -eq 2 ] || fail "a step failed"
[ "$(count '"event":"replace_scene","label":"horizontal equilibrium"')" -eq 1 ] || fail "horizontal did not replace the scene"
[ "$(count '"event":"replace_scene","label":"vertical equilibrium"')" -eq 1 ] || fail "vertical did not replace the scene"

xdotool key --window "$WID" ctrl+shift+s
wait_for 60 '"event":"dialog","path"' 1
type_path "$WORK/solved.json"
xdotool key --window "$WID" Return
wait_for 60 '"event":"save"'
[ "$(last_event save "e['path']")" = "$WORK/solved.json" ] || fail "saved to $(last_event save "e['path']"), not the typed path"
xdotool key --window "$WID" ctrl+q
wait_exit 60
cmp -s "$INPUT" "$WORK/form.json" || fail "the opened file was written"

python3 "$(dirname "$0")/support/check_scene_at_zmax.py" "$WORK/solved.json" "$ZMAX" viewer_tna_test ||
  fail "the saved scene is not in equilibrium at zmax"
python3 - "$WORK/solved.json" <<'PY' || fail "the saved scene's self-weight or horizontal report is off"
import json, sys
scene = json.load(open(sys.argv[1]))
sw = scene["report"]["self_weight"]
print(f"viewer_tna_test: self-weight {sw['iterations']} solves, load residual {sw['load_residual']:.3g}")
assert sw["load_residual"] <= 1e-9 and sw["density"] == 1
assert scene["report"]["horizontal"]["max_angle_deg"] <= 0.01
PY
echo "$NAME: OK"
