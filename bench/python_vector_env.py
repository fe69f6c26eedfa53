#!/usr/bin/python3
"""Env steps/s from Python: trackgym.VectorEnv(n) (C++ threads, GIL released)
against n trackgym.DroneEnv stepped one after another from Python.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_vector_env.py --config configs/basic.yaml --steps 2000
"""

import argparse
import time

import numpy as np

import trackgym


def single_envs(n, config, steps):
    envs = [trackgym.DroneEnv(config) for _ in range(n)]
    for i, env in enumerate(envs):
        env.reset(seed=i)
    rng = np.random.default_rng(0)
    start = time.perf_counter()
    for _ in range(steps // n):
        for i, env in enumerate(envs):
            _, _, terminated, truncated, _ = env.step(int(rng.integers(6)))
            if terminated or truncated:
                env.reset()
    return (steps // n) * n / (time.perf_counter() - start)


def vector_env(n, config, steps):
    envs = trackgym.VectorEnv(n, config)
    envs.reset(seed=0)
    rng = np.random.default_rng(0)
    start = time.perf_counter()
    for _ in range(steps // n):
        envs.step(rng.integers(6, size=n))
    return (steps // n) * n / (time.perf_counter() - start)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default="configs/basic.yaml")
    parser.add_argument("--steps", type=int, default=2000, help="env steps per measurement")
    parser.add_argument("--envs", type=int, nargs="+", default=[1, 2, 4])
    args = parser.parse_args()
    print("| n | n DroneEnv from Python (steps/s) | VectorEnv(n) (steps/s) | ratio |")
    print("|---|---|---|---|")
    for n in args.envs:
        single = single_envs(n, args.config, args.steps)
        vector = vector_env(n, args.config, args.steps)
        print(f"| {n} | {single:,.0f} | {vector:,.0f} | {vector / single:.2f} |", flush=True)


if __name__ == "__main__":
    main()
