#!/usr/bin/env bash
# A server killed with SIGKILL while a client waits for its answer: the client exits 3 within a
# few seconds, saying that the server went away (the server's status instance is lost when its
# participant lease of 3 s expires). The server restarted under the same id serves a new request.
# Usage: server_restart_test.sh BIN_DIR
source "$(dirname "$0")/service_lib.sh"
service_setup "$1" 79
id="server-restart-test-$$"
start_server "$id" --min-job-time 30

"$bin/client/titan-client" simulate --server "$id" --model 3dof --json >"$work/a.json" \
  2>"$work/a.err" &
a_pid=$!
wait_for_log ": running simulate"
kill -KILL "$server_pid"
wait "$server_pid" 2>/dev/null || true
server_pid=""
killed_at=$(date +%s.%N)
rc=0; wait "$a_pid" || rc=$?
took=$(python3 -c "import time; print('%.1f' % (time.time() - $killed_at))")
echo "the client exited $rc, $took s after the server was killed"
[ "$rc" -eq 3 ] || { cat "$work/a.err"; fail "the waiting client exited $rc, expected 3"; }
grep -q "server $id went away before answering" "$work/a.err" ||
  { cat "$work/a.err"; fail "the client did not say that the server went away"; }
python3 -c "import sys; sys.exit(0 if $took <= 10 else 1)" ||
  fail "the client took $took s to notice (more than 10 s)"
fastdds shm clean >/dev/null 2>&1 || true

mv "$work/server.log" "$work/first-server.log"
start_server "$id"
"$bin/client/titan-client" simulate --server "$id" --model 3dof --json >"$work/b.json" \
  2>/dev/null || fail "after the restart the client exited $?"
grep -q '"status": "SIMULATED"' "$work/b.json" || fail "after the restart: not SIMULATED"
stop_server
echo "server restart test passed"
