#!/usr/bin/env bash
# Server host of a multi-machine cluster: a Fast DDS discovery server, the
# replay server and the learner (deploy/multi_machine.md).
#   deploy/run-server-host.sh CONFIG RUN_DIR [PORT]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TRACKGYM_BUILD_DIR:-$root/build}"
config="${1:?config YAML}"
run_dir="${2:?run directory}"
port="${3:-11811}"
mkdir -p "$run_dir/logs"
pids=()
stop() {
  # Learner first (final checkpoint), then the replay server, then discovery.
  for pid in "${pids[2]:-}" "${pids[1]:-}" "${pids[0]:-}"; do
    [[ -n "$pid" ]] && kill -TERM "$pid" 2>/dev/null && wait "$pid" 2>/dev/null || true
  done
}
trap stop EXIT INT TERM
fast-discovery-server -i 0 -l 0.0.0.0 -p "$port" > "$run_dir/logs/discovery.log" 2>&1 &
pids+=($!)
sleep 1
server="127.0.0.1:$port"
"$build/replay_server/trackgym-replay" --config "$config" \
  --set "transport.discovery_server=$server" --set "replay.checkpoint_dir=$run_dir/replay_checkpoints" \
  > "$run_dir/logs/replay.log" 2>&1 &
pids+=($!)
"$build/learner/trackgym-learner" --config "$config" --run-dir "$run_dir" \
  --set "transport.discovery_server=$server" > "$run_dir/logs/learner.log" 2>&1 &
pids+=($!)
echo "discovery server on port $port; replay server and learner running (logs in $run_dir/logs). Ctrl-C stops."
wait "${pids[2]}"
