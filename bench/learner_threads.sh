#!/usr/bin/env bash
# What the learner's intra-op threads (learner.threads) give a whole cluster
# on this machine: one `trackgym train` with 2 threads, one with 1, and two
# at once with 1 each (two runs of an experiment side by side). Prints each
# cluster's updates/s and episodes/s after a warm-up (from its
# metrics.jsonl), and for the pair their sum. The learner is this machine's
# bottleneck and the replay rate limiter ties the actors to it, so updates/s
# is the pace of learning per wall-clock second.
#   bench/learner_threads.sh CONFIG [SECONDS] [trackgym train options...]
# e.g. a complex stage from transferred weights:
#   bench/learner_threads.sh runs/E/runs/M/seed-1/complex.yaml 480
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TRACKGYM_BUILD_DIR:-$root/build}"
config="$1"
seconds="${2:-480}"
shift 2 || true
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

train() {  # run-name threads [options...]
  local name="$1" threads="$2"
  shift 2
  "$build/launcher/trackgym" train --config "$config" --duration "${seconds}s" --run-dir "$out/$name" \
    --set learner.threads="$threads" "$@" > "$out/$name.out" 2>&1
}
summary() {  # label run-names...
  python3 - "$seconds" "$@" <<'PY'
import json, sys
seconds, label, runs = float(sys.argv[1]), sys.argv[2], sys.argv[3:]
warm = min(120.0, seconds / 3)
total_updates = total_episodes = 0.0
for run in runs:
    rows = [json.loads(l) for l in open(run + "/metrics.jsonl")]
    a = min((r for r in rows if r["time_s"] >= warm), key=lambda r: r["time_s"])
    b = max(rows, key=lambda r: r["time_s"])
    span = b["time_s"] - a["time_s"]
    total_updates += (b["updates"] - a["updates"]) / span
    total_episodes += (b["episodes"] - a["episodes"]) / span
    wait = sum(r["data_wait_fraction"] for r in rows if r["time_s"] >= warm) / sum(1 for r in rows if r["time_s"] >= warm)
    print(f"  {run.rsplit('/', 1)[1]}: {(b['updates'] - a['updates']) / span:.2f} updates/s, "
          f"{(b['episodes'] - a['episodes']) / span:.3f} episodes/s, data wait {100 * wait:.1f}% "
          f"(seconds {a['time_s']:.0f}-{b['time_s']:.0f})")
print(f"{label}: {total_updates:.2f} updates/s, {total_episodes:.3f} episodes/s")
PY
}

train threads-2 2 "$@"
summary "one cluster, learner.threads 2" "$out/threads-2"
train threads-1 1 "$@"
summary "one cluster, learner.threads 1" "$out/threads-1"
train pair-a 1 "$@" &
train pair-b 1 "$@" &
wait
summary "two clusters at once, learner.threads 1 each" "$out/pair-a" "$out/pair-b"
