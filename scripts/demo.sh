#!/usr/bin/env bash
# The main job end to end on the embedded defaults: builds swerve, then runs
# the thesis's validation manoeuvres through both vehicle models and writes
# their outputs (CSV and HDF5) into OUT (default out/demo).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
OUT=$(mkdir -p "${1:-out/demo}" && cd "${1:-out/demo}" && pwd)
"$ROOT/scripts/build.sh" >/dev/null
SWERVE="$ROOT/${BUILD_DIR:-build}/cli/swerve"

echo "== validation manoeuvres (thesis chapter 2) -> $OUT/validation"
mkdir -p "$OUT/validation"
for csv in "$ROOT"/examples/validation/*.csv; do
  name=$(basename "$csv" .csv)
  for model in single-track point; do
    "$SWERVE" simulate --speed-kmh 50 --model "$model" --inputs "$csv" --duration-s 10 \
      -o "$OUT/validation/${name}_${model}.h5" | head -n 1
    "$SWERVE" simulate --speed-kmh 50 --model "$model" --inputs "$csv" --duration-s 10 \
      -o "$OUT/validation/${name}_${model}.csv" >/dev/null
  done
done
# Optimal manoeuvres (swerve solve) and their plots (analysis/, Debian's python3).
# Showcase cases get the default search; the speed x gap sweep a quicker one.
echo "== optimal manoeuvres -> $OUT/cases, speed x gap sweep -> $OUT/sweep/sweep.h5"
mkdir -p "$OUT/cases" "$OUT/sweep" "$OUT/plots"
export SWERVE
solve_all() {  # stdin: lines "NAME SOLVE-ARGS..."; solves them nproc at a time into $1/NAME.h5 (+ .txt summary)
  DIR=$1 xargs -P "$(nproc)" -L 1 bash -c \
    'name=$1; shift; "$SWERVE" solve "$@" -o "$DIR/$name.h5" >"$DIR/$name.txt"' _
}
SHOWCASE="swerve_dry_80kmh_22m brake_dry_50kmh_20m moving_wet_90kmh_12m swerve_snow_50kmh_25m"
solve_all "$OUT/cases" <<'EOF'
swerve_dry_80kmh_22m --speed-kmh 80 --gap-m 22
brake_dry_50kmh_20m --speed-kmh 50 --gap-m 20
moving_wet_90kmh_12m --speed-kmh 90 --gap-m 12 --surface wet --obstacle-speed-kmh 30
swerve_snow_50kmh_25m --speed-kmh 50 --gap-m 25 --surface snow
EOF
cat >"$OUT/sweep/sweep.toml" <<'EOF'
name = "demo sweep"
description = "speed x gap on dry and wet, quicker search than the default"
[cases]
speed_kmh = { start = 50, stop = 110, step = 20 }
surface = ["dry", "wet"]
gap_m = [10, 15, 20, 25, 30, 40]
[optimiser]
population = 32
generations = 100
EOF
"$SWERVE" generate "$OUT/sweep/sweep.toml" -o "$OUT/sweep/sweep.h5" --quiet >"$OUT/sweep/sweep.txt"
sed -n '1,2p' "$OUT/sweep/sweep.txt"

echo "== plots -> $OUT/plots"
PLOT="$ROOT/analysis/swerve_plot.py"
for name in $SHOWCASE; do printf '%s\0' "$name"; done |
  xargs -0 -P "$(nproc)" -I{} /usr/bin/python3 "$PLOT" case "$OUT/cases/{}.h5" -o "$OUT/plots/{}.png" >/dev/null
/usr/bin/python3 "$PLOT" grid "$OUT/sweep/sweep.h5" -o "$OUT/plots/sweep_grid.png" >/dev/null
entries=("sweep_grid.png=speed x gap sweep on dry and wet (population 32, 100 generations) against the physical limits")
for name in $SHOWCASE; do
  summary="$OUT/cases/$name.txt"
  entries+=("$name.png=$(sed -n '1s/^case *//p' "$summary") — $(sed -n '2s/^outcome *//p' "$summary")")
done
/usr/bin/python3 "$ROOT/analysis/make_index.py" "$OUT/plots" --title "swerve demo plots" "${entries[@]}" >/dev/null
echo "plots: open $OUT/plots/index.html (or read $OUT/plots/index.md)"

echo "done: outputs in $OUT"
