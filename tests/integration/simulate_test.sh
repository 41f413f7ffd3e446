#!/usr/bin/env bash
# A simulate round trip over loopback DDS: the result is SIMULATED with the same margin as
# titan-top simulate flying the same wind locally (same code: equal within 1 lb), progress
# arrives before the result, the time history comes when asked for, the bundled sounding is
# accepted, results are unregistered after their lifetime, the latency command runs, and the
# server stops with exit 0 on SIGTERM. Usage: simulate_test.sh BIN_DIR
source "$(dirname "$0")/service_lib.sh"
service_setup "$1" 11
data="$(cd "$(dirname "$0")/../../data" && pwd)"
id="simulate-test-$$"
start_server "$id" --result-lifetime 3 --log-level debug

set +e
"$bin/client/titan-client" simulate --server "$id" --wind "$data/winds/severe.csv" \
  --history-interval 5 --out "$work/result.json" --history-csv "$work/history.csv" --json \
  >"$work/stdout.json" 2>"$work/progress"
rc=$?
set -e
[ "$rc" -eq 0 ] || { cat "$work/progress"; fail "simulate exited $rc"; }
"$bin/client/titan-top" simulate --wind "$data/winds/severe.csv" --json >"$work/local.json"

python3 - "$work" <<'PY' || fail "result checks"
import json, sys
w = sys.argv[1]
r = json.load(open(w + "/result.json"))
out = json.load(open(w + "/stdout.json"))
local = json.load(open(w + "/local.json"))
progress = [json.loads(l) for l in open(w + "/progress") if l.startswith("{")]
def check(ok, what):
    if not ok:
        print("FAIL:", what); sys.exit(1)
check(r["status"] == "SIMULATED", "status " + r["status"])
check(out == r, "--json and --out differ")
rows = list(open(w + "/history.csv"))
check(rows[0].strip() == "t_s,altitude_m,mach,q_pa,alpha_deg,beta_deg,thrust_n,mass_kg",
      "history CSV header " + rows[0])
check(len(rows) - 1 == len(r["history"]),
      "history CSV rows %d, result %d" % (len(rows) - 1, len(r["history"])))
check(abs(float(rows[-1].split(",")[7]) - r["history"][-1]["mass_kg"]) < 1e-3, "history CSV mass")
check(abs(r["margin_lb"] - local["margin_lb"]) <= 1.0,
      "margin %.3f lb over DDS, %.3f lb locally" % (r["margin_lb"], local["margin_lb"]))
check(abs(r["max_q_psf"] - local["max_q_psf"]) <= 1e-6 * local["max_q_psf"], "max q differs")
check([e["name"] for e in r["events"]] == [e["name"] for e in local["events"]], "events differ")
check(abs(r["poi"]["perigee_alt_nmi"] - local["poi"]["perigee_alt_nmi"]) < 1e-6, "POI differs")
check(r["client"]["progress_messages"] >= 1, "no progress before the result")
check(len(progress) == r["client"]["progress_messages"], "progress lines != count")
check(progress[0]["state"] in ("QUEUED", "RUNNING"), "first progress " + progress[0]["state"])
check(progress[-1]["state"] == "FINISHED", "last progress " + progress[-1]["state"])
check(all(p["received_s"] <= r["client"]["round_trip_s"] for p in progress),
      "a progress message arrived after the result")
check(r["client"]["foreign_messages"] == 0, "messages for other clients arrived")
h = r["history"]
check(len(h) > 50, "history of %d rows" % len(h))
check(all(b["t_s"] - a["t_s"] >= 5.0 - 1e-9 for a, b in zip(h[:-1], h[1:-1])), "history interval")
check(h[-1]["t_s"] == r["poi"]["time_s"], "history does not end at POI")
check(r["evaluations"] == 1 and r["timings"]["run_s"] > 0, "evaluations/timings")
print("margin %.3f lb over DDS, %.3f lb locally; %d progress messages; %d history rows"
      % (r["margin_lb"], local["margin_lb"], len(progress), len(h)))
PY

# The bundled Wyoming TEXT:LIST sounding, detected by content, and the human report.
"$bin/client/titan-client" simulate --server "$id" \
  --wind "$data/winds/cape_canaveral_winter_sounding.txt" >"$work/report" 2>/dev/null \
  || fail "simulate with the sounding"
grep -q ": SIMULATED" "$work/report" || fail "no SIMULATED in the report"
grep -q "Stage II propellant margin" "$work/report" || fail "no margin in the report"
grep -q "upper_stage_separation" "$work/report" || fail "no events table in the report"

# Results do not pile up: each instance is unregistered after --result-lifetime.
wait_for_log "result lifetime over, instance unregistered"

# The service's overhead, printed (figures, not a timing test): 5 round trips.
"$bin/client/titan-client" latency --server "$id" --count 5 --wind "$data/winds/severe.csv" \
  | tail -n 8 || fail "latency"

stop_server
echo "simulate test passed"
