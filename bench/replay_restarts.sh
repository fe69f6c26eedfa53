#!/usr/bin/env bash
# Replay-server restarts into a live cluster: a learner and one actor keep
# running while the replay server is started with --restore, SIGKILLed 2-5 s
# later, and started again 1 s after, CYCLES times. A restarted server's
# participant discovers the cluster while it restores, so its readers are
# created into live traffic (the start-up race of docs/training.md).
# Prints one line per cycle and the number of servers that exited on their
# own (a crash) instead of being killed; exits 1 if any did.
#   bench/replay_restarts.sh DIR [CYCLES]
# DIR is made by a 30-second `trackgym train` on its own DDS domain (77).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TRACKGYM_BUILD_DIR:-$root/build}"
dir="$(realpath -m "${1:?usage: bench/replay_restarts.sh DIR [CYCLES]}")"
cycles="${2:-60}"
mkdir -p "$dir"
run="$dir/run"
if [[ ! -f "$run/config.yaml" ]]; then
  "$build/launcher/trackgym" train --config "$root/configs/basic.yaml" --run-dir "$run" --actors 1 \
    --duration 30s --set transport.domain_id=77 > "$dir/train.out" 2>&1
fi
config="$run/config.yaml"
"$build/learner/trackgym-learner" --config "$config" --run-dir "$run" --resume > "$dir/learner.out" 2>&1 &
learner=$!
"$build/actor/trackgym-actor" --config "$config" --actor-id 0 --num-actors 1 > "$dir/actor.out" 2>&1 &
actor=$!
trap 'kill -INT $actor $learner 2>/dev/null; wait $actor $learner 2>/dev/null || true' EXIT
crashes=0
for ((i = 1; i <= cycles; ++i)); do
  "$build/replay_server/trackgym-replay" --config "$config" --restore > "$dir/replay.$i.out" 2>&1 &
  replay=$!
  sleep $((RANDOM % 4 + 2))
  if kill -0 "$replay" 2>/dev/null; then
    kill -9 "$replay"
    wait "$replay" 2>/dev/null || true
    outcome=killed
  else
    code=0
    wait "$replay" || code=$?
    outcome="exited by itself ($code)"
    crashes=$((crashes + 1))
  fi
  echo "cycle $i: $outcome"
  sleep 1
done
echo "replay servers restarted: $cycles, exited by themselves: $crashes"
((crashes == 0))
