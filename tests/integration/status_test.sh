#!/usr/bin/env bash
# A real titan-server announces itself and titan-client status finds it over loopback DDS; with
# no server running, the client says so and exits 3. Usage: status_test.sh BIN_DIR
set -euo pipefail
bin="$1"
: "${FASTRTPS_DEFAULT_PROFILES_FILE:?the loopback profile must be loaded (deploy/dds/loopback.xml)}"
# The run's domain (deploy/test.sh sets it) or ctest's pid, plus an offset of its own: the
# service tests (service_lib.sh) use other offsets, so parallel tests never share a domain.
export TITAN_DDS_DOMAIN=$(( (${TITAN_DDS_DOMAIN:-$PPID} + 3) % 200 + 10 ))
id="status-test-$$"
log=$(mktemp)
cleanup() {
  [ -n "${server_pid:-}" ] && kill "$server_pid" 2>/dev/null || true
  wait 2>/dev/null || true
  fastdds shm clean >/dev/null 2>&1 || true
  rm -f "$log"
}
trap cleanup EXIT

"$bin/server/titan-server" --server-id "$id" --jobs 3 --run-for 60 2>"$log" &
server_pid=$!
out=$("$bin/client/titan-client" status --timeout 15)
echo "$out"
grep -q "^$id " <<<"$out" || { echo "FAIL: server $id not listed"; exit 1; }
grep -q "titan4" <<<"$out" || { echo "FAIL: mission titan4 not announced"; exit 1; }
awk -v id="$id" '$1 == id && $3 == 3 { found = 1 } END { exit !found }' <<<"$out" \
  || { echo "FAIL: worker count 3 not announced"; exit 1; }

kill -TERM "$server_pid"
wait "$server_pid"
grep -q "stopped" "$log" || { echo "FAIL: server did not stop cleanly on SIGTERM"; cat "$log"; exit 1; }
server_pid=""

set +e
"$bin/client/titan-client" status --timeout 2 2>"$log"
rc=$?
set -e
[ "$rc" -eq 3 ] || { echo "FAIL: expected exit 3 with no server, got $rc"; exit 1; }
grep -q "no server answered" "$log" || { echo "FAIL: no clear message"; cat "$log"; exit 1; }
echo "status test passed"
