#!/usr/bin/env bash
# Optimisation over the service: a round trip (3-DOF, 3 iterations) whose progress messages
# (one per iteration) arrive before the result and whose controls and constraints are those
# titan-top optimize finds flying the same problem locally; the same request id sent again is
# answered from the existing job and not run again; while a 6-DOF optimisation runs, bad seeds
# are rejected at once with their message; a cancel stops the running optimisation (CANCELLED,
# the client exits 4) and the server serves a simulation right after; an interrupted client
# cancels its optimisation; a client that dies has its optimisation cancelled
# (cancel_on_disconnect); an optimisation with NAVE partials gives titan-top's; SIGTERM stops
# a running optimisation (CANCELLED) and the server exits 0.
# Usage: optimize_test.sh BIN_DIR
source "$(dirname "$0")/service_lib.sh"
service_setup "$1" 53
data="$(cd "$(dirname "$0")/../../data" && pwd)"
id="optimize-test-$$"
start_server "$id" --jobs 2 --threads 1

client() { "$bin/client/titan-client" "$@" --server "$id"; }
# (Background clients are started directly, not through this function, so that $! is the
# client's own pid for the signals below.)

# Waits until a progress file (JSON lines) shows an iteration report (RUNNING with evaluations).
wait_for_iteration() {
  for _ in $(seq 1 600); do
    grep -q '"evaluations":[1-9]' "$1" 2>/dev/null && return 0
    sleep 0.1
  done
  fail "no iteration progress in $1"
}
# Waits up to $2 seconds until the server log matches $1.
wait_for_log_within() {
  for _ in $(seq 1 $(( $2 * 10 ))); do
    grep -q "$1" "$work/server.log" && return 0
    sleep 0.1
  done
  fail "the server log never showed: $1"
}

# --- round trip: 3-DOF, at most 3 iterations
set +e
client optimize --client-id oa --request-id oa-1 --model 3dof --max-iterations 3 \
  --gradients central --out "$work/a.json" --json >"$work/a.stdout" 2>"$work/a.progress"
rc=$?
set -e
[ "$rc" -le 1 ] || { cat "$work/a.progress"; fail "optimize exited $rc"; }
"$bin/client/titan-top" optimize --model 3dof --max-iterations 3 --threads 1 --json \
  --gradients central >"$work/local.json" 2>/dev/null || true
python3 - "$work" "$rc" <<'PY' || fail "round-trip checks"
import json, sys
w, rc = sys.argv[1], int(sys.argv[2])
r = json.load(open(w + "/a.json"))
local = json.load(open(w + "/local.json"))
progress = [json.loads(l) for l in open(w + "/a.progress") if l.startswith("{")]
def check(ok, what):
    if not ok:
        print("FAIL:", what); sys.exit(1)
check(r["status"] in ("CONVERGED", "NOT_CONVERGED"), "status " + r["status"] + ": " + r["message"])
check(rc == (0 if r["status"] == "CONVERGED" else 1), "exit code %d for %s" % (rc, r["status"]))
check(r == json.load(open(w + "/a.stdout")), "--json and --out differ")
iterations = [p for p in progress if p["state"] == "RUNNING" and p["evaluations"] > 0]
check([p["iteration"] for p in iterations] == list(range(r["iterations"] + 1)),
      "iteration progress %s for %d iterations" % ([p["iteration"] for p in iterations],
                                                    r["iterations"]))
check(all(p["received_s"] <= r["client"]["round_trip_s"] for p in progress),
      "a progress message arrived after the result")
check(progress[-1]["state"] == "FINISHED", "last progress " + progress[-1]["state"])
check(all(b["evaluations"] > a["evaluations"] for a, b in zip(iterations, iterations[1:])),
      "evaluations do not grow")
check(all(p["objective"] > 0 for p in iterations), "objective (margin, kg) not positive")
check(len(r["controls"]) == len(local["controls"]) == 15 and len(r["constraints"]) == 9,
      "controls/constraints missing")
check(all("satisfied" in c for c in r["constraints"]), "constraints without satisfied")
check(r["events"] and r["poi"]["time_s"] > 0, "no flight in the result")
check(abs(r["objective_lb"] - r["margin_lb"]) < 1e-6, "objective is not the flown margin")
# The server solves the same problem as titan-top (same code, options and calm air).
check(r["iterations"] == local["iterations"], "iterations %d, locally %d"
      % (r["iterations"], local["iterations"]))
