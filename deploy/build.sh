#!/usr/bin/env bash
# Installs missing Debian packages (deploy/install-deps.sh) and builds
# TrackGym into build/ (override with TRACKGYM_BUILD_DIR). Idempotent.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TRACKGYM_BUILD_DIR:-$root/build}"

bash "$root/deploy/install-deps.sh"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DTRACKGYM_BUILD_TESTS=ON -DTRACKGYM_BUILD_BENCHMARKS=ON
# Two parallel jobs: LibTorch translation units take ~1.2 GB each to compile.
cmake --build "$build" -j "${TRACKGYM_BUILD_JOBS:-2}"
