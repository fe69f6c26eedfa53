#!/usr/bin/env bash
# The main job on this machine: installs what is missing and builds
# (deploy/build.sh), then trains
# a drone on the basic scene with a local cluster (replay server, learner,
# actors) for 60 minutes, then evaluates the final checkpoint and the best
# one (chosen on other seeds while training) over 100 episodes. Arguments go to `trackgym train` (see --help), e.g.
#   deploy/run.sh --duration 20m --actors 3
#   deploy/run.sh --config configs/complex.yaml --duration 2h
# The run directory (runs/train-<date>-<time>/) holds the config, logs,
# metrics, checkpoints, best/, evaluations.csv and the learning curves
# reward.png and success.png.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TRACKGYM_BUILD_DIR:-$root/build}"

bash "$root/deploy/build.sh"
cd "$root"
run_dir="runs/train-$(date +%Y%m%d-%H%M%S)"
"$build/launcher/trackgym" train --config configs/basic.yaml --duration 60m --run-dir "$run_dir" "$@"
"$build/launcher/trackgym" eval --checkpoint "$run_dir" --episodes 100
if [[ -d "$run_dir/best" ]]; then
  "$build/launcher/trackgym" eval --checkpoint "$run_dir/best" --episodes 100
fi
