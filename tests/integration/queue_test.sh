#!/usr/bin/env bash
# The job queue: with --jobs 1 a second request waits; cancelling it answers CANCELLED (the
# client exits 4) and it never runs, while the first finishes. A repeated request id (same
# client) is answered from the existing job and not run again. On SIGTERM a queued job is
# answered CANCELLED, the running one finishes and the server exits 0.
# Usage: queue_test.sh BIN_DIR
source "$(dirname "$0")/service_lib.sh"
service_setup "$1" 37
id="queue-test-$$"
start_server "$id" --jobs 1 --min-job-time 8

client() { "$bin/client/titan-client" simulate --server "$id" --json "$@"; }

# --- cancel of a queued job
client --client-id qa --request-id qa-1 >"$work/a.json" 2>/dev/null &
a_pid=$!
wait_for_log "qa-1: running simulate"
client --client-id qb --request-id qb-1 >"$work/b.json" 2>"$work/b.err" &
b_pid=$!
wait_for_log "qb-1 from qb: queued at position 1"
"$bin/client/titan-client" cancel qb-1 --timeout 15 >"$work/cancel.out" || fail "cancel exited $?"
grep -q "qb-1: CANCELLED" "$work/cancel.out" || fail "cancel did not report CANCELLED"
rc=0; wait "$b_pid" || rc=$?
[ "$rc" -eq 4 ] || fail "the cancelled client exited $rc, expected 4"
grep -q '"status": "CANCELLED"' "$work/b.json" || fail "no CANCELLED result"
rc=0; wait "$a_pid" || rc=$?
[ "$rc" -eq 0 ] || fail "the first client exited $rc"
grep -q '"status": "SIMULATED"' "$work/a.json" || fail "the first job was not SIMULATED"
if grep -q "qb-1: running" "$work/server.log"; then fail "the cancelled job ran"; fi
echo "cancel of a queued job: ok"

# --- a repeated request id is answered from the existing job
client --client-id qa --request-id qa-1 >"$work/a2.json" 2>/dev/null || fail "repeat exited $?"
grep -q '"status": "SIMULATED"' "$work/a2.json" || fail "the repeat was not answered SIMULATED"
[ "$(grep -c 'qa-1: running simulate' "$work/server.log")" -eq 1 ] || fail "qa-1 ran twice"
wait_for_log "qa-1: repeated by client qa"
python3 -c '
import json, sys
a, b = (json.load(open(sys.argv[i])) for i in (1, 2))
sys.exit(0 if a["margin_lb"] == b["margin_lb"] and a["timings"] == b["timings"] else 1)' \
  "$work/a.json" "$work/a2.json" || fail "the repeat's result is not the first job's"
echo "repeated request id: ok"

# --- SIGTERM: the queued job is answered CANCELLED, the running one finishes, exit 0
client --client-id qc --request-id qc-1 >"$work/c.json" 2>/dev/null &
c_pid=$!
wait_for_log "qc-1: running simulate"
client --client-id qd --request-id qd-1 >"$work/d.json" 2>/dev/null &
d_pid=$!
wait_for_log "qd-1 from qd: queued"
stop_server
rc=0; wait "$c_pid" || rc=$?
[ "$rc" -eq 0 ] || fail "the running job's client exited $rc"
grep -q '"status": "SIMULATED"' "$work/c.json" || fail "the running job did not finish"
rc=0; wait "$d_pid" || rc=$?
[ "$rc" -eq 4 ] || fail "the queued job's client exited $rc, expected 4"
grep -q '"status": "CANCELLED"' "$work/d.json" || fail "the queued job was not CANCELLED"
echo "SIGTERM: ok"

# --- no server: exit 3
set +e
"$bin/client/titan-client" simulate --server "$id" --timeout 2 2>"$work/err"
rc=$?
set -e
[ "$rc" -eq 3 ] || fail "with no server: exit $rc, expected 3"
echo "queue test passed"
