#!/usr/bin/env python3
"""A training run's timeline, for reading why a run learned or unlearned.

Prints from a run directory (`trackgym train --run-dir DIR`):
  - the learner's metrics (metrics.jsonl) every INTERVAL minutes: updates,
    mean Q, loss, gradient norm, the actors' success rate, learning rate and
    replay-table size;
  - the greedy evaluations while training (evaluations.csv): minute, update,
    success % and how the failures ended;
  - each actor's success % per 10 minutes (episodes.csv): the actors act with
    the online weights at their own ε, so a falling near-greedy actor means
    the online network got worse, not only the averaged policy;
  - throughput per 5 minutes: updates/s, the learner's data wait, the actors'
    env steps/s, episode length, the sequences/s those episodes gave
    (config.yaml's sequence length and period) and the samples per inserted
    sequence, which the replay rate limiter holds at
    replay.table.samples_per_insert when the actors are the slower side.

  bench/run_timeline.py runs/seed-study/seed-1 [--interval 2.5]
"""
import argparse
import csv
import json
import sys
from pathlib import Path

import yaml


def learner_rows(run, interval_min):
    rows = []
    next_min = 0.0
    with open(run / "metrics.jsonl") as f:
        for line in f:
            m = json.loads(line)
            minute = m["time_s"] / 60
            if minute >= next_min:
                rows.append((next_min, m))
                next_min += interval_min
    return rows


def sequences_in_episode(steps, length, period):
    """The sequences an episode of `steps` steps gives (actor/sequence_builder.h):
    one every `period` steps once `length` steps are done, and one more ending at
    the episode's end unless the last regular one did."""
    if steps <= length:
        return 1
    regular = (steps - length) // period + 1
    return regular + (0 if (steps - length) % period == 0 else 1)


def print_throughput(run, block_s=300):
    config = yaml.safe_load((run / "config.yaml").read_text())
    length, period = config["actor"]["sequence_length"], config["actor"]["sequence_period"]
    batch = config["training"]["batch_size"]
    learner = {}
    with open(run / "metrics.jsonl") as f:
        for line in f:
            m = json.loads(line)
            learner.setdefault(int(m["time_s"] // block_s), []).append(m)
    actors = {}
    with open(run / "episodes.csv") as f:
        for e in csv.DictReader(f):
            block = actors.setdefault(int(float(e["time_s"]) // block_s), [0, 0, 0])
            steps = int(e["steps"])
            block[0] += 1
            block[1] += steps
            block[2] += sequences_in_episode(steps, length, period)
    print(f"\nthroughput per {block_s // 60} minutes (sequences of {length} steps every {period}, batch {batch})")
    print("minute  updates/s  data_wait_%  env_steps/s  episode_steps  sequences/s  samples/insert")
    previous_updates = 0
    last_block = max(learner)
    for block in sorted(learner):
        rows = learner[block]
        # The run's last block is cut where its metrics end.
        span_s = block_s if block < last_block else max(rows[-1]["time_s"] - block * block_s, 1.0)
        updates = rows[-1]["updates"]
        updates_per_s = (updates - previous_updates) / span_s
        previous_updates = updates
        wait = 100 * sum(r["data_wait_fraction"] for r in rows) / len(rows)
        episodes, steps, sequences = actors.get(block, [0, 0, 0])
        sequences_per_s = sequences / span_s
        episode_steps = f"{steps / episodes:13.1f}" if episodes else f"{'-':>13}"
        ratio = f"{updates_per_s * batch / sequences_per_s:14.2f}" if sequences else f"{'-':>14}"
        print(f"{block * block_s / 60:6.0f} {updates_per_s:10.2f} {wait:12.1f} {steps / span_s:12.1f}"
              f" {episode_steps} {sequences_per_s:12.1f} {ratio}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir", type=Path)
    parser.add_argument("--interval", type=float, default=2.5, help="minutes between learner rows")
    args = parser.parse_args()
    run = args.run_dir
    for name in ("metrics.jsonl", "evaluations.csv", "episodes.csv", "config.yaml"):
        if not (run / name).is_file():
            sys.exit(f"run_timeline: {run / name} does not exist (is {run} a run directory?)")

    print("minute  updates  mean_q    loss   grad  actor_succ  learning_rate  table")
    for minute, m in learner_rows(run, args.interval):
        print(f"{minute:6.1f} {m['updates']:8d} {m['mean_q']:7.2f} {m['loss']:7.4f} {m['grad_norm']:6.3f}"
              f" {m['success_rate']:11.2f} {m['learning_rate']:14.2e} {m['table_size']:6d}")

    print("\ngreedy evaluations: minute, update, success %, failures (collision/geofence/cutoff/time limit)")
    with open(run / "evaluations.csv") as f:
        for e in csv.DictReader(f):
            failures = "/".join(e[k] for k in ("collision", "geofence", "return_cutoff", "time_limit"))
            print(f"{float(e['time_s']) / 60:6.0f} {int(e['update']):8d} {100 * float(e['success_rate']):5.0f}   {failures}")

    per_actor = {}
    with open(run / "episodes.csv") as f:
        for e in csv.DictReader(f):
            bucket = int(float(e["time_s"]) // 600)
            per_actor.setdefault(int(e["actor"]), {}).setdefault(bucket, []).append(int(e["success"]))
    print("\nactor success % per 10 minutes")
    for actor, buckets in sorted(per_actor.items()):
        rates = [round(100 * sum(v) / len(v)) for _, v in sorted(buckets.items())]
        print(f"actor {actor}: " + " ".join(f"{r:3d}" for r in rates))

    print_throughput(run)


if __name__ == "__main__":
    main()
