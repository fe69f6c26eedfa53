#!/usr/bin/env bash
# Chaos run: `trackgym train` for DURATION of wall-clock time while a random
# process of the run is SIGKILLed every 1-3 minutes: the learner, the replay
# server, an actor, or the launcher itself (then the run is continued with
# `trackgym train --resume`, as a user would after a closed terminal).
# Writes DIR/chaos.md and DIR/kills.csv: every kill, what the run lost by it
# (learner updates, replay items), how long until it trained again, and the
# success rate of the episodes before and after.
#
# Not resumable (it measures one uninterrupted stretch of faults); the
# figures it reports count updates, items and episodes, so another load on
# the machine slows the run but does not bias them.
#   bench/chaos.sh DIR [DURATION_MIN] [CONFIG] [SEED] [TRAIN_ARGS...]
#   bench/chaos.sh runs/chaos 30 configs/basic.yaml 1 --set transport.shared_memory=true
#   bench/chaos.sh --report DIR    (the report of a finished run again)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TRACKGYM_BUILD_DIR:-$root/build}"
report_only=false
if [[ "${1:-}" == --report ]]; then report_only=true; shift; fi
dir="$(realpath -m "${1:?usage: bench/chaos.sh [--report] DIR [DURATION_MIN] [CONFIG] [SEED] [TRAIN_ARGS...]}")"
minutes="${2:-30}"
config="${3:-$root/configs/basic.yaml}"
seed="${4:-1}"
shift 4 || shift $#
train_args=("$@")
# TRACKGYM: a copy of the binaries (trackgym and its tools side by side), so
# that a rebuild does not replace them under the run (and gdb can read them).
trackgym="${TRACKGYM:-$build/launcher/trackgym}"
run="$dir/run"
if ! $report_only; then
rm -rf "$dir"
mkdir -p "$dir"
RANDOM="$seed"
kills="$dir/kills.csv"
echo "time_s,unix_time,target,pid,learner_updates_before,replay_items_before,episodes_before,s_to_next_update" > "$kills"

start=$(date +%s)
end=$((start + minutes * 60))
now() { echo $(($(date +%s) - start)); }
launcher=""

# Starts (or, after the launcher was killed, resumes) the run for the time left.
launch() {
  local left=$((end - $(date +%s)))
  ((left > 10)) || return 1
  if [[ -d "$run" ]]; then
    "$trackgym" train --resume "$run" --duration "${left}s" >> "$dir/train.out" 2>&1 &
  else
    "$trackgym" train --config "$config" --seed "$seed" --run-dir "$run" --duration "${left}s" "${train_args[@]}" \
      > "$dir/train.out" 2>&1 &
  fi
  launcher=$!
  echo "$(now) s: launcher $launcher"
}

pid_of() { awk -v name="$1" '$1 == name { print $2 }' "$run/processes" 2>/dev/null; }

# The newest learner status line's update count and table size.
learner_state() {
  if [[ -s "$run/metrics.jsonl" ]]; then
    tail -n 1 "$run/metrics.jsonl" | python3 -c \
      'import json,sys; m=json.loads(sys.stdin.read()); print(int(m["updates"]), int(m["table_size"]))'
  else
    echo "0 0"
  fi
}

launch
trap 'kill -INT "$launcher" 2>/dev/null; wait "$launcher"; exit 130' INT TERM
while :; do
  pause=$((60 + RANDOM % 121))
  (($(date +%s) + pause < end - 30)) || break
  sleep "$pause"
  if ! kill -0 "$launcher" 2>/dev/null; then
    echo "$(now) s: the launcher ended by itself; see $dir/train.out" >&2
    break
  fi
  targets=(learner replay "actor-$((RANDOM % 2))" launcher)
  target="${targets[RANDOM % ${#targets[@]}]}"
  if [[ "$target" == launcher ]]; then pid="$launcher"; else pid="$(pid_of "$target")"; fi
  [[ -n "$pid" ]] || continue
  read -r updates items < <(learner_state)
  episodes=$(($(wc -l < "$run/episodes.csv") - 1))
  killed_at=$(now)
  killed_unix=$(date +%s)
  kill -KILL "$pid" 2>/dev/null || continue
  echo "$killed_at s: killed $target ($pid) at update $updates, $items replay items, $episodes episodes"
  if [[ "$target" == launcher ]]; then
    wait "$launcher" 2>/dev/null || true
    # Its children stop in order on their own (parent-death signal); the
    # run's LOCK is free once the last has gone.
    until flock -n "$run/LOCK" true; do sleep 1; done
    launch || break
  fi
  # How long until the learner is 20 updates past the one it had (a few
  # batches already in flight do not count as training again).
  recovered=""
  for _ in $(seq 300); do
    read -r now_updates _ < <(learner_state)
    if ((now_updates > updates + 20)); then recovered=$(($(now) - killed_at)); break; fi
    sleep 1
  done
  echo "$killed_at,$killed_unix,$target,$pid,$updates,$items,$episodes,$recovered" >> "$kills"
