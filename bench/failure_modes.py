#!/usr/bin/env python3
"""Why a checkpoint's greedy episodes fail: where the target was when they ended.

Plays greedy episodes of the run's scene at one curriculum level with a
checkpoint (the Python module, build/python), or with the scripted pursuit
as a reference, and sorts every episode by how it went:

  intercepted          the target was intercepted;
  never in view        the target never entered the camera's field of view;
  never near           it was in view, but the agent never came within --near m;
  near, above/below    the agent came within --near m and did not intercept; at
                       its closest approach the target was above or below the
                       vertical field of view (so a level's altitude offset
                       outgrew what the camera shows at close range);
  near, beside         the same, with the target beside the field of view
                       (the agent circles it);
  near, in view        the same, with the target in view (a crash or the limit
                       came first).

--task CONFIG plays the env of another run config (with the same camera),
so that two runs whose curricula differ compare on one task.

--actions also prints which actions the policy takes within --near m of the
target, by where the target is: above the frame, below it, or in its rows
(whether a policy climbs toward a target it can no longer see).

"In view" is geometric (bearing and elevation inside the field of view); it
ignores occlusion. Prints one row per group (episodes, mean steps, mean
closest distance, mean altitude gap at the closest approach) and, with
--episodes-table, one row per episode.

  PYTHONPATH=build/python bench/failure_modes.py runs/x/basic_wide --level 3 [--max-steps 150]
  PYTHONPATH=build/python bench/failure_modes.py runs/x/basic_wide --level 3 --scripted
  PYTHONPATH=build/python bench/failure_modes.py runs/y/basic_wide --level 1 --task runs/x/basic_wide/config.yaml
Needs numpy and PyYAML.
"""
import argparse
import math
from collections import defaultdict
from pathlib import Path

import yaml

import trackgym


def run_config(checkpoint):
    for directory in [checkpoint, *checkpoint.parents]:
        if (directory / "config.yaml").is_file():
            return directory / "config.yaml"
    raise SystemExit(f"failure_modes: no config.yaml in {checkpoint} or above it")


def camera_half_fov_deg(config):
    camera = yaml.safe_load(config.read_text()).get("env", {}).get("camera", {})
    horizontal = float(camera.get("horizontal_fov_deg", 90.0))
    aspect = float(camera.get("height", 45)) / float(camera.get("width", 128))
    vertical = 2 * math.degrees(math.atan(math.tan(math.radians(horizontal / 2)) * aspect))
    return horizontal / 2, vertical / 2


def target_direction_deg(info):
    """(bearing, elevation) of the target seen from the agent, degrees."""
    distance, gap = info["distance"], info["altitude_gap"]
    horizontal = math.sqrt(max(distance * distance - gap * gap, 1e-9))
    return info["heading_deg"], math.degrees(math.atan2(gap, horizontal))


def vertical_place(elevation, half_fov):
    if elevation > half_fov[1]:
        return "above the frame"
    if elevation < -half_fov[1]:
        return "below the frame"
    return "in the frame's rows"


def play(env, policy, seed, level, half_fov, near, actions_near):
    """(final info, whether the target was ever in view, the info at the closest approach).

    Counts every action taken within `near` m of the target in actions_near[vertical place][action]."""
    obs, info = env.reset(seed=seed, options={"curriculum_level": level})
    state, seen, closest = None, False, None
    while True:
        bearing, elevation = target_direction_deg(info)
        seen = seen or (abs(bearing) <= half_fov[0] and abs(elevation) <= half_fov[1])
        if closest is None or info["distance"] < closest["distance"]:
            closest = dict(info, bearing=bearing, elevation=elevation)
        if info["termination"] != "none":
            return info, seen, closest
        if policy is None:
            action = env.scripted_action()
        else:
            action, state = policy.act(obs, state)
        if info["distance"] <= near:
            actions_near[vertical_place(elevation, half_fov)][action] += 1
        obs, _, terminated, truncated, info = env.step(action)
        if (terminated or truncated) and info["termination"] == "none":
            raise SystemExit("failure_modes: an episode ended without a termination reason")


