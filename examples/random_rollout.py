#!/usr/bin/python3
"""Random actions in the basic scene: how often luck alone intercepts the target.

    PYTHONPATH=build/python /usr/bin/python3 examples/random_rollout.py --episodes 20
"""

import argparse

import trackgym


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default="configs/basic.yaml", help="preset file")
    parser.add_argument("--episodes", type=int, default=20)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="override a config key")
    args = parser.parse_args()

    env = trackgym.DroneEnv(args.config, overrides=dict(kv.split("=", 1) for kv in args.set))
    env.action_space.seed(args.seed)
    endings = {}
    total = 0.0
    for episode in range(args.episodes):
        env.reset(seed=args.seed + episode)
        while True:
            _, _, terminated, truncated, info = env.step(env.action_space.sample())
            if terminated or truncated:
                break
        endings[info["termination"]] = endings.get(info["termination"], 0) + 1
        total += info["episode_return"]
    print(f"random policy, {args.episodes} episodes: mean return {total / args.episodes:.1f}, "
          + ", ".join(f"{k} {v}" for k, v in sorted(endings.items())))


if __name__ == "__main__":
    main()
