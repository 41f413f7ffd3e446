#!/usr/bin/env bash
# Shared by the service integration tests (sourced): a distinct DDS domain per test, a server
# that is stopped and a shared-memory clean-up on exit.
#   service_setup BIN_DIR OFFSET   sets bin, TITAN_DDS_DOMAIN (base + OFFSET), work (temp dir)
#   start_server ID [OPTIONS...]   starts titan-server in the background, waits for "ready"
#   stop_server                    SIGTERM, waits, fails unless it exits 0
#   launch_server LOG ID [OPTS...] starts another titan-server logging to LOG, waits for
#                                  "ready"; its pid is in launched_pid (stopped on exit)
#   fail MESSAGE                   prints the message and the server logs, exits 1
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
  for log in "$work"/*.log; do
    [ -f "$log" ] || continue
    echo "--- $(basename "$log")"
    cat "$log"
  done
  exit 1
}

launch_server() {
  local log="$1" id="$2"
  shift 2
  "$bin/server/titan-server" --server-id "$id" --run-for 300 "$@" 2>"$log" &
  launched_pid=$!
  for _ in $(seq 1 100); do
    grep -q " ready on domain " "$log" && return 0
    kill -0 "$launched_pid" 2>/dev/null || fail "server $id exited at start-up"
    sleep 0.1
  done
  fail "server $id did not announce readiness"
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

# Waits until the server log (or the file given second) matches a pattern (10 s).
wait_for_log() {
  local file="${2:-$work/server.log}"
  for _ in $(seq 1 100); do
    grep -q "$1" "$file" && return 0
    sleep 0.1
  done
  fail "$(basename "$file") never showed: $1"
}

# Waits until the server log (or the file given third) has at least N lines matching a pattern
# (20 s).
wait_for_count() {
  local file="${3:-$work/server.log}"
  for _ in $(seq 1 200); do
    [ "$(grep -c -- "$1" "$file" || true)" -ge "$2" ] && return 0
    sleep 0.1
  done
  fail "$(basename "$file") never showed $2 lines matching: $1"
}
