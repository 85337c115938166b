#!/usr/bin/env bash
# Installs Debian 12's Slurm (22.05) and munge for the `slurm` test label
# (tests/slurm/test_slurm_array.sh starts its own single-node cluster; nothing
# here starts a service).
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends slurmctld slurmd slurm-client munge
