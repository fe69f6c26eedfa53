#!/usr/bin/env bash
# The installed TrackGym, used from outside its tree: `cmake --install` into a
# temporary prefix, a consumer project built with find_package(TrackGym) that
# steps the env and acts in it with the installed Q-network, and composes a
# replay server and an actor over DDS (COMPONENTS services), the installed executables run from another directory with
# presets found by name in <prefix>/share/trackgym (a short training cluster
# among them, whose checkpoint the consumer then loads), and the installed
# Python package. Usage: install_test.sh BUILD_DIR SOURCE_DIR [PYTHON] (no Python: no Python module built)
set -euo pipefail
build="$1" source="$2" python="${3:-}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"

fail() { echo "install test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" > "$work/install.log" || { cat "$work/install.log"; fail "cmake --install failed"; }
for f in bin/trackgym bin/trackgym-sim bin/trackgym-actor bin/trackgym-learner bin/trackgym-replay \
         share/trackgym/trackgym_profiles.xml share/trackgym/configs/basic.yaml share/trackgym/configs/complex.yaml \
         lib/cmake/TrackGym/TrackGymConfig.cmake include/trackgym/sim/drone_env.h lib/libtrackgym_sim.a \
         include/trackgym/policy/acting_policy.h lib/libtrackgym_policy.a include/trackgym/learner/load_policy.h \
         lib/libtrackgym_policy_loader.a lib/cmake/TrackGym/TrackGymServicesTargets.cmake include/trackgym/msg/Experience.h \
         include/trackgym/actor/actor_service.h include/trackgym/replay/replay_service.h lib/libtrackgym_actor_service.a; do
  [[ -e "$prefix/$f" ]] || fail "$f was not installed"
done

cmake -S "$source/tests/install/consumer" -B "$work/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" > "$work/consumer.log" 2>&1 || { cat "$work/consumer.log"; fail "find_package(TrackGym) failed"; }
cmake --build "$work/consumer" >> "$work/consumer.log" 2>&1 || { cat "$work/consumer.log"; fail "the consumer did not build"; }
out="$("$work/consumer/step_env")"
[[ "$out" == "intercepted after "* ]] || fail "the consumer's scripted episode ended '$out'"
echo "consumer: $out"
out="$("$work/consumer/act_policy")"
[[ "$out" =~ ^acted\ [0-9]+\ steps:\ (intercepted|collision|geofence|return_cutoff|time_limit) ]] || fail "the policy consumer's episode ended '$out'"
echo "policy consumer: $out"
# Services of the user's own process: a replay server and an actor over DDS
# (domains 95 and 96 are this test's: tests/support/test_domains.h).
out="$("$work/consumer/serve_and_act" "$prefix/share/trackgym/configs/basic.yaml" 96 2 2> "$work/serve.log")" \
  || { tail -20 "$work/serve.log"; fail "the services consumer failed: '$out'"; }
out="${out##*$'\n'}"  # its last line; the services log above it
[[ "$out" =~ ^replay\ holds\ [1-9][0-9]*\ sequences\ .*from\ 2\ episodes$ ]] || fail "the services consumer: '$out'"
echo "services consumer: $out"

# From a directory with no configs/: the installed presets, found by name.
mkdir "$work/elsewhere" && cd "$work/elsewhere"
"$prefix/bin/trackgym" --help | grep -q "train" || fail "trackgym --help"
# The installed preset (not the source tree's) is the one used: give it a 5-step time limit.
printf 'base: basic.yaml\nenv:\n  max_steps: 5\n' > "$prefix/share/trackgym/configs/short.yaml"
out="$("$prefix/bin/trackgym-sim" --config short --policy forward --episodes 1)"
grep -q "time_limit after 5 steps" <<< "$out" || fail "trackgym-sim --config short did not use the installed preset: $out"
if "$prefix/bin/trackgym-sim" --config no_such_preset --episodes 1 > "$work/bad.log" 2>&1; then
  fail "an unknown preset was accepted"
fi
grep -q "no_such_preset" "$work/bad.log" || fail "the error does not name the preset: $(cat "$work/bad.log")"

# A training cluster of the installed executables (presets and DDS profiles
# found from the prefix); its final learner checkpoint acts in the consumer
# through TrackGym::policy_loader.
"$prefix/bin/trackgym" train --config short --actors 1 --duration 20s --run-dir "$work/elsewhere/run" \
  --set transport.domain_id=95 \
  > "$work/train.log" 2>&1 || { tail -20 "$work/train.log"; fail "trackgym train from outside the tree"; }
checkpoint="$(ls -d "$work/elsewhere/run/checkpoints/checkpoint-"* 2>/dev/null | sort -V | tail -1)"
[[ -n "$checkpoint" ]] || { tail -20 "$work/train.log"; fail "the installed cluster wrote no learner checkpoint"; }
out="$("$work/consumer/act_policy" "$checkpoint")" || fail "the policy consumer did not load $checkpoint"
[[ "$out" =~ \(weights\ of\ update\ ${checkpoint##*-}\)$ ]] || fail "the policy consumer acted with other weights: '$out'"
echo "policy consumer, trained: $out"
# TrackGym::policy_loader and TrackGym::sim are usable without DDS.
bash "$source/tests/support/needs_none_of.sh" "$work/consumer/act_policy" libfastrtps libfastcdr \
  || fail "the policy consumer needs Fast DDS"

[[ -z "$python" ]] || PYTHONPATH="$prefix/lib/python3/dist-packages" "$python" -c "
import trackgym
env = trackgym.DroneEnv('$prefix/share/trackgym/configs/basic.yaml')
obs, info = env.reset(seed=1)
assert obs['depth'].shape == (45, 128), obs['depth'].shape
print('python: the installed package steps', trackgym.ACTION_NAMES[env.scripted_action()])
" || fail "the installed Python package"
echo "installed TrackGym works from $work/elsewhere"
