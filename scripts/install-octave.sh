#!/usr/bin/env bash
# GNU Octave and its fuzzy-logic-toolkit, from Debian 12's packages: only for the
# `octave` test label (ctest -L octave), which checks that Octave reads swerve's FIS.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends octave octave-fuzzy-logic-toolkit
