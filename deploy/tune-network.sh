#!/usr/bin/env bash
# Lets the kernel grant the 4 MB UDP socket buffers TrackGym asks for
# (transport.udp_buffer_kb); large DDS samples across hosts need them.
# Persist with a file in /etc/sysctl.d if wanted.
set -euo pipefail
bytes="${1:-8388608}"
sysctl -w net.core.rmem_max="$bytes" net.core.wmem_max="$bytes"
