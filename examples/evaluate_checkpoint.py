#!/usr/bin/python3
"""Evaluate a trained checkpoint from Python (greedy) and write a video of its first episode.

    PYTHONPATH=build/python /usr/bin/python3 examples/evaluate_checkpoint.py runs/basic-s3/best --episodes 20 --video runs/video

The same episodes as `trackgym eval --checkpoint CHECKPOINT --episodes N --seed S`.
"""

import argparse
import os

import trackgym


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("checkpoint", help="a run directory, its best/ or checkpoints/, or one checkpoint")
    parser.add_argument("--episodes", type=int, default=20)
    parser.add_argument("--seed", type=int, default=1000000, help="seed of the first episode (then +1)")
    parser.add_argument("--config", help="the run's config (default: its config.yaml)")
    parser.add_argument("--video", help="write the first episode as VIDEO/episode_0/episode.avi")
    args = parser.parse_args()

    policy = trackgym.Policy.load(args.checkpoint, config=args.config)
    env = trackgym.DroneEnv(args.config or run_config(policy.checkpoint))
    endings, total, steps_to_catch = {}, 0.0, []
    for episode in range(args.episodes):
        env.record(args.video if args.video and episode == 0 else None)
        obs, _ = env.reset(seed=args.seed + episode, options={"curriculum_level": policy.evaluation_level})
        state = None
        while True:
            action, state = policy.act(obs, state)
            obs, _, terminated, truncated, info = env.step(action)
            if terminated or truncated:
                break
        endings[info["termination"]] = endings.get(info["termination"], 0) + 1
        total += info["episode_return"]
        if info["termination"] == "intercepted":
            steps_to_catch.append(info["step"])
    env.record(None)
    success = 100.0 * len(steps_to_catch) / args.episodes
    print(f"checkpoint {policy.checkpoint} (update {policy.updates}), {policy.algorithm}, {args.episodes} episodes: "
          f"success {success:.1f}%, mean interception steps "
          f"{sum(steps_to_catch) / len(steps_to_catch) if steps_to_catch else float('nan'):.0f}, "
          f"mean reward {total / args.episodes:.1f}")
    print("episodes ended by: " + ", ".join(f"{k} {v}" for k, v in sorted(endings.items())))


def run_config(checkpoint):
    """The config.yaml nearest above the checkpoint, as trackgym eval finds it."""
    directory = os.path.abspath(checkpoint)
    while directory != os.path.dirname(directory):
        if os.path.exists(os.path.join(directory, "config.yaml")):
            return os.path.join(directory, "config.yaml")
        directory = os.path.dirname(directory)
    raise SystemExit(f"no config.yaml above {checkpoint}; pass --config")


if __name__ == "__main__":
    main()
