#!/usr/bin/env bash
# Two servers on one domain: requests that name no server are each run exactly once over both
# (every server sees every request and runs only those that name it), and the client picks the
# least loaded server: with server 1 (the first by name, so the choice on a tie) busy with a
# long job, new requests go to server 2. Usage: two_servers_test.sh BIN_DIR
source "$(dirname "$0")/service_lib.sh"
service_setup "$1" 83
s1="two-servers-test-$$-1"
s2="two-servers-test-$$-2"
launch_server "$work/s1.log" "$s1" --jobs 1
s1_pid=$launched_pid
launch_server "$work/s2.log" "$s2" --jobs 1
s2_pid=$launched_pid

client() { "$bin/client/titan-client" simulate --model 3dof --json --timeout 30 "$@"; }
ran() { cat "$work"/s1*.log "$work/s2.log" | grep -c "request $1: running simulate" || true; }

# Four concurrent requests without --server: each runs exactly once over both servers.
pids=()
for k in 1 2 3 4; do
  client --client-id "tc-$k" --request-id "tc-$k" >"$work/conc-$k.json" 2>/dev/null &
  pids+=($!)
done
for p in "${pids[@]}"; do wait "$p" || fail "a concurrent client exited $?"; done
for k in 1 2 3 4; do
  grep -q '"status": "SIMULATED"' "$work/conc-$k.json" || fail "tc-$k was not SIMULATED"
  [ "$(ran "tc-$k")" -eq 1 ] || fail "tc-$k ran $(ran "tc-$k") times over both servers"
done
echo "run once: ok ($(grep -c ': running' "$work/s1.log") on server 1," \
  "$(grep -c ': running' "$work/s2.log") on server 2)"

# Server 1 again, now holding each job 10 s: busy with a long job sent to it by name.
kill -TERM "$s1_pid"
wait "$s1_pid" || fail "server 1 exited $? on SIGTERM"
launch_server "$work/s1-long.log" "$s1" --jobs 1 --min-job-time 10
s1_pid=$launched_pid
client --server "$s1" --client-id tl --request-id tl-1 >"$work/long.json" 2>/dev/null &
long_pid=$!
wait_for_log "tl-1: running simulate" "$work/s1-long.log"
sleep 1.5  # the next status announcement (once a second) shows the running job
# Before the choice is tested: both servers announced, server 1 with its running job (on a
# loaded machine the discovery and the announcements can lag behind the log).
busy_seen=""
for attempt in $(seq 1 20); do
  if "$bin/client/titan-client" status 2>/dev/null |
    awk -v a="$s1" -v b="$s2" '$1 == a && $5 >= 1 { x = 1 } $1 == b { y = 1 } END { exit !(x && y) }'
  then
    busy_seen=1
    break
  fi
  sleep 0.5
done
[ -n "$busy_seen" ] || fail "titan-client status never showed server 1 running and server 2 live"
for k in 1 2; do
  client --client-id "tf-$k" --request-id "tf-$k" >"$work/free-$k.json" 2>/dev/null ||
    fail "request tf-$k exited $?"
  grep -q "\"server_id\": \"$s2\"" "$work/free-$k.json" ||
    fail "tf-$k did not go to the idle server 2: $(grep server_id "$work/free-$k.json")"
  [ "$(ran "tf-$k")" -eq 1 ] || fail "tf-$k ran $(ran "tf-$k") times over both servers"
done
grep -q "request tl-1: SIMULATED" "$work/s1-long.log" &&
  fail "the long job ended before the test was done with it (the choice proves nothing)"
rc=0; wait "$long_pid" || rc=$?
[ "$rc" -eq 0 ] || fail "the long job's client exited $rc"
echo "least loaded: ok"

kill -TERM "$s1_pid" "$s2_pid"
rc1=0; wait "$s1_pid" || rc1=$?
rc2=0; wait "$s2_pid" || rc2=$?
[ "$rc1" -eq 0 ] && [ "$rc2" -eq 0 ] || fail "the servers exited $rc1 and $rc2 on SIGTERM"
echo "two servers test passed"
