#!/usr/bin/env bash
# Actor host of a multi-machine cluster (deploy/multi_machine.md): COUNT
# actors, restarted when they die, until Ctrl-C.
#   deploy/run-actor-host.sh CONFIG SERVER_HOST:PORT FIRST_ID COUNT TOTAL
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TRACKGYM_BUILD_DIR:-$root/build}"
config="${1:?config YAML}"
discovery="${2:?discovery server HOST:PORT}"
first="${3:?first actor id}"
count="${4:?actors on this host}"
total="${5:?actors in the cluster}"
mkdir -p runs/actor-logs
loops=()
stop() {
  for pid in "${loops[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  wait || true
}
trap stop EXIT INT TERM
for ((i = first; i < first + count; ++i)); do
  (
    child=""
    trap '[[ -n "$child" ]] && kill -TERM "$child" 2>/dev/null; wait; exit 0' TERM
    while true; do
      "$build/actor/trackgym-actor" --config "$config" --discovery "$discovery" \
        --actor-id "$i" --num-actors "$total" >> "runs/actor-logs/actor-$i.log" 2>&1 &
      child=$!
      wait "$child" || true
      sleep 1
    done
  ) &
  loops+=($!)
done
echo "$count actors running (logs in runs/actor-logs). Ctrl-C stops."
wait
