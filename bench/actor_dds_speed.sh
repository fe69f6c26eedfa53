#!/usr/bin/env bash
# One actor's env steps/s over Fast DDS against the same loop without DDS
# (build/bench/actor_steps), with no learner on the machine: a replay server
# whose rate limiter never holds the actor back, one trackgym-actor. Both
# evaluate the Q-network at every step but act uniformly at random (ε = 1),
# so that the work per step does not depend on a randomly initialised network.
# Isolates what publishing experience costs from CPU shared with a learner.
#   bench/actor_dds_speed.sh [CONFIG] [EPISODES]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TRACKGYM_BUILD_DIR:-$root/build}"
config="${1:-$root/configs/basic.yaml}"
episodes="${2:-100}"
domain=205
out="$(mktemp -d)"
trap 'kill "$replay" 2>/dev/null || true; wait 2>/dev/null || true; rm -rf "$out"' EXIT

"$build/bench/actor_steps" --config "$config" --steps 10000 --epsilon 1 | tee "$out/bare.txt"
bare=$(sed -n 's/.* = \([0-9.]*\) steps\/s.*/\1/p' "$out/bare.txt")

common=(--config "$config" --set "transport.domain_id=$domain" --set logging.level=info)
"$build/replay_server/trackgym-replay" "${common[@]}" --set replay.table.error_buffer=1e12 \
  > "$out/replay.log" 2>&1 &
replay=$!
"$build/actor/trackgym-actor" "${common[@]}" --actor-id 0 --num-actors 1 --max-episodes "$episodes" \
  --set actor.wait_for_weights_s=0 --set actor.epsilon_schedule=fixed --set actor.epsilon_start=1 > "$out/actor.log" 2>&1 || { cat "$out/actor.log"; exit 1; }
kill -TERM "$replay"
wait "$replay" || true
line=$(grep "env steps/s" "$out/actor.log" | tail -1)
echo "actor over DDS: ${line#*actor-0: }"
dds=$(sed -n 's/.*(\([0-9.]*\) env steps\/s).*/\1/p' <<< "$line")
python3 -c "print(f'ratio over DDS / without DDS: {float($dds) / float($bare):.2f}')"
