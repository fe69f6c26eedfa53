#!/usr/bin/env bash
# Installs every Debian package TrackGym needs to build, test and run.
# Idempotent: packages already present are skipped by apt-get. Run as root
# (or with sudo) on Debian 12.
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build pkg-config git
  # Fast DDS 2.9 and its code generator (fastddsgen needs a JRE and cpp)
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools default-jre-headless cpp
  # simulation and rendering
  libeigen3-dev libode-dev libosmesa6-dev libopencv-dev
  # learning (OpenBLAS so LibTorch does not fall back to the reference BLAS)
  libtorch-dev libopenblas0-openmp libopenblas-openmp-dev
  # config, CLI, logging, compression
  libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev libzstd-dev zlib1g-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  # multi-machine test (network namespaces)
  iproute2 procps
  # DDS Security identities (trackgym certs init, trackgym train --secure)
  openssl
  # the Python module (python/) and its tests; bench/*.py read run configs
  python3-dev pybind11-dev python3-numpy python3-pytest python3-yaml
  # fuzzing (bench/fuzz.sh: libFuzzer is clang's)
  clang libclang-rt-14-dev
)

if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO=sudo; else
    echo "install-deps: must run as root (or have sudo) to apt-get install" >&2; exit 1
  fi
else
  SUDO=
fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
if ! $SUDO apt-get update -q; then
  echo "install-deps: 'apt-get update' failed: check the network and /etc/apt/sources.list" >&2
  exit 1
fi
if ! $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"; then
  echo "install-deps: 'apt-get install' failed for some of: ${missing[*]}" >&2
  for p in "${missing[@]}"; do
    apt-cache policy "$p" 2>/dev/null | grep -q "Candidate: (none)" && echo "  not available: $p" >&2
  done
  exit 1
fi
echo "install-deps: done"
