#!/usr/bin/env python3
"""How far a checkpoint's Q-values are from the returns its policy gets.

Plays greedy episodes of the run's scene with a checkpoint (the Python
module, build/python) and compares, at every step, the Q-value of the action
taken with the discounted return that actually followed, both in the
learner's units (rewards times learner.reward_scale, then h(x) when
learner.value_rescaling is on). Rows group the steps by how many steps were
left to the episode's end; the last columns are the share of each greedy
action. A converged learner has Q close to the return where the policy
succeeds; a Q far below it means the values have not caught up with the
rewards, and the greedy action rests on small gaps between unconverged
values.

  PYTHONPATH=build/python bench/value_calibration.py runs/seed-1/best [--episodes 20]
Needs numpy and PyYAML.
"""
import argparse
import math
from collections import Counter
from pathlib import Path

import numpy as np
import yaml

import trackgym


def run_config(checkpoint):
    for directory in [checkpoint, *checkpoint.parents]:
        if (directory / "config.yaml").is_file():
            return directory / "config.yaml"
    raise SystemExit(f"value_calibration: no config.yaml in {checkpoint} or above it")


# Groups of steps left to the episode's end: 1, 2, 3, 4-6, 7-12, ...
STEPS_LEFT_GROUPS = [(1, 1), (2, 2), (3, 3), (4, 6), (7, 12), (13, 25), (26, 50), (51, 100), (101, 10**9)]


def rescale(x, epsilon):
    return math.copysign(math.sqrt(abs(x) + 1) - 1, x) + epsilon * x


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("checkpoint", type=Path, help="a run directory, its best/ or checkpoints/, or one checkpoint")
    parser.add_argument("--episodes", type=int, default=20)
    parser.add_argument("--seed", type=int, default=3000000, help="first episode seed (the training evaluations')")
    args = parser.parse_args()
    config = run_config(args.checkpoint.resolve())
    learner = yaml.safe_load(config.read_text()).get("learner", {})
    gamma = float(learner.get("gamma", 0.99))
    scale = float(learner.get("reward_scale", 1.0))
    rescaling = bool(learner.get("value_rescaling", False))
    epsilon = float(learner.get("rescaling_epsilon", 1e-3))

    policy = trackgym.Policy.load(str(args.checkpoint), config=str(config))
    env = trackgym.DroneEnv(config=str(config))
    by_steps_left = {}
    actions = Counter()
    endings = Counter()
    for episode in range(args.episodes):
        obs, _ = env.reset(seed=args.seed + episode)
        state = None
        q_taken, rewards = [], []
        while True:
            action, state = policy.act(obs, state)
            q_taken.append(policy.q_values[action])
            actions[trackgym.ACTION_NAMES[action]] += 1
            obs, reward, terminated, truncated, info = env.step(action)
            rewards.append(reward * scale)
            if terminated or truncated:
                endings[info["termination"]] += 1
                break
        ret = 0.0
        for left, (q, r) in enumerate(zip(reversed(q_taken), reversed(rewards)), start=1):
            ret = r + gamma * ret
            target = rescale(ret, epsilon) if rescaling else ret
            group = next(g for g in STEPS_LEFT_GROUPS if g[0] <= left <= g[1])
            by_steps_left.setdefault(group, []).append((q, target))

    print(f"{args.checkpoint}: {args.episodes} greedy episodes, endings {dict(endings)}")
    print(f"units: rewards x {scale}{', then h(x)' if rescaling else ''}; gamma {gamma}")
    print("steps left   steps   mean Q(taken)   mean return   return - Q")
    for group in sorted(by_steps_left):
        q, target = np.array(by_steps_left[group]).T
        label = f"{group[0]}" if group[0] == group[1] else f"{group[0]}-{group[1]}"
        print(f"{label:>10} {len(q):7d} {q.mean():15.3f} {target.mean():13.3f} {target.mean() - q.mean():12.3f}")
    total = sum(actions.values())
    print("greedy actions: " + ", ".join(f"{a} {100 * n / total:.0f}%" for a, n in actions.most_common()))


if __name__ == "__main__":
    main()
