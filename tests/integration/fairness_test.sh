#!/usr/bin/env bash
# Fair share between clients: with --jobs 1 and the worker busy (an optimisation of client fz),
# client fa floods six simulate requests, then client fb sends one. fb's is queued at position
# 2 (behind fa's first, ahead of fa's other five, which are told their new positions) and, once
# the optimisation is cancelled, runs second: before fa's second and third, where first in
# first out would run it seventh. fa's own jobs keep their order. Usage: fairness_test.sh BIN_DIR
source "$(dirname "$0")/service_lib.sh"
service_setup "$1" 61
data="$(cd "$(dirname "$0")/../../data" && pwd)"
id="fairness-test-$$"
start_server "$id" --jobs 1

client() { "$bin/client/titan-client" simulate --server "$id" --model 3dof --json "$@"; }

# The worker busy for as long as the test needs: an optimisation, cancelled below.
"$bin/client/titan-client" optimize --server "$id" --wind "$data/winds/severe.csv" \
  --max-iterations 1000 --gradients central --client-id fz --request-id fz-1 >/dev/null 2>&1 &
fz_pid=$!
wait_for_log "fz-1: running optimize"
# fa's six requests, sent one after the other so that their order is known.
for k in 1 2 3 4 5 6; do
  client --client-id fa --request-id "fa-$k" >"$work/fa-$k.json" 2>"$work/fa-$k.err" &
  wait_for_log "fa-$k from fa: queued at position $k "
done
client --client-id fb --request-id fb-1 >"$work/fb.json" 2>"$work/fb.err" &
fb_pid=$!
wait_for_log "fb-1 from fb: queued at position 2 "
grep -q "fz-1: CANCELLED\|fz-1: CONVERGED\|fz-1: NOT_CONVERGED" "$work/server.log" &&
  fail "the optimisation ended before the test had queued its requests"
"$bin/client/titan-client" cancel fz-1 --timeout 15 >/dev/null || fail "cancel of fz-1 exited $?"
rc=0; wait "$fz_pid" || rc=$?
[ "$rc" -eq 4 ] || fail "the cancelled optimisation's client exited $rc, expected 4"
rc=0; wait "$fb_pid" || rc=$?
[ "$rc" -eq 0 ] || fail "client fb exited $rc"
grep -q '"status": "SIMULATED"' "$work/fb.json" || fail "fb's job was not SIMULATED"
for k in 1 2 3 4 5 6; do wait_for_log "request fa-$k: SIMULATED"; done

python3 - "$work/server.log" <<'PY' || fail "running order"
import re, sys
order = re.findall(r"request (f[abz]-\d): running", open(sys.argv[1]).read())
print("running order:", " ".join(order))
expected = ["fz-1", "fa-1", "fb-1", "fa-2", "fa-3", "fa-4", "fa-5", "fa-6"]
sys.exit(0 if order == expected else 1)
PY

# fa-6 waited at position 6 and was moved back to 7 by fb-1; then it moved up as jobs started.
python3 - "$work/fa-6.err" <<'PY' || fail "fa-6 was not told its positions"
import json, sys
positions = [json.loads(l)["queue_position"] for l in open(sys.argv[1])
             if l.startswith("{") and json.loads(l)["state"] == "QUEUED"]
print("fa-6 queue positions:", positions)
sys.exit(0 if positions == [6, 7, 6, 5, 4, 3, 2, 1] else 1)
PY

stop_server
echo "fairness test passed"
