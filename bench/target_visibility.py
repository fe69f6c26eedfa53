#!/usr/bin/env python3
# How often the target shows in the first frame, by distance band and samples
# per pixel (camera.supersampling): docs/simulator.md, "Can the camera see the
# target?". Dead ahead, 100 episodes per cell, seen from 60 m up so that
# nothing but the target is nearer than max_depth.
#   PYTHONPATH=build/python python3 bench/target_visibility.py 1 2 4 6 8
import sys

import numpy as np
import trackgym

BANDS = [(6, 10), (10, 15), (15, 20), (20, 25), (25, 30)]
EPISODES = 100


def shown_percent(supersampling, low, high):
    env = trackgym.DroneEnv(config="configs/basic.yaml", overrides={
        "env.curriculum.min_distance": low, "env.curriculum.max_distance": high,
        "env.curriculum.bearing_deg": 0, "env.camera.supersampling": supersampling,
        "env.start_altitude": 60, "env.geofence.max_altitude": 100})
    shown = 0
    for seed in range(EPISODES):
        obs, _ = env.reset(seed=seed)
        shown += int((np.asarray(obs["depth"]) < 99).any())
    env.close()
    return 100 * shown // EPISODES


print("| samples per pixel | " + " | ".join(f"{lo}–{hi} m" for lo, hi in BANDS) + " |")
for ss in [int(a) for a in sys.argv[1:]] or [1, 4]:
    print(f"| {ss}×{ss} | " + " | ".join(f"{shown_percent(ss, lo, hi)}%" for lo, hi in BANDS) + " |")
