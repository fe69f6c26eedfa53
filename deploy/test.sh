#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds, runs ctest.
# Extra arguments go to ctest (e.g. -R dds. to run only the DDS tests).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TRACKGYM_BUILD_DIR:-$root/build}"

bash "$root/deploy/build.sh"
cd "$build"
ctest --output-on-failure -j "${TRACKGYM_TEST_JOBS:-2}" --timeout 600 "$@"
