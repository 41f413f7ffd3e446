#!/usr/bin/env bash
# Many users at once: 8 clients run at the same time, each sending 3 simulate requests one after
# the other (3-DOF, each with its own wind: the severe profile scaled by its own factor). Every
# reply is SIMULATED, carries the client's own client and request ids, reached only its client
# (no foreign messages), and has the margin titan-top simulate --model 3dof gives for the same
# wind file (same code: equal within 1 lb, as in simulate_test.sh); each request ran exactly
# once. Usage: many_clients_test.sh BIN_DIR
source "$(dirname "$0")/service_lib.sh"
service_setup "$1" 67
data="$(cd "$(dirname "$0")/../../data" && pwd)"
id="many-clients-test-$$"
start_server "$id" --jobs 2

# 24 winds: the severe profile's speeds times (n + 1) / 24, n = 3 * client + request - 1.
python3 - "$data/winds/severe.csv" "$work" <<'PY'
import sys
rows = [l.rstrip("\n") for l in open(sys.argv[1]) if not l.startswith("#")]
for n in range(24):
    with open("%s/wind-%d.csv" % (sys.argv[2], n), "w") as f:
        f.write(rows[0] + "\n")
        for r in rows[1:]:
            if not r.strip():
                continue
            alt, speed, direction = r.split(",")
            f.write("%s,%.6f,%s\n" % (alt, float(speed) * (n + 1) / 24.0, direction))
PY

run_client() {
  local c="$1" rc=0
  for r in 1 2 3; do
    local n=$(( 3 * c + r - 1 ))
    "$bin/client/titan-client" simulate --server "$id" --model 3dof --wind "$work/wind-$n.csv" \
      --client-id "mc-$c" --request-id "mc-$c-$r" --json --timeout 30 --wait 60 \
      >"$work/result-$n.json" 2>"$work/progress-$n" || rc=$?
    [ "$rc" -eq 0 ] || { echo "client mc-$c request $r exited $rc: $(grep -v "^{" "$work/progress-$n")" >"$work/client-$c.failed"; return; }
  done
}
pids=()
for c in 0 1 2 3 4 5 6 7; do
  run_client "$c" &
  pids+=($!)
done
# Meanwhile the expected margins, flown locally.
for n in $(seq 0 23); do
  "$bin/client/titan-top" simulate --model 3dof --wind "$work/wind-$n.csv" --json \
    >"$work/local-$n.json" || fail "titan-top simulate of wind $n"
done
for p in "${pids[@]}"; do wait "$p"; done
if ls "$work"/client-*.failed >/dev/null 2>&1; then fail "$(cat "$work"/client-*.failed)"; fi

python3 - "$work" <<'PY' || fail "result checks"
import json, sys
w = sys.argv[1]
margins = []
for n in range(24):
    c, r = divmod(n, 3)
    res = json.load(open("%s/result-%d.json" % (w, n)))
    local = json.load(open("%s/local-%d.json" % (w, n)))
    def check(ok, what):
        if not ok:
            print("FAIL: client mc-%d request %d: %s" % (c, r + 1, what)); sys.exit(1)
    check(res["status"] == "SIMULATED", "status " + res["status"])
    check(res["client_id"] == "mc-%d" % c, "client id " + res["client_id"])
    check(res["request_id"] == "mc-%d-%d" % (c, r + 1), "request id " + res["request_id"])
    check(res["model"] == "3dof", "model " + res["model"])
    check(res["client"]["foreign_messages"] == 0, "%d foreign messages" % res["client"]["foreign_messages"])
    check(abs(res["margin_lb"] - local["margin_lb"]) <= 1.0,
          "margin %.3f lb over DDS, %.3f lb locally" % (res["margin_lb"], local["margin_lb"]))
    margins.append(res["margin_lb"])
print("24 replies correct; margins %.1f .. %.1f lb" % (min(margins), max(margins)))
PY
for c in 0 1 2 3 4 5 6 7; do
  for r in 1 2 3; do
    [ "$(grep -c "request mc-$c-$r: running simulate" "$work/server.log")" -eq 1 ] ||
      fail "mc-$c-$r did not run exactly once"
  done
done
stop_server
echo "many clients test passed"
