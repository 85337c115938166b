#!/usr/bin/env bash
# Installs everything swerve needs to build, test and plot, from Debian 12's packages.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends \
  build-essential cmake ninja-build git pkg-config \
  libeigen3-dev libhdf5-dev hdf5-tools libtbb-dev libfmt-dev catch2 \
  libtomlplusplus-dev libcli11-dev libxsimd-dev libbenchmark-dev nlohmann-json3-dev \
  fuzzylite libfuzzylite-dev libpagmo-dev libnlopt-dev \
  python3 python3-h5py python3-numpy python3-matplotlib
