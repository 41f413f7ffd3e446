#!/usr/bin/env bash
# A Discovery Server set-up (for networks without multicast): a `fastdds discovery` server on
# 127.0.0.1 and a port of this test's own (from the domain), and titan-server and titan-client
# loading deploy/dds/discovery-server-client.xml pointed at that port (everything on
# 127.0.0.1): the client finds the server through it and a simulate round trip works.
# Usage: discovery_server_test.sh BIN_DIR
source "$(dirname "$0")/service_lib.sh"
service_setup "$1" 89
root="$(cd "$(dirname "$0")/../.." && pwd)"
port=$(( 60000 + TITAN_DDS_DOMAIN ))
sed "s|<port>11811</port>|<port>$port</port>|" "$root/deploy/dds/discovery-server-client.xml" \
  >"$work/ds-client.xml"
grep -q "<port>$port</port>" "$work/ds-client.xml" || fail "the port was not substituted"
if grep -o "<address>[^<]*</address>" "$work/ds-client.xml" | grep -v "127.0.0.1"; then
  fail "the discovery-server profile names an address other than 127.0.0.1"
fi

# The discovery server itself (with the loopback profile, like every DDS process of the tests).
"$root/deploy/dds/run-discovery-server.sh" 127.0.0.1 "$port" >"$work/discovery.log" 2>&1 &
ds_pid=$!
for _ in $(seq 1 50); do
  grep -q "Server is running" "$work/discovery.log" && break
  kill -0 "$ds_pid" 2>/dev/null || fail "the discovery server exited: $(cat "$work/discovery.log")"
  sleep 0.1
done
grep -q "Server is running" "$work/discovery.log" ||
  fail "the discovery server did not start: $(cat "$work/discovery.log")"

export FASTRTPS_DEFAULT_PROFILES_FILE="$work/ds-client.xml"
id="discovery-server-test-$$"
start_server "$id"
# Discovery goes through the discovery server only: a client pointed at another port (where no
# discovery server runs) finds no server.
sed "s|<port>$port</port>|<port>$((port + 1))</port>|" "$work/ds-client.xml" >"$work/ds-wrong.xml"
rc=0
FASTRTPS_DEFAULT_PROFILES_FILE="$work/ds-wrong.xml" "$bin/client/titan-client" status --timeout 3 \
  >/dev/null 2>&1 || rc=$?
[ "$rc" -eq 3 ] || fail "a client without the discovery server exited $rc, expected 3 (no server)"
"$bin/client/titan-client" status --timeout 10 >"$work/status.out" || fail "status exited $?"
grep -q "$id" "$work/status.out" || fail "status did not list the server"
"$bin/client/titan-client" simulate --model 3dof --json >"$work/result.json" 2>/dev/null ||
  fail "simulate through the discovery server exited $?"
grep -q '"status": "SIMULATED"' "$work/result.json" || fail "not SIMULATED"
grep -q "\"server_id\": \"$id\"" "$work/result.json" || fail "answered by another server"
stop_server
kill -TERM "$ds_pid" 2>/dev/null || true
wait "$ds_pid" 2>/dev/null || true
echo "discovery server test passed"
