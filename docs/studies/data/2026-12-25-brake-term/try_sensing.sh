#!/bin/bash
# Fit NAME with the brake_ratio terms the environment sets (brake-term.patch:
# XB the lower term, XBW the distance to the upper), replay it on
# grids/learn.toml and grids/train.toml (../2026-12-25-gap-multiple/try.sh),
# then print the sensing row at sensing seeds 1-3 on both. Run from the
# directory of the four training datasets (learn.h5, learn_actuators.h5,
# learn_tight.h5, learn_tight_actuators.h5). Usage: try_sensing.sh NAME
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../../.." && pwd)
n=$1
bash "$here/../2026-12-25-gap-multiple/try.sh" "$n"
for g in learn train; do
  for s in 1 2 3; do
    echo -n "  $g sensing, seed $s: "
    "$root/build/bench/bench_robustness" "$n.fll" "$root/grids/$g.toml" --threads 2 --cache robustness.optimiser-cache \
      --only sensing --seed "$s" 2>&1 | grep '^| sensing' | cut -d'|' -f3,4,5
  done
done
