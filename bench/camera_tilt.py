#!/usr/bin/env python3
"""How far the camera's view tilts as the drone flies, for each camera mount.

Flies a fixed sequence of actions from a hover (the target 40-50 m away,
out of the way) and prints, after every step, the view's tilt (+ = nose
down) that the horizon's row in the depth frame implies, once with the camera
fixed to the airframe (env.camera.mount body) and once on a gimbal. A
target's row in the frame tells whether it is above or below the drone only
as far as this tilt is small against the frame's vertical field of view.

Usage: PYTHONPATH=build/python python3 bench/camera_tilt.py [--config configs/basic.yaml]
"""
import argparse
import math

import numpy as np

import trackgym

SEQUENCE = ["forward"] * 4 + ["yaw_left"] * 2 + ["forward"] * 2 + ["backward"] * 3 + ["up"] * 2 + ["down"] * 2


def horizon_row(depth, max_depth):
    """The row where the sky ends: the median over the columns."""
    sky = depth >= 0.999 * max_depth
    rows = [int(np.argmin(col)) if not col.all() else len(col) for col in sky.T]
    return float(np.median(rows))


def fly(config, mount, horizontal_fov_deg):
    env = trackgym.DroneEnv(config, {"env.curriculum.min_distance": 40, "env.curriculum.max_distance": 50,
                                     "env.camera.mount": mount})
    obs, _ = env.reset(7)
    height, width = obs["depth"].shape
    max_depth = float(obs["depth"].max())
    vfov_deg = 2 * math.degrees(math.atan(math.tan(math.radians(horizontal_fov_deg / 2)) * height / width))
    level = horizon_row(obs["depth"], max_depth)
    tilts = []
    for action in SEQUENCE:
        obs, _, _, _, _ = env.step(trackgym.ACTION_NAMES.index(action))
        tilts.append((level - horizon_row(obs["depth"], max_depth)) * vfov_deg / height)
    return vfov_deg, height, tilts


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default="configs/basic.yaml")
    parser.add_argument("--horizontal-fov", type=float, default=90.0, help="the config's env.camera.horizontal_fov_deg")
    args = parser.parse_args()
    results = {mount: fly(args.config, mount, args.horizontal_fov) for mount in ("body", "gimbal")}
    vfov_deg, height, _ = results["body"]
    print(f"{args.config}: vertical field of view ±{vfov_deg / 2:.1f}°; the view's tilt after each step in"
          f" degrees (+ = nose down; one row is {vfov_deg / height:.2f}°)")
    print("| step | action | body | gimbal |")
    print("| --- | --- | --- | --- |")
    for i, action in enumerate(SEQUENCE):
        print(f"| {i + 1} | {action} | {results['body'][2][i]:+.1f} | {results['gimbal'][2][i]:+.1f} |")
    for mount, (_, _, tilts) in results.items():
        print(f"{mount}: largest tilt {max(abs(t) for t in tilts):.1f}°, mean |tilt| "
              f"{sum(abs(t) for t in tilts) / len(tilts):.1f}°")


if __name__ == "__main__":
    main()
