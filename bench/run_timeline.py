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
    replay.table.samples_per_insert when the actors are the slower side;
  - each periodic replay checkpoint (logs/replay.log): when it ended, its
    items and duration, and the learner's updates/s while it was written
    against the minute around it, i.e. the updates it cost.

  bench/run_timeline.py runs/seed-study/seed-1 [--interval 2.5]
"""
import argparse
import bisect
import csv
import json
import re
import sys
from datetime import datetime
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

LOG_TIME = re.compile(r"^(\d{4}-\d\d-\d\d \d\d:\d\d:\d\d\.\d+) ")
REPLAY_CHECKPOINT = re.compile(r"replay checkpoint \S+ \((\d+) items(?:, ([\d.]+) s)?\)")
LEARNER_CHECKPOINT = re.compile(r"learner checkpoint \S+/checkpoint-(\d+)$")


def log_seconds(line):
    return datetime.strptime(LOG_TIME.match(line).group(1), "%Y-%m-%d %H:%M:%S.%f").timestamp()


def print_replay_checkpoints(run, assumed_s=25.0):
    """Updates lost to each replay checkpoint. The learner's metrics count
    run seconds and the logs wall-clock time; the learner's first checkpoint,
    logged right after its update, ties the two. Checkpoints logged without
    their duration (before it was logged) are assumed to take `assumed_s`."""
    replay_log, learner_log = run / "logs" / "replay.log", run / "logs" / "learner.log"
    if not replay_log.is_file() or not learner_log.is_file():
        return
    times, updates = [], []
    with open(run / "metrics.jsonl") as f:
        for line in f:
            m = json.loads(line)
            times.append(m["time_s"])
            updates.append(m["updates"])
    offset = None
    for line in learner_log.read_text().splitlines():
        found = LEARNER_CHECKPOINT.search(line)
        # Metrics rows come every second, so one may skip the update itself.
        if found and int(found.group(1)) <= updates[-1]:
            offset = log_seconds(line) - times[bisect.bisect_left(updates, int(found.group(1)))]
            break
    if offset is None:
        return

    def updates_at(t):
        i = min(max(bisect.bisect_left(times, t), 0), len(times) - 1)
        return updates[i]

    def rate(start, end):
        return (updates_at(end) - updates_at(start)) / (end - start)

    print("\nreplay checkpoints: run minute it ended, items, seconds, learner updates/s during it"
          " and in the minute around it, updates lost")
    total_lost = 0.0
    for line in replay_log.read_text().splitlines():
        found = REPLAY_CHECKPOINT.search(line)
        if not found:
            continue
        end = log_seconds(line) - offset
        took = float(found.group(2)) if found.group(2) else None
        start = end - (took if took is not None else assumed_s) - 5
        if start < 60 or end + 65 > times[-1]:
            continue  # too close to the run's start or end to compare
        during = rate(start, end + 5)
        around = (rate(start - 60, start - 30) + rate(end + 35, end + 65)) / 2
        lost = (around - during) * (end + 5 - start)
        total_lost += lost
        took_text = f"{took:7.1f}" if took is not None else f"{'?':>7}"
        print(f"{end / 60:6.1f} {int(found.group(1)):7d} {took_text} {during:8.2f} {around:8.2f} {lost:8.0f}")
    print(f"updates lost to replay checkpoints: {total_lost:.0f} of {updates[-1]}"
          f" ({100 * total_lost / max(updates[-1], 1):.1f}%)")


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
    print_replay_checkpoints(run)


if __name__ == "__main__":
    main()
