#!/usr/bin/env bash
# What the complex task costs a checkpoint, part by part: greedy episodes of
# complex level 3's geometry (21-30 m, ±135°, ±4 m) with the target hovering
# or moving between waypoints as the complex preset moves it (1.1 m/s at
# level 3), among 0, 10, 20 and 40 obstacles (40 is the complex task). Every
# row plays the same episodes (seeds from --seed), so the differences are
# the task's, not the draw's. Prints one Markdown row per variant: success,
# collisions, time limits, mean interception steps and reward.
#
# Episode-counted: it may run beside a training run (it is only slowed).
#   bench/transfer_gap.sh CHECKPOINT [EPISODES] [SEED]
#   bench/transfer_gap.sh runs/x/basic_wide/checkpoints/checkpoint-18162 50
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
trackgym="${TRACKGYM:-${TRACKGYM_BUILD_DIR:-$root/build}/launcher/trackgym}"
checkpoint="${1:?usage: bench/transfer_gap.sh CHECKPOINT [EPISODES] [SEED]}"
episodes="${2:-50}"
seed="${3:-1000000}"
variants=(
  "0 hover"
  "0 random_waypoints"
  "10 random_waypoints"
  "20 random_waypoints"
  "40 random_waypoints"
  "40 hover"
)
echo "$checkpoint: $episodes greedy episodes per row at complex level 3 from seed $seed"
echo
echo "| obstacles | target | success % | collisions | time limits | interception steps | reward |"
echo "| --- | --- | --- | --- | --- | --- | --- |"
for variant in "${variants[@]}"; do
  read -r obstacles behavior <<< "$variant"
  out="$("$trackgym" eval --checkpoint "$checkpoint" --env complex --level 3 --episodes "$episodes" \
    --seed "$seed" --set "env.scene.num_obstacles=$obstacles" "env.target.behavior=$behavior")"
  # The result row: | algorithm | success % | mean interception steps | mean reward |
  result="$(grep -E '^\| [a-z_]+ \| [0-9.]+ \|' <<< "$out" | grep -v '^| algorithm' | head -1)"
  ended="$(grep '^episodes ended by:' <<< "$out")"
  [[ -n "$result" && -n "$ended" ]] || { echo "transfer_gap: unexpected output of trackgym eval:" >&2; echo "$out" >&2; exit 1; }
  IFS='|' read -r _ _ success steps reward _ <<< "$result"
  collisions="$(sed -E 's/.*collision ([0-9]+).*/\1/' <<< "$ended")"
  limits="$(sed -E 's/.*time_limit ([0-9]+).*/\1/' <<< "$ended")"
  target="moving"
  [[ "$behavior" == hover ]] && target="hovering"
  echo "| $obstacles | $target | ${success// /} | $collisions | $limits | ${steps// /} | ${reward// /} |"
done
