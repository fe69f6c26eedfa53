#!/usr/bin/env bash
# Fuzzing: builds the libFuzzer targets of fuzz/ with clang (coverage, ASan,
# UBSan) in build-fuzz/, refreshes the seed corpus, then runs each target
# for SECONDS (default 60) on a copy of fuzz/corpus/<target>, and prints per
# target the executions, the coverage reached and any crash (its input is
# kept in build-fuzz/artifacts/ to reproduce: build-fuzz/fuzz/<target> FILE).
# Exit status 1 when any target crashed.
#   bench/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TRACKGYM_FUZZ_BUILD_DIR:-$root/build-fuzz}"
seconds="${1:-60}"
shift || true
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(fuzz_messages fuzz_config fuzz_experience_log fuzz_replay_checkpoint)

command -v clang++ >/dev/null || { echo "fuzz: clang++ missing: run deploy/install-deps.sh" >&2; exit 2; }
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DTRACKGYM_FUZZ=ON >/dev/null
ninja -C "$build" fuzz_seed_corpus "${targets[@]}"
"$build/fuzz/fuzz_seed_corpus" "$root/fuzz/corpus"

mkdir -p "$build/artifacts"
crashed=0
printf '%-24s %12s %10s %8s %s\n' target executions exec/s coverage result
for t in "${targets[@]}"; do
  work="$(mktemp -d)"
  log="$build/artifacts/$t.log"
  status=0
  # New inputs go to the scratch copy (first directory); the seeds stay as they are.
  "$build/fuzz/$t" -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix="$build/artifacts/$t-" \
    -rss_limit_mb=2048 "$work" "$root/fuzz/corpus/$t" >"$log" 2>&1 || status=$?
  runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  rate="$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)"
  cov="$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)"
  if [[ $status -eq 0 ]]; then result=ok; else result="CRASH (see $log)"; crashed=1; fi
  printf '%-24s %12s %10s %8s %s\n' "$t" "${runs:-?}" "${rate:-?}" "${cov:-?}" "$result"
  rm -rf "$work"
done
exit $crashed
