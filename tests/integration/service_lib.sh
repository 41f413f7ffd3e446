#!/usr/bin/env bash
# Shared by the service integration tests (sourced): a distinct DDS domain per test, a server
# that is stopped and a shared-memory clean-up on exit.
#   service_setup BIN_DIR OFFSET   sets bin, TITAN_DDS_DOMAIN (base + OFFSET), work (temp dir)
#   start_server ID [OPTIONS...]   starts titan-server in the background, waits for "ready"
#   stop_server                    SIGTERM, waits, fails unless it exits 0
#   fail MESSAGE                   prints the message and the server log, exits 1
set -euo pipefail

service_setup() {
  bin="$1"
  : "${FASTRTPS_DEFAULT_PROFILES_FILE:?the loopback profile must be loaded (deploy/dds/loopback.xml)}"
  # The base is the run's domain (deploy/test.sh sets it) or ctest's pid; the offset keeps the
  # tests of one run apart when they run in parallel.
  local base="${TITAN_DDS_DOMAIN:-$PPID}"
  export TITAN_DDS_DOMAIN=$(( (base + $2) % 200 + 10 ))
  work=$(mktemp -d)
  server_pid=""
  trap service_cleanup EXIT
  echo "domain $TITAN_DDS_DOMAIN"
}

service_cleanup() {
  if [ -n "${server_pid:-}" ]; then kill "$server_pid" 2>/dev/null || true; fi
  jobs -p | xargs -r kill 2>/dev/null || true
  wait 2>/dev/null || true
  fastdds shm clean >/dev/null 2>&1 || true
  rm -rf "$work"
}

fail() {
  echo "FAIL: $*"
  if [ -f "$work/server.log" ]; then echo "--- server log"; cat "$work/server.log"; fi
  exit 1
}

start_server() {
  local id="$1"
  shift
  "$bin/server/titan-server" --server-id "$id" --run-for 300 "$@" 2>"$work/server.log" &
  server_pid=$!
  for _ in $(seq 1 100); do
    grep -q " ready on domain " "$work/server.log" && return 0
    kill -0 "$server_pid" 2>/dev/null || fail "the server exited at start-up"
    sleep 0.1
  done
  fail "the server did not announce readiness"
}

stop_server() {
  kill -TERM "$server_pid"
  local rc=0
  wait "$server_pid" || rc=$?
  server_pid=""
  [ "$rc" -eq 0 ] || fail "the server exited $rc on SIGTERM"
  grep -q "stopped" "$work/server.log" || fail "the server did not log its stop"
}

# Waits until the server log matches a pattern (10 s).
wait_for_log() {
  for _ in $(seq 1 100); do
    grep -q "$1" "$work/server.log" && return 0
    sleep 0.1
  done
  fail "the server log never showed: $1"
}
