#!/usr/bin/env bash
# Cluster throughput with 1, 2 and 4 actors: total env steps/s, updates/s,
# trained steps/s and the learner's data-wait fraction (from each run's
# metrics.jsonl, after a warm-up), and the weights broadcast latency seen by
# the actors. Each run is a real `trackgym train` on its own DDS domain.
#   bench/cluster_scaling.sh [CONFIG] [SECONDS] [ACTOR_COUNTS...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TRACKGYM_BUILD_DIR:-$root/build}"
config="${1:-$root/configs/basic.yaml}"
seconds="${2:-120}"
shift 2 || true
counts=("$@")
[[ ${#counts[@]} -gt 0 ]] || counts=(1 2 4)
out="$(mktemp -d)"
printf "%-7s %12s %10s %16s %10s %14s\n" actors env_steps/s updates/s trained_steps/s data_wait weights_ms_max
for n in "${counts[@]}"; do
  run="$out/actors-$n"
  "$build/launcher/trackgym" train --config "$config" --actors "$n" --duration "${seconds}s" \
    --run-dir "$run" --set transport.domain_id=$((20 + n)) > "$run.out" 2>&1
  python3 - "$run" "$seconds" "$n" <<'PY'
import json, re, sys
run, seconds, n = sys.argv[1], float(sys.argv[2]), int(sys.argv[3])
rows = [json.loads(l) for l in open(run + "/metrics.jsonl")]
warm = [r for r in rows if r["time_s"] > min(30.0, seconds / 3)]
mean = lambda k: sum(r[k] for r in warm) / max(len(warm), 1)
summary = open(run + ".out").read()
steps = float(re.search(r"\(([\d.]+) steps/s\)", summary).group(1))
lat = [float(m) for m in re.findall(r"weights_latency_ms_max ([\d.]+)", summary)]
print(f"{n:<7d} {steps:12.1f} {mean('updates_per_s'):10.2f} {mean('trained_steps_per_s'):16.0f} "
      f"{100 * mean('data_wait_fraction'):9.1f}% {lat[-1] if lat else float('nan'):14.1f}")
PY
done
rm -rf "$out"
