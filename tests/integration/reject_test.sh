#!/usr/bin/env bash
# Bad requests are REJECTED at once, with a message naming what is wrong, while a good job
# runs: unknown mission, an oversized wind, an unknown model, an unknown gradient method, a
# seed. The client exits 2 for each and the good job still ends SIMULATED. A mission that does
# not load stops the server's start-up with exit 2. Usage: reject_test.sh BIN_DIR
source "$(dirname "$0")/service_lib.sh"
service_setup "$1" 23
data="$(cd "$(dirname "$0")/../../data" && pwd)"
id="reject-test-$$"
start_server "$id" --jobs 1 --min-job-time 30

"$bin/client/titan-client" simulate --server "$id" --wind "$data/winds/severe.csv" --json \
  >"$work/good.json" 2>/dev/null &
good_pid=$!
wait_for_log "running simulate"

# 2500 rows: a valid profile locally (the CSV reader takes up to 10,000), too many for a request.
python3 -c '
print("altitude_m,speed_mps,direction_deg")
for i in range(2500): print("%d,10,270" % (i * 10))' >"$work/big.csv"

expect_rejected() {
  local what="$1" pattern="$2"
  shift 2
  set +e
  "$bin/client/titan-client" "$@" --server "$id" >"$work/out" 2>"$work/err"
  local rc=$?
  set -e
  [ "$rc" -eq 2 ] || { cat "$work/err"; fail "$what: exit $rc, expected 2"; }
  grep -q "REJECTED" "$work/out" || fail "$what: no REJECTED in the report"
  grep -q "$pattern" "$work/err" || { cat "$work/err"; fail "$what: message lacks '$pattern'"; }
  echo "$what: $(grep rejected "$work/err")"
}
expect_rejected "unknown mission" "mission: unknown mission 'atlas5'" simulate --mission atlas5
expect_rejected "oversized wind" "wind: 2500 rows, more than the 2000 accepted" \
  simulate --wind "$work/big.csv"
expect_rejected "unknown model" "options.model: unknown model '4dof' (expected 3dof or 6dof)" \
  simulate --model 4dof
expect_rejected "unknown gradients" "options.gradient_method: unknown method 'adjoint'" \
  optimize --gradients adjoint
expect_rejected "control seed" "seeds\[0\] (pitch): unknown control 'pitch'" \
  simulate --seeds pitch=1.5

# The rejections did not wait for the running job: all are logged before it finished.
[ "$(sed -n '/: SIMULATED in/,$p' "$work/server.log" | grep -c REJECTED)" -eq 0 ] \
  || fail "a rejection waited for the running job"
rc=0
wait "$good_pid" || rc=$?
[ "$rc" -eq 0 ] || fail "the good job exited $rc"
grep -q '"status": "SIMULATED"' "$work/good.json" || fail "the good job was not SIMULATED"
[ "$(grep -c 'running simulate' "$work/server.log")" -eq 1 ] || fail "a rejected request ran"

# A bad wind file is refused by the client before anything is sent.
printf 'altitude_m,speed_mps,direction_deg\n0,1,10\n0,2,20\n' >"$work/bad.csv"
set +e
"$bin/client/titan-client" simulate --server "$id" --wind "$work/bad.csv" 2>"$work/err"
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "bad wind file: exit $rc, expected 2"
grep -q "bad.csv" "$work/err" || fail "bad wind file: message does not name the file"

stop_server

# A mission that does not load stops start-up: exit 2, the file and field named.
mkdir -p "$work/missions/broken"
printf '{"name": "broken"}\n' >"$work/missions/broken/mission.json"
set +e
"$bin/server/titan-server" --missions "$work/missions" --server-id broken 2>"$work/broken.log"
rc=$?
set -e
[ "$rc" -eq 2 ] || { cat "$work/broken.log"; fail "a broken mission: exit $rc, expected 2"; }
grep -q "cannot load the missions: .*mission.json" "$work/broken.log" \
  || { cat "$work/broken.log"; fail "a broken mission: the message does not name the file"; }
echo "broken mission: $(cat "$work/broken.log")"
echo "reject test passed"
