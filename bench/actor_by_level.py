#!/usr/bin/env python3
"""Success of every actor at every curriculum level it played, per block of updates.

A curriculum run's greedy evaluations judge one level; this shows how each level
was learned (or lost) while the run trained, from the run's episodes.csv:

    bench/actor_by_level.py RUN_DIR [--block 1000] [--csv OUT.csv]

Blocks are by the weights version an episode was acted with (the learner's update
count when the actor last took weights). Prints a table per actor: one row per
block, one column per level, "success % (episodes)"; episodes over a held target
(actor.hovering_target_share) in columns of their own, "level N held".
"""
import argparse
import collections
import csv
import sys


def level_label(level):
    number, held = level
    return f"level {number} held" if held else f"level {number}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir")
    parser.add_argument("--block", type=int, default=1000, help="updates per row")
    parser.add_argument("--csv", help="also write updates_from,actor,level_played,target_held,episodes,successes,"
                        "success_pct")
    args = parser.parse_args()
    if args.block <= 0:
        sys.exit("--block must be positive")

    counts = collections.defaultdict(lambda: [0, 0])  # (block, actor, level label) -> [episodes, successes]
    path = f"{args.run_dir}/episodes.csv"
    try:
        f = open(path)
    except OSError as e:
        sys.exit(f"{path}: {e.strerror}")
    with f:
        for row in csv.DictReader(f):
            level = int(row["curriculum_level"])
            held = row.get("target_hovered") == "1"  # runs before the column have none held
            key = (int(row["weights_version"]) // args.block * args.block, int(row["actor"]), (level, held))
            counts[key][0] += 1
            counts[key][1] += int(row["success"])
    if not counts:
        sys.exit(f"{args.run_dir}/episodes.csv has no episodes")

    blocks = sorted({k[0] for k in counts})
    levels = sorted({k[2] for k in counts})
    for actor in sorted({k[1] for k in counts}):
        print(f"\nactor {actor}: success % (episodes) by level played\n")
        print("| updates | " + " | ".join(level_label(level) for level in levels) + " |")
        print("| --- |" + " --- |" * len(levels))
        for block in blocks:
            cells = []
            for level in levels:
                n, s = counts.get((block, actor, level), (0, 0))
                cells.append(f"{100 * s / n:.0f} ({n})" if n else "")
            print(f"| {block}–{block + args.block} | " + " | ".join(cells) + " |")

    if args.csv:
        with open(args.csv, "w", newline="") as f:
            out = csv.writer(f, lineterminator="\n")
            out.writerow(["updates_from", "actor", "level_played", "target_held", "episodes", "successes",
                          "success_pct"])
            for (block, actor, (level, held)), (n, s) in sorted(counts.items()):
                out.writerow([block, actor, level, int(held), n, s, round(100 * s / n)])


if __name__ == "__main__":
    main()
