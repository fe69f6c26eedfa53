#!/usr/bin/env bash
# The main job on this machine: installs what is missing, builds, runs.
#
# Until the training cluster (`trackgym train`) lands, the most useful thing
# that exists is the simulator with the scripted pursuit policy: 20 episodes
# of the basic scene with their success rate, one video per episode (RGB |
# depth with distance, reward and action overlaid) under runs/sim-<time>/.
# Arguments go to trackgym-sim (see --help), e.g.
#   deploy/run.sh --config configs/complex.yaml --episodes 50
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TRACKGYM_BUILD_DIR:-$root/build}"

bash "$root/deploy/build.sh"
out="$root/runs/sim-$(date +%Y%m%d-%H%M%S)"
"$build/actor/trackgym-sim" --config "$root/configs/basic.yaml" --episodes 20 \
  --out "$out" --video "$@"
echo "videos: $out/episode_*/episode.avi"
