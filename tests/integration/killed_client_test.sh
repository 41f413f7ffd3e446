#!/usr/bin/env bash
# A client killed with SIGKILL in the middle of its job disturbs neither the server nor another
# client's concurrent job: the other client gets its result, the killed client's job finishes
# (its result has no reader), and the server keeps serving new requests. A killed optimisation
# client (cancel_on_disconnect) has its job cancelled once the server notices that the client's
# participant is gone. Usage: killed_client_test.sh BIN_DIR
source "$(dirname "$0")/service_lib.sh"
service_setup "$1" 71
id="killed-client-test-$$"
start_server "$id" --jobs 2 --min-job-time 4

client() { "$bin/client/titan-client" simulate --server "$id" --model 3dof --json "$@"; }

client --client-id kk --request-id kk-1 >"$work/kk.json" 2>/dev/null &
kk_pid=$!
client --client-id ko --request-id ko-1 >"$work/ko.json" 2>/dev/null &
ko_pid=$!
wait_for_log "kk-1: running simulate"
wait_for_log "ko-1: running simulate"
kill -KILL "$kk_pid"
wait "$kk_pid" 2>/dev/null || true
rc=0; wait "$ko_pid" || rc=$?
[ "$rc" -eq 0 ] || fail "the other client exited $rc"
grep -q '"status": "SIMULATED"' "$work/ko.json" || fail "the other client's job was not SIMULATED"
grep -q '"request_id": "ko-1"' "$work/ko.json" || fail "the other client got another request's result"
wait_for_log "request kk-1: SIMULATED"
kill -0 "$server_pid" 2>/dev/null || fail "the server died"
echo "killed simulate client: ok"

# The server keeps serving.
client --client-id kn --request-id kn-1 >"$work/kn.json" 2>/dev/null || fail "a later client exited $?"
grep -q '"status": "SIMULATED"' "$work/kn.json" || fail "the later request was not SIMULATED"
echo "later request: ok"

# A killed optimisation client: its job is cancelled when the server notices the client gone.
"$bin/client/titan-client" optimize --server "$id" --max-iterations 200 --gradients central \
  --client-id kx --request-id kx-1 >/dev/null 2>&1 &
kx_pid=$!
wait_for_log "kx-1: running optimize"
kill -KILL "$kx_pid"
wait "$kx_pid" 2>/dev/null || true
killed_at=$(date +%s.%N)
for _ in $(seq 1 300); do
  grep -q "kx-1: CANCELLED" "$work/server.log" && break
  sleep 0.1
done
grep -q "kx-1: CANCELLED" "$work/server.log" || fail "the killed client's optimisation was not cancelled within 30 s"
grep -q "request kx-1.*client went away" "$work/server.log" || fail "the cancel does not name the client going away"
echo "killed optimisation client: cancelled $(python3 -c "import time; print('%.1f' % (time.time() - $killed_at))") s after the kill"
stop_server
echo "killed client test passed"
