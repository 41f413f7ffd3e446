#!/usr/bin/env bash
# Figures, not a test (not registered in ctest): the service under load. Starts a titan-server
# (--jobs 2, loopback DDS), reads its idle memory (VmRSS), runs CLIENTS `titan-client latency`
# processes at once, each sending COUNT simulate requests one after the other (3-DOF, the severe
# wind, after 3 untimed ones), and prints the throughput (requests / wall time), the round trip
# and service overhead over all clients, and the server's memory after the requests.
# Usage: load_figures.sh BIN_DIR [CLIENTS (8)] [COUNT (125)] [MODEL (3dof)]
source "$(dirname "$0")/service_lib.sh"
service_setup "$1" 97
clients="${2:-8}"
count="${3:-125}"
model="${4:-3dof}"
data="$(cd "$(dirname "$0")/../../data" && pwd)"
id="load-figures-$$"
start_server "$id" --jobs 2
rss() { awk '/^VmRSS/ {print $2}' "/proc/$server_pid/status"; }
sleep 2
idle_kb=$(rss)
start=$(date +%s.%N)
pids=()
for c in $(seq 1 "$clients"); do
  "$bin/client/titan-client" latency --server "$id" --count "$count" --model "$model" \
    --wind "$data/winds/severe.csv" --timeout 30 >"$work/latency-$c.out" 2>&1 &
  pids+=($!)
done
for p in "${pids[@]}"; do wait "$p" || fail "a latency client exited $?: $(cat "$work"/latency-*.out | tail -5)"; done
end=$(date +%s.%N)
sleep 1
after_kb=$(rss)
python3 - "$work" "$clients" "$count" "$start" "$end" "$idle_kb" "$after_kb" <<'PY'
import glob, statistics, sys
w, clients, count = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
start, end, idle_kb, after_kb = float(sys.argv[4]), float(sys.argv[5]), int(sys.argv[6]), int(sys.argv[7])
rt, comp, over = [], [], []
for f in glob.glob(w + "/latency-*.out"):
    for line in open(f):
        p = line.split()
        if len(p) == 5 and p[0].isdigit():
            rt.append(float(p[1])); comp.append(float(p[2])); over.append(float(p[3]))
n = len(rt)
def q(v, f):
    v = sorted(v); return v[min(len(v) - 1, int(f * len(v)))]
wall = end - start
print("%d clients x %d timed requests (+3 warm-up each): %d timed, %d in all" % (clients, count, n, n + 3 * clients))
print("wall %.1f s (client start-up and discovery included): %.0f requests/s" % (wall, (n + 3 * clients) / wall))
for name, v in (("round trip", rt), ("server computation", comp), ("service overhead", over)):
    print("%-20s median %7.2f ms  p90 %7.2f ms  max %7.2f ms" % (name, statistics.median(v), q(v, 0.9), max(v)))
print("server VmRSS idle %.1f MiB, after the requests %.1f MiB" % (idle_kb / 1024, after_kb / 1024))
PY
stop_server
