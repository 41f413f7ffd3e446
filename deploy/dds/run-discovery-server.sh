#!/usr/bin/env bash
# Runs a Fast DDS Discovery Server (server id 0) for networks without multicast: the servers
# and clients then load deploy/dds/discovery-server-client.xml pointing at ADDRESS:PORT.
# The same as `fastdds discovery -i 0 -l ADDRESS -p PORT`, but runs the server binary itself
# (the fastdds command is a Python wrapper around it: a SIGINT sent to the wrapper alone did not
# stop the server), so that systemd or a script can stop it with SIGTERM.
# Usage: deploy/dds/run-discovery-server.sh [ADDRESS [PORT]]   (default 127.0.0.1 11811)
# ADDRESS is the address of this machine that the others reach (127.0.0.1: this machine only).
set -euo pipefail
address="${1:-127.0.0.1}"
port="${2:-11811}"
if command -v fast-discovery-server >/dev/null 2>&1; then
  exec fast-discovery-server -i 0 -l "$address" -p "$port"
fi
exec fastdds discovery -i 0 -l "$address" -p "$port"