lc = {c["name"]: c["value"] for c in local["controls"]}
check(all(abs(c["value"] - lc[c["name"]]) <= 1e-9 * max(1.0, abs(lc[c["name"]]))
          for c in r["controls"]), "controls differ from titan-top's")
ls = {c["name"]: c["satisfied"] for c in local["constraints"]}
check(all(c["satisfied"] == ls[c["name"]] for c in r["constraints"]),
      "constraints met differ from titan-top's")
check(abs(r["margin_lb"] - local["margin_lb"]) < 1e-6, "margin %.6f lb, locally %.6f lb"
      % (r["margin_lb"], local["margin_lb"]))
print("round trip: %s after %d iterations, %d trajectories, margin %.1f lb (titan-top: %.1f lb),"
      " %d progress messages, first iteration %.3f s, round trip %.3f s, run %.3f s"
      % (r["status"], r["iterations"], r["evaluations"], r["margin_lb"], local["margin_lb"],
         len(progress), iterations[0]["received_s"], r["client"]["round_trip_s"],
         r["timings"]["run_s"]))
PY

# --- NAVE partials over the service: the same solve as titan-top's with NAVE, which the
# server's log names
set +e
client optimize --client-id on --request-id on-1 --model 3dof --max-iterations 3 \
  --gradients nave --out "$work/n.json" >/dev/null 2>&1
rc=$?
set -e
[ "$rc" -le 1 ] || fail "optimize --gradients nave exited $rc"
wait_for_log "on-1: running optimize (3dof, NAVE partials"
"$bin/client/titan-top" optimize --model 3dof --max-iterations 3 --threads 1 --gradients nave \
  --json >"$work/nlocal.json" 2>/dev/null || true
python3 - "$work" <<'PY' || fail "NAVE round-trip checks"
import json, sys
w = sys.argv[1]
r = json.load(open(w + "/n.json"))
local = json.load(open(w + "/nlocal.json"))
central = json.load(open(w + "/local.json"))
def check(ok, what):
    if not ok:
        print("FAIL:", what); sys.exit(1)
check(r["status"] in ("CONVERGED", "NOT_CONVERGED"), "status " + r["status"] + ": " + r["message"])
check(local["gradients"] == "nave" and local["nave_jacobians"] >= 1 and
      local["nave_fallbacks"] == 0, "titan-top's NAVE counters %s" % local)
check(r["iterations"] == local["iterations"], "iterations %d, locally %d"
      % (r["iterations"], local["iterations"]))
lc = {c["name"]: c["value"] for c in local["controls"]}
check(all(abs(c["value"] - lc[c["name"]]) <= 1e-9 * max(1.0, abs(lc[c["name"]]))
          for c in r["controls"]), "controls differ from titan-top's")
# NAVE and central differences take the same steps to well within the differences' error.
check(abs(local["margin_lb"] - central["margin_lb"]) < 0.05, "NAVE margin %.4f lb, central "
      "%.4f lb after 3 iterations" % (local["margin_lb"], central["margin_lb"]))
check(r["evaluations"] < central["evaluations"], "NAVE %d evaluations, central %d"
      % (r["evaluations"], central["evaluations"]))
print("NAVE round trip: %s after %d iterations, %d evaluations (central %d), margin %.3f lb "
      "(central %.3f lb)" % (r["status"], r["iterations"], r["evaluations"],
                             central["evaluations"], r["margin_lb"], central["margin_lb"]))
PY

# --- the same request id again (same client): answered from the existing job, not run again
set +e
client optimize --client-id oa --request-id oa-1 --model 3dof --max-iterations 3 \
  --gradients central --out "$work/a2.json" >/dev/null 2>&1
set -e
[ "$(grep -c 'oa-1: running optimize' "$work/server.log")" -eq 1 ] || fail "oa-1 ran twice"
wait_for_log "oa-1: repeated by client oa"
python3 -c '
import json, sys
a, b = (json.load(open(sys.argv[i])) for i in (1, 2))
sys.exit(0 if a["objective"] == b["objective"] and a["controls"] == b["controls"] else 1)' \
  "$work/a.json" "$work/a2.json" || fail "the repeat's result is not the first job's"
echo "repeated request id: ok"

