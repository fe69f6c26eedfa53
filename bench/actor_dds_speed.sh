#!/usr/bin/env bash
# One actor's env steps/s over Fast DDS against the same loop without DDS
# (build/bench/actor_steps), with no learner on the machine: a replay server
# whose rate limiter never holds the actor back, one trackgym-actor. Both
# evaluate the Q-network at every step but act uniformly at random (ε = 1),
# so that the work per step does not depend on a randomly initialised network.
# Isolates what publishing experience costs from CPU shared with a learner.
#
# This machine's speed drifts by up to ±25% between runs a minute apart, so
# the two are run in alternation, ROUNDS times, and each round's ratio is
# printed with the median of them.
#   bench/actor_dds_speed.sh [CONFIG] [ROUNDS] [EPISODES_PER_ROUND]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TRACKGYM_BUILD_DIR:-$root/build}"
config="${1:-$root/configs/basic.yaml}"
rounds="${2:-5}"
episodes="${3:-150}"
domain=25  # its ports (7400 + 250·domain) stay below the ephemeral range: docs/transport.md
out="$(mktemp -d)"
replay=
trap '[[ -n "$replay" ]] && kill "$replay" 2>/dev/null; wait 2>/dev/null || true; rm -rf "$out"' EXIT

common=(--config "$config" --set "transport.domain_id=$domain" --set logging.level=info)
ratios=()
for round in $(seq "$rounds"); do
  "$build/replay_server/trackgym-replay" "${common[@]}" --set replay.table.error_buffer=1e12 \
    > "$out/replay.log" 2>&1 &
  replay=$!
  "$build/actor/trackgym-actor" "${common[@]}" --actor-id 0 --num-actors 1 --max-episodes "$episodes" \
    --set actor.wait_for_weights_s=0 --set actor.epsilon_schedule=fixed --set actor.epsilon_start=1 \
    > "$out/actor.log" 2>&1 || { cat "$out/actor.log"; exit 1; }
  kill -TERM "$replay"
  wait "$replay" || true
  replay=
  line=$(grep "env steps/s" "$out/actor.log" | tail -1)
  steps=$(sed -n 's/.* episodes, \([0-9]*\) env steps in.*/\1/p' <<< "$line")
  dds=$(sed -n 's/.*(\([0-9.]*\) env steps\/s).*/\1/p' <<< "$line")
  bare_line=$("$build/bench/actor_steps" --config "$config" --steps "$steps" --epsilon 1)
  bare=$(sed -n 's/.* = \([0-9.]*\) steps\/s.*/\1/p' <<< "$bare_line")
  ratio=$(python3 -c "print(f'{float($dds) / float($bare):.2f}')")
  ratios+=("$ratio")
  echo "round $round: over DDS ${line#*actor-0: }"
  echo "round $round: without DDS $bare_line"
  echo "round $round: ratio $ratio"
done
python3 -c "import statistics, sys; r = [float(x) for x in sys.argv[1:]]; print(f'ratio over DDS / without DDS: median {statistics.median(r):.2f} of {len(r)} rounds (min {min(r):.2f}, max {max(r):.2f})')" "${ratios[@]}"
