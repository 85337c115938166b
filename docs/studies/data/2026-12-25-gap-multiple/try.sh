#!/bin/bash
# Fit the shipped rulebase's datasets (in the current directory: learn.h5,
# learn_actuators.h5, learn_tight.h5, learn_tight_actuators.h5, from
# `swerve generate grids/NAME.toml -o NAME.h5`) with the label axes the
# environment sets (clear-axis.patch: XC_LO, XC_HI, XC_N), then replay the fit
# on grids/learn.toml and grids/train.toml and print the successes and the
# swerve a_y ratio. Usage: try.sh NAME (run from the datasets' directory).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../../.." && pwd)
n=$1
"$root/build/cli/swerve" fit learn.h5 --also learn_actuators.h5 learn_tight.h5 learn_tight_actuators.h5 -o "$n.fll" --quiet >/dev/null
for g in learn train; do
  "$root/build/cli/swerve" replay "$n.fll" "$root/grids/$g.toml" --cache "$g.optimiser-cache" --quiet -o "r_${n}_$g.h5" 2>&1 |
    grep "fuzzy succeeds" | sed -E "s/fuzzy succeeds in ([0-9]+) of the ([0-9]+) scenarios.*in ([0-9]+) of the ([0-9]+) brake.*/$g \1\/\2 brake-only \3\/\4/" | tr '\n' ' '
  /usr/bin/python3 "$here/ratio_by_gap.py" "r_${n}_$g.h5" | sed -n 1p | tr '\n' ' '
done
echo
