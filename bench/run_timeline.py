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
    the online network got worse, not only the averaged policy.

  bench/run_timeline.py runs/seed-study/seed-1 [--interval 2.5]
"""
import argparse
import csv
import json
import sys
from pathlib import Path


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


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir", type=Path)
    parser.add_argument("--interval", type=float, default=2.5, help="minutes between learner rows")
    args = parser.parse_args()
    run = args.run_dir
    for name in ("metrics.jsonl", "evaluations.csv", "episodes.csv"):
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


if __name__ == "__main__":
    main()
