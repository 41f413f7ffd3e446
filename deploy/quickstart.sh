#!/usr/bin/env bash
# The main job, end to end, on the bundled Titan IV mission: installs the dependencies, builds
# the release preset, fits the SRM table, starts a titan-server on this machine (loopback DDS,
# a free domain), flies the mission through it (6-DOF) with the calm and the severe wind and
# with the bundled upper-air sounding (progress, then the events, injection conditions, margin
# and loads), lists the server, stops it cleanly, and optimises the calm flight's margin over
# the mission's targeting controls with the engine command line.
set -euo pipefail
cd "$(dirname "$0")/.."
./deploy/install-deps.sh
./deploy/build.sh release titan-top titan-server titan-client
bin=build/release/client
server_bin=build/release/server/titan-server
echo
echo "== Curve fits of the bundled Titan IV SRM thrust table (paper Table 2 metrics) =="
"$bin/titan-top" fit-report

echo
echo "== The service: a titan-server on this machine (loopback DDS) =="
export FASTRTPS_DEFAULT_PROFILES_FILE="${FASTRTPS_DEFAULT_PROFILES_FILE:-$PWD/deploy/dds/loopback.xml}"
# A domain no other titan-server on this machine answers on.
if [ -z "${TITAN_DDS_DOMAIN:-}" ]; then
  for i in $(seq 0 19); do
    candidate=$(( ($$ + 7 * i) % 200 + 10 ))
    if ! "$bin/titan-client" status --domain "$candidate" --timeout 1.5 >/dev/null 2>&1; then
      TITAN_DDS_DOMAIN=$candidate
      break
    fi
  done
fi
export TITAN_DDS_DOMAIN="${TITAN_DDS_DOMAIN:?no free DDS domain found}"
log=$(mktemp)
"$server_bin" --server-id quickstart --run-for 600 2>"$log" &
server_pid=$!
cleanup() {
  if [ -n "${server_pid:-}" ]; then kill "$server_pid" 2>/dev/null || true; fi
  wait 2>/dev/null || true
  fastdds shm clean >/dev/null 2>&1 || true
  rm -f "$log"
}
trap cleanup EXIT
for _ in $(seq 1 100); do
  grep -q " ready on domain " "$log" && break
  sleep 0.1
done
cat "$log"

echo
echo "== The Titan IV flight, go-inertial to park-orbit inject (6-DOF, RKL3 at 0.5 s), calm wind =="
"$bin/titan-client" simulate --server quickstart --mission titan4 --wind data/winds/calm.csv
echo
echo "== The same flight into the bundled severe wind =="
"$bin/titan-client" simulate --server quickstart --mission titan4 --wind data/winds/severe.csv
echo
echo "== The same flight into the bundled (synthetic) Cape Canaveral winter sounding =="
"$bin/titan-client" simulate --server quickstart --mission titan4 \
  --wind data/winds/cape_canaveral_winter_sounding.txt

echo
echo "== titan-client status =="
"$bin/titan-client" status --timeout 15

echo
echo "== Stopping the server (SIGTERM) =="
kill -TERM "$server_pid"
rc=0
wait "$server_pid" || rc=$?
server_pid=""
tail -n 2 "$log"
if [ "$rc" -ne 0 ]; then
  echo "quickstart: titan-server exited $rc on SIGTERM" >&2
  exit 1
fi
echo "titan-server stopped cleanly (exit 0)"

echo
echo "== Optimising the stage II margin (6-DOF, calm, SQP with central differences; the service"
echo "   takes optimisation requests once they land there) =="
opt_rc=0
"$bin/titan-top" optimize --max-iterations 40 || opt_rc=$?
if [ "$opt_rc" -eq 2 ]; then
  echo "quickstart: titan-top optimize rejected its input" >&2
  exit 1
fi
