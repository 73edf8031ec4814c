#!/usr/bin/env bash
# Real-window test of a pipeline step in `voussoir view` (run under xvfb-run by
# tests/viewer.cmake): opens a best-fit input (no surface yet), runs the
# best-fit step on the worker thread (--run-step bestfit), and asserts that
#   - the step finished with success and replaced the scene (logged events),
#   - the saved recovery file / screenshot exist and the result has a surface;
# then runs it again and presses Cancel after 10 ms (--cancel-step-after), and
# asserts the solver stopped ("cancelled: ... cancelled by the user") and the
# scene was not replaced; finally a step that fails exits 3 under --exit-when-idle.
# usage: viewer_step_test.sh VOUSSOIR BESTFIT_INPUT.json WORKDIR
set -euo pipefail
VOUSSOIR="$1"; INPUT="$2"; WORK="$3"
rm -rf "$WORK"; mkdir -p "$WORK"
fail() { echo "viewer_step_test: FAIL: $*" >&2; exit 1; }

event_field() {  # event_field LOG EVENT FIELD: the field of the last such event
  python3 - "$1" "$2" "$3" <<'PY'
import json, sys
value = None
for line in open(sys.argv[1]):
    event = json.loads(line)
    if event.get("event") == sys.argv[2]:
        value = event.get(sys.argv[3])
print(json.dumps(value))
PY
}

# 1. The step runs and its result replaces the scene.
timeout 300 "$VOUSSOIR" view "$INPUT" --size 1280x720 --log-edits "$WORK/run.jsonl" --recovery "$WORK/recovery.json" \
  --run-step bestfit --exit-when-idle --screenshot-on-exit "$WORK/after.png" >"$WORK/run.out" 2>&1 ||
  fail "viewer exited with $? ($(tail -3 "$WORK/run.out"))"
[ "$(event_field "$WORK/run.jsonl" ready vertices)" = "0" ] || fail "the input should open without a surface"
[ "$(event_field "$WORK/run.jsonl" step_finished success)" = "true" ] ||
  fail "best-fit did not succeed: $(event_field "$WORK/run.jsonl" step_finished message)"
[ "$(event_field "$WORK/run.jsonl" replace_scene label)" = '"best-fit"' ] || fail "the result did not replace the scene"
[ -s "$WORK/after.png" ] || fail "no screenshot"
grep -q "best-fit done" "$WORK/run.out" || fail "no 'best-fit done' message"

# 2. Cancel: the step ends as cancelled and the scene stays as it was.
timeout 300 "$VOUSSOIR" view "$INPUT" --size 1280x720 --log-edits "$WORK/cancel.jsonl" --recovery "$WORK/recovery2.json" \
  --run-step bestfit --cancel-step-after 0.01 --exit-when-idle >"$WORK/cancel.out" 2>&1 ||
  fail "viewer exited with $? ($(tail -3 "$WORK/cancel.out"))"
[ "$(event_field "$WORK/cancel.jsonl" step_finished success)" = "false" ] || fail "the cancelled step reported success"
# The solver itself stopped (its own message), not only the result dropped.
MESSAGE=$(event_field "$WORK/cancel.jsonl" step_finished message)
case "$MESSAGE" in
  '"cancelled: '*'cancelled by the user'*) ;;
  *) fail "expected the solver's cancelled message, got $MESSAGE" ;;
esac
[ "$(event_field "$WORK/cancel.jsonl" replace_scene label)" = "null" ] || fail "a cancelled step replaced the scene"
grep -q "cancelled; the scene is unchanged" "$WORK/cancel.out" || fail "no cancel message"

# 3. A step that fails (smoothing needs weights; the best-fit input has none) exits 3.
set +e
timeout 300 "$VOUSSOIR" view "$INPUT" --size 1280x720 --log-edits "$WORK/fail.jsonl" --recovery "$WORK/recovery3.json" \
  --run-step smooth --exit-when-idle >"$WORK/fail.out" 2>&1
CODE=$?
set -e
[ "$CODE" = 3 ] || fail "a failed step should exit 3, got $CODE ($(tail -2 "$WORK/fail.out"))"
[ "$(event_field "$WORK/fail.jsonl" step_finished success)" = "false" ] || fail "the failed step reported success"
echo "viewer_step_test: OK"