# --- a long 6-DOF optimisation runs; bad seeds are rejected meanwhile; a cancel stops it
"$bin/client/titan-client" optimize --server "$id" --client-id ob --request-id ob-1 --gradients central --json >"$work/b.json" 2>"$work/b.progress" &
b_pid=$!
wait_for_iteration "$work/b.progress"
expect_rejected() {
  local what="$1" pattern="$2"
  shift 2
  set +e
  client optimize "$@" >"$work/out" 2>"$work/err"
  local rc=$?
  set -e
  [ "$rc" -eq 2 ] || { cat "$work/err"; fail "$what: exit $rc, expected 2"; }
  grep -q "$pattern" "$work/err" || { cat "$work/err"; fail "$what: message lacks '$pattern'"; }
  echo "$what: $(grep rejected "$work/err")"
}
expect_rejected "unknown seed" "seeds\[0\] (pitch): unknown control 'pitch'" --seeds pitch=1
printf '{"controls": {"pitch_rate_1": -0.5, "roll_rate": 7.0}}\n' >"$work/seeds.json"
expect_rejected "seed out of bounds" \
  "seeds\[1\] (roll_rate): 7 deg/s is outside the bounds \[3, 6\] deg/s" --seeds "$work/seeds.json"
kill -0 "$b_pid" 2>/dev/null || fail "the optimisation ended before it was cancelled"
"$bin/client/titan-client" cancel ob-1 --timeout 30 >"$work/cancel.out" \
  || { cat "$work/cancel.out"; fail "cancel exited $?"; }
grep -q "ob-1: CANCELLED" "$work/cancel.out" || fail "cancel did not report CANCELLED"
rc=0; wait "$b_pid" || rc=$?
[ "$rc" -eq 4 ] || fail "the cancelled client exited $rc, expected 4"
python3 - "$work/b.json" <<'PY' || fail "cancelled result"
import json, sys
r = json.load(open(sys.argv[1]))
ok = (r["status"] == "CANCELLED" and r["message"].startswith("cancelled while running")
      and len(r["controls"]) == 15)
print("cancelled: %s (%s)" % (r["status"], r["message"]))
sys.exit(0 if ok else 1)
PY
client simulate --json >"$work/after.json" 2>/dev/null || fail "a simulate after the cancel"
grep -q '"status": "SIMULATED"' "$work/after.json" || fail "the simulate after was not SIMULATED"
echo "cancel of a running optimisation, then a simulation: ok"

# --- an interrupted client sends a cancel; its optimisation stops
"$bin/client/titan-client" optimize --server "$id" --client-id oc --request-id oc-1 --gradients central --json >"$work/c.json" 2>"$work/c.progress" &
c_pid=$!
wait_for_iteration "$work/c.progress"
kill -INT "$c_pid"
rc=0; wait "$c_pid" || rc=$?
[ "$rc" -eq 4 ] || fail "the interrupted client exited $rc, expected 4"
grep -q '"status": "CANCELLED"' "$work/c.json" || fail "the interrupted job was not CANCELLED"
echo "interrupted client: ok"

# --- a client that dies: its optimisation is cancelled (cancel_on_disconnect)
# (a long job: the severe-wind 6-DOF optimisation with no iteration limit to speak of runs
# for tens of seconds, longer than the server takes to notice the loss: 3 s of lease on an
# idle machine, 18 s measured on a loaded one)
"$bin/client/titan-client" optimize --server "$id" --client-id od --request-id od-1 --gradients central \
  --wind "$data/winds/severe.csv" --max-iterations 1000 >/dev/null 2>"$work/d.progress" &
d_pid=$!
wait_for_iteration "$work/d.progress"
killed=$(date +%s.%N)
kill -KILL "$d_pid"
wait "$d_pid" 2>/dev/null || true
wait_for_log_within "cancel of request od-1 (its client went away): running; the optimisation stops" 45
wait_for_log_within "od-1: CANCELLED" 30
echo "client gone: ok (cancelled $(python3 -c 'import sys, time; print("%.1f" % (time.time() - float(sys.argv[1])))' "$killed") s after the kill, to 0.1 s)"

# --- SIGTERM while an optimisation runs: CANCELLED with the best point, exit 0
"$bin/client/titan-client" optimize --server "$id" --client-id oe --request-id oe-1 --gradients central --json >"$work/e.json" 2>"$work/e.progress" &
e_pid=$!
wait_for_iteration "$work/e.progress"
stop_server
rc=0; wait "$e_pid" || rc=$?
[ "$rc" -eq 4 ] || fail "the running optimisation's client exited $rc, expected 4"
grep -q "stopped while the job ran" "$work/e.json" || fail "no shutdown message in the result"
echo "SIGTERM: ok"
echo "optimize test passed"
