#!/usr/bin/env bash
# Seed study: `trackgym train --seed S` for each seed, one after another, then
# 100 greedy episodes of each run's best and final checkpoints. Writes
# DIR/seed_study.md: per seed the best and final success, the minutes to the
# first evaluation >= 60 %, the largest jump between successive evaluations
# in the second half of the run, updates/s and env steps/s; the median and
# spread of the minutes; and every seed's curve of greedy evaluations.
#
# The report covers every finished seed in DIR. Resumable: a seed whose run
# and evaluations finished is skipped; an interrupted one starts again from
# scratch (a run against the clock cannot be continued fairly). Needs a
# quiet machine: it measures against the clock.
# Leading `--set KEY=VALUE` options go to every `trackgym train` (an A/B of a
# setting on the same seeds); they are recorded in DIR/overrides.txt, and a
# DIR already studied with other overrides is refused.
#   bench/seed_study.sh [--set KEY=VALUE]... DIR [CONFIG] [DURATION] [SEEDS...]
#   bench/seed_study.sh runs/seed-study configs/basic.yaml 60m 1 2 3 4 5
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TRACKGYM_BUILD_DIR:-$root/build}"
sets=()
while [[ "${1:-}" == --set ]]; do
  sets+=(--set "${2:?--set needs KEY=VALUE}")
  shift 2
done
dir="${1:?usage: bench/seed_study.sh [--set KEY=VALUE]... DIR [CONFIG] [DURATION] [SEEDS...]}"
config="${2:-$root/configs/basic.yaml}"
duration="${3:-60m}"
shift 3 || shift $#
seeds=("$@")
[[ ${#seeds[@]} -gt 0 ]] || seeds=(1 2 3 4 5)
mkdir -p "$dir"
overrides="$(printf '%s\n' "${sets[@]:+${sets[@]}}" | grep -v '^--set$' || true)"
if [[ -e "$dir/overrides.txt" && "$(cat "$dir/overrides.txt")" != "$overrides" ]]; then
  echo "seed_study: $dir was studied with other overrides:" >&2
  cat "$dir/overrides.txt" >&2
  exit 2
fi
printf '%s' "$overrides" > "$dir/overrides.txt"
for s in "${seeds[@]}"; do
  run="$dir/seed-$s"
  if [[ -s "$run/final_eval.txt" && -s "$run/best_eval.txt" ]]; then
    echo "seed $s: done"
    continue
  fi
  rm -rf "$run"
  echo "seed $s: training for $duration ($(date -u +%H:%M) UTC)"
  "$build/launcher/trackgym" train --config "$config" --seed "$s" --duration "$duration" --run-dir "$run" \
    "${sets[@]:+${sets[@]}}" > "$dir/seed-$s.out" 2>&1
  # Seeds may be run on different machines (sessions): say which CPU ran this one.
  sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1 > "$run/cpu.txt"
  "$build/launcher/trackgym" eval --checkpoint "$run/best" --episodes 100 > "$run/best_eval.txt.tmp"
  mv "$run/best_eval.txt.tmp" "$run/best_eval.txt"
  "$build/launcher/trackgym" eval --checkpoint "$run" --episodes 100 > "$run/final_eval.txt.tmp"
  mv "$run/final_eval.txt.tmp" "$run/final_eval.txt"
done
python3 - "$dir" <<'PY'
import csv, glob, os, re, statistics, sys
d = sys.argv[1]
# Every finished seed in DIR, not only this invocation's: an A/B spread over sessions keeps all its rows.
seeds = sorted((r[len(f"{d}/seed-"):] for r in glob.glob(f"{d}/seed-*")
                if os.path.isdir(r) and os.path.exists(f"{r}/final_eval.txt")), key=int)
def success(path):
    m = re.search(r"^\| \w+ \| ([\d.]+) \| ([\d\-]+) \| ([\-\d.]+) \|", open(path).read(), re.M)
    return float(m.group(1)), m.group(2), float(m.group(3))
rows, curves, firsts = [], {}, []
for s in seeds:
    run = f"{d}/seed-{s}"
    evals = list(csv.DictReader(open(f"{run}/evaluations.csv")))
    t = [float(e["time_s"]) / 60 for e in evals]
    p = [100 * float(e["success_rate"]) for e in evals]
    curves[s] = list(zip(t, p))
    first = next((ti for ti, pi in zip(t, p) if pi >= 60), None)
    if first is not None: firsts.append(first)
    half = [pi for ti, pi in zip(t, p) if ti >= t[-1] / 2]
    jump = max((abs(a - b) for a, b in zip(half, half[1:])), default=0)
    summary = open(f"{d}/seed-{s}.out").read()
    rate = re.search(r"env steps \(([\d.]+) steps/s\), [\d.]+ updates \(([\d.]+)/s\)", summary)
    best, final = success(f"{run}/best_eval.txt"), success(f"{run}/final_eval.txt")
    passes = re.search(r"network passes in (\w+)", open(f"{run}/logs/learner.log").read())
    machine = f"{open(f'{run}/cpu.txt').read().strip()}, {passes.group(1) if passes else '?'}"
    rows.append((s, best, final, first, jump, rate.group(2), rate.group(1), machine))
overrides = open(f"{d}/overrides.txt").read().split()
out = [f"Overrides: {', '.join('`' + o + '`' for o in overrides) if overrides else 'none (the config as it is)'}\n",
       "| seed | best: succ %, steps, reward | final: succ %, steps, reward | first eval >= 60 % (min) | "
       "largest jump, 2nd half (points) | updates/s | env steps/s | CPU, network passes |",
       "| --- | --- | --- | --- | --- | --- | --- | --- |"]
for s, b, f, first, jump, ups, sps, machine in rows:
    out.append(f"| {s} | {b[0]:.0f}, {b[1]}, {b[2]:.1f} | {f[0]:.0f}, {f[1]}, {f[2]:.1f} | "
               f"{'-' if first is None else f'{first:.0f}'} | {jump:.0f} | {ups} | {sps} | {machine} |")
if firsts:
    out.append(f"\nMinutes to the first evaluation >= 60 %: median {statistics.median(firsts):.0f}, "
               f"range {min(firsts):.0f}–{max(firsts):.0f} ({len(firsts)} of {len(seeds)} seeds got there).")
out.append(f"\nSeeds with best >= 90 %: {sum(r[1][0] >= 90 for r in rows)} of {len(rows)}; "
           f"final >= 80 %: {sum(r[2][0] >= 80 for r in rows)} of {len(rows)}.")
out.append("\nGreedy evaluations while training (50 episodes each, success %):\n")
n = max(len(c) for c in curves.values())
out.append("| minute | " + " | ".join(f"seed {s}" for s in seeds) + " |")
out.append("| --- |" + " --- |" * len(seeds))
for i in range(n):
    minute = next(c[i][0] for c in curves.values() if i < len(c))
    out.append(f"| {minute:.0f} | " + " | ".join(f"{curves[s][i][1]:.0f}" if i < len(curves[s]) else "" for s in seeds) + " |")
text = "\n".join(out) + "\n"
open(f"{d}/seed_study.md", "w").write(text)
print(text)
PY
