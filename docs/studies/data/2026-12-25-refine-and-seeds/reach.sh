#!/bin/bash
# The gap study's cases that the 10x reference does not solve (all at 1.2-1.5x the
# combined limit), solved again under richer encodings and budgets.
#   docs/studies/data/2026-12-25-refine-and-seeds/reach.sh OUT_DIR
# Run from the project root with build/ built; each variant prints one line a case.
set -u
out=${1:?usage: reach.sh OUT_DIR}; mkdir -p "$out"
awk -F'|' '{split($2,a," "); if (a[1]==0) print $1}' docs/studies/data/2026-12-23-search-budget/gap-reference.txt > "$out/cases.txt"
run() { # name, options...
  local name=$1; shift
  local i=0
  while read -r surf v gap vo dec off; do
    i=$((i+1))
    kmh=$(/usr/bin/python3 -c "print($v*3.6)"); vok=$(/usr/bin/python3 -c "print($vo*3.6)")
    echo "$i $surf $kmh $gap $vok $dec $off $name $(build/cli/swerve solve --surface "$surf" --speed-kmh "$kmh" --gap-m "$gap" --obstacle-speed-kmh "$vok" --obstacle-decel-mps2 "$dec" --obstacle-offset-m "$off" "$@" -o "$out/$name-$i.h5" --json 2>/dev/null | /usr/bin/python3 -c 'import json,sys; d=json.load(sys.stdin); print(d["outcome"], "%.4f"%d["objective"], "clr %.3f"%d["min_clearance_m"], "off %.2f"%d["final_offset_m"])')" &
    if (( i % 2 == 0 )); then wait; fi
  done < "$out/cases.txt"
  wait
}
run pts10 --steer-points 10 --generations 960 --stall-generations 240
run nobal --steer-balance none --generations 960 --stall-generations 240
run long --horizon-s 12 --generations 960 --stall-generations 240
run pts10d --steer-points 10
run pts8 --steer-points 8 --generations 960 --stall-generations 240
run pts14 --steer-points 14 --generations 960 --stall-generations 240
