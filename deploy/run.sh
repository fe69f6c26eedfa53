#!/usr/bin/env bash
# The main job on this machine: installs what is missing, builds, runs.
#
# Until the training cluster (`trackgym train`) lands, the most useful thing
# that exists is the transport benchmark: experience-sized messages from two
# writer processes to one reader over Fast DDS, as actors will feed the
# replay server. Arguments go to it (see --help).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TRACKGYM_BUILD_DIR:-$root/build}"

bash "$root/deploy/build.sh"
exec "$build/bench/dds_throughput" "$@"
