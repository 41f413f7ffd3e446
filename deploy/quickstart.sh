#!/usr/bin/env bash
# The main job, end to end, on the bundled Titan IV mission: installs the dependencies, builds
# the release preset, fits the SRM table, starts a titan-server on this machine (loopback DDS,
# a free domain), flies the mission through it (6-DOF) with the calm and the severe wind and
# with the bundled upper-air sounding (progress, then the events, injection conditions, margin
# and loads), then, the main job, optimises the calm flight's stage II propellant margin over
# the mission's targeting controls through the service (progress after every iteration, then
# the controls, constraints, events, injection conditions and margin), lists the server and
# stops it cleanly.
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
"$server_bin" --server-id quickstart --threads 2 --run-for 1800 2>"$log" &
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
echo "== The main job: the stage II propellant margin optimised over the mission's targeting"
echo "   controls (6-DOF, calm; SQP with the NAVE partials, the variational passes on 2 threads"
echo "   of the server) =="
opt_rc=0
"$bin/titan-client" optimize --server quickstart --mission titan4 --wind data/winds/calm.csv \
  --max-iterations 100 || opt_rc=$?
case "$opt_rc" in
  0) ;;
  1) echo "quickstart: the optimisation ended without converging (see its message above)" ;;
  *)
    echo "quickstart: titan-client optimize exited $opt_rc" >&2
    exit 1
    ;;
esac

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