def mode(final, seen, closest, near, half_fov):
    if final["termination"] == "intercepted":
        return "intercepted"
    if not seen:
        return "never in view"
    if closest["distance"] > near:
        return "never near"
    if abs(closest["elevation"]) > half_fov[1]:
        return "near, above/below"
    if abs(closest["bearing"]) > half_fov[0]:
        return "near, beside"
    return "near, in view"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("checkpoint", type=Path, help="a run directory, its best/ or checkpoints/, or one checkpoint")
    parser.add_argument("--level", type=int, required=True, help="curriculum level of the episodes")
    parser.add_argument("--episodes", type=int, default=50)
    parser.add_argument("--seed", type=int, default=1000000, help="first episode seed (trackgym eval's)")
    parser.add_argument("--max-steps", type=int, help="episode step limit (default: the run's env.max_steps)")
    parser.add_argument("--near", type=float, default=5.0, help="metres that count as near the target")
    parser.add_argument("--task", type=Path, help="play the task (env) of this run config instead of the run's own")
    parser.add_argument("--scripted", action="store_true", help="play the scripted pursuit instead")
    parser.add_argument("--episodes-table", action="store_true", help="also print one row per episode")
    parser.add_argument("--actions", action="store_true",
                        help="also print the actions taken near the target, by where the target is")
    args = parser.parse_args()
    config = run_config(args.checkpoint.resolve())
    task = args.task or config
    half_fov = camera_half_fov_deg(task)
    overrides = {"env.max_steps": args.max_steps} if args.max_steps else None
    env = trackgym.DroneEnv(config=str(task), overrides=overrides)
    policy = None if args.scripted else trackgym.Policy.load(str(args.checkpoint), config=str(config))

    groups = defaultdict(list)
    rows = []
    actions_near = defaultdict(lambda: [0] * len(trackgym.ACTION_NAMES))
    for episode in range(args.episodes):
        final, seen, closest = play(env, policy, args.seed + episode, args.level, half_fov, args.near, actions_near)
        group = mode(final, seen, closest, args.near, half_fov)
        groups[group].append((final, closest))
        rows.append((args.seed + episode, group, final, closest))

    who = "scripted pursuit" if policy is None else f"{policy.checkpoint} (update {policy.updates})"
    print(f"{who}: {args.episodes} greedy episodes at level {args.level} from seed {args.seed}; "
          f"field of view ±{half_fov[0]:.0f}° × ±{half_fov[1]:.1f}°, near = {args.near:g} m")
    print("| how it went | episodes | % | mean steps | closest, m | altitude gap there, m |")
    print("| --- | --- | --- | --- | --- | --- |")
    order = ["intercepted", "never in view", "never near", "near, above/below", "near, beside", "near, in view"]
    for group in order:
        episodes = groups.get(group, [])
        if not episodes:
            continue
        n = len(episodes)
        steps = sum(f["step"] for f, _ in episodes) / n
        closest = sum(c["distance"] for _, c in episodes) / n
        gap = sum(abs(c["altitude_gap"]) for _, c in episodes) / n
        print(f"| {group} | {n} | {100 * n / args.episodes:.0f} | {steps:.0f} | {closest:.1f} | {gap:.1f} |")
    if args.actions:
        print(f"\nactions within {args.near:g} m of the target (% of the steps there)")
        print("| target | steps | " + " | ".join(trackgym.ACTION_NAMES) + " |")
        print("| --- | --- |" + " --- |" * len(trackgym.ACTION_NAMES))
        for place in ["above the frame", "in the frame's rows", "below the frame"]:
            counts = actions_near.get(place)
            if not counts:
                continue
            total = sum(counts)
            print(f"| {place} | {total} | " + " | ".join(f"{100 * c / total:.0f}" for c in counts) + " |")
    if args.episodes_table:
        print("\n| seed | how it went | ended by | steps | closest, m | bearing there | elevation there |")
        print("| --- | --- | --- | --- | --- | --- | --- |")
        for seed, group, final, c in rows:
            print(f"| {seed} | {group} | {final['termination']} | {final['step']} | {c['distance']:.1f} | "
                  f"{c['bearing']:.0f}° | {c['elevation']:.0f}° |")


if __name__ == "__main__":
    main()