done
wait "$launcher" || echo "the last launcher exited with $?" >&2
fi

python3 - "$dir" "$run" "$minutes" <<'PY'
import csv, datetime, json, re, sys
d, run, minutes = sys.argv[1], sys.argv[2], sys.argv[3]
kills = list(csv.DictReader(open(f"{d}/kills.csv")))
learner_log = open(f"{run}/logs/learner.log", errors="replace").read()
replay_log = open(f"{run}/logs/replay.log", errors="replace").read()
stamp = r"^(\d{4}-\d\d-\d\d \d\d:\d\d:\d\d)\.\d+ "
def timed(pattern, text):
    # (unix time, value) of every matching log line (log times are UTC here).
    return [(datetime.datetime.strptime(m.group(1), "%Y-%m-%d %H:%M:%S").replace(
        tzinfo=datetime.timezone.utc).timestamp(), int(m.group(2)))
        for m in re.finditer(stamp + pattern, text, re.M)]
# The update a learner resumed at, the items a replay server came back with.
resumes = timed(r".*resumed from \S+ \(update (\d+)", learner_log)
restores = timed(r".*replayed \d+ sequences .*?; (\d+) items", replay_log)
def first_after(events, t):
    return next((v for when, v in events if when >= t - 1), None)
metrics = [json.loads(l) for l in open(f"{run}/metrics.jsonl") if l.strip()]
success = [e["success"] in ("1", "true") for e in csv.DictReader(open(f"{run}/episodes.csv"))]

def rate(xs):
    return f"{100 * sum(xs) / len(xs):.0f}" if xs else "-"

rows, lost_updates, lost_items = [], [], []
for k in kills:
    target, before_u, before_items = k["target"], int(k["learner_updates_before"]), int(k["replay_items_before"])
    t = float(k["unix_time"])
    lost = []
    if target in ("learner", "launcher") and (u := first_after(resumes, t)) is not None:
        lost_updates.append(max(0, before_u - u))
        lost.append(f"{lost_updates[-1]} updates")
    if target in ("replay", "launcher") and (i := first_after(restores, t)) is not None:
        lost_items.append(max(0, before_items - i))
        lost.append(f"{lost_items[-1]} items")
    n = int(k["episodes_before"])
    rows.append(f"| {float(k['time_s']) / 60:.1f} | {target} | {before_u} | {before_items} | "
                f"{', '.join(lost) or '-'} | {k['s_to_next_update'] or 'none in 300 s'} | "
                f"{rate(success[max(0, n - 100):n])} | {rate(success[n:n + 100])} |")
summary = open(f"{d}/train.out", errors="replace").read().strip().splitlines()
final = metrics[-1] if metrics else {}
out = [f"# Chaos run: {minutes} minutes, {len(kills)} SIGKILLs", "",
       "| min | killed | learner updates | replay items | lost (by the restart's own log) | "
       "s until 20 updates past them | success % of the 100 episodes before | after |",
       "| --- | --- | --- | --- | --- | --- | --- | --- |", *rows, "",
       "Updates and items are the learner's newest status line before the kill (it lags by up to one status "
       "period, so losses are lower bounds); a killed launcher's children stop in order, then "
       "`trackgym train --resume` continues.", "",
       f"Updates lost per learner or launcher kill: {lost_updates}; replay items lost per replay or launcher "
       f"kill: {lost_items}.",
       f"At the end: {final.get('updates', 0)} updates, {len(success)} episodes, success "
       f"{100 * final.get('success_rate', 0):.0f}% (last 100 episodes), curriculum level "
       f"{final.get('curriculum_level', 0)}.", "",
       "The last launcher's last lines:", "", "```", *summary[-6:], "```"]
open(f"{d}/chaos.md", "w").write("\n".join(out) + "\n")
print("\n".join(out))
PY
