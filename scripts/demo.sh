#!/usr/bin/env bash
# The main job end to end on the embedded defaults: builds swerve, then runs
# the thesis's validation manoeuvres through the three vehicle models and writes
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
  for model in single-track double-track point; do
    "$SWERVE" simulate --speed-kmh 50 --model "$model" --inputs "$csv" --duration-s 10 \
      -o "$OUT/validation/${name}_${model}.h5" | head -n 1
    "$SWERVE" simulate --speed-kmh 50 --model "$model" --inputs "$csv" --duration-s 10 \
      -o "$OUT/validation/${name}_${model}.csv" >/dev/null
  done
done
# Optimal manoeuvres (swerve generate) and their plots (analysis/, Debian's python3):
# the smoke grid, which later stages train and replay on, and a regular
# speed x gap sweep for the success map, with a quicker search than the default.
echo "== grids/smoke.toml -> $OUT/smoke.h5, speed x gap sweep -> $OUT/sweep/sweep.h5"
mkdir -p "$OUT/sweep" "$OUT/plots"
"$SWERVE" generate "$ROOT/grids/smoke.toml" -o "$OUT/smoke.h5" --quiet >"$OUT/smoke.txt"
sed -n '1,2p' "$OUT/smoke.txt"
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

# The fuzzy controller learned from the smoke dataset's successful cases (swerve
# fit's default structure: every rule from the optimiser's labels), in the three
# formats, with its training set.
echo "== swerve fit $OUT/smoke.h5 -> $OUT/rules.fll .fis .fcl (+ rules.train.h5)"
"$SWERVE" fit "$OUT/smoke.h5" -o "$OUT/rules.fll" --formats fll,fis,fcl --quiet >"$OUT/fit.txt"
sed -n '1,3p;/^fit time/p' "$OUT/fit.txt"

# Closed-loop replay of the fitted rulebase on held-out scenarios (grids/heldout_smoke.toml:
# off every training grid's points), against the optimiser and full braking.
echo "== swerve replay $OUT/rules.fll on grids/heldout_smoke.toml -> $OUT/replay.h5"
"$SWERVE" replay "$OUT/rules.fll" "$ROOT/grids/heldout_smoke.toml" -o "$OUT/replay.h5" >"$OUT/replay.txt"
sed -n '1,3p;/^fuzzy succeeds/p;/^peak lateral/p' "$OUT/replay.txt"

echo "== plots -> $OUT/plots"
PLOT="$ROOT/analysis/swerve_plot.py"
# Smoke cases: a stopped car at 80 km/h on dry and on wet, a slower car on dry
# and on snow, a lead car braking hard; 
SMOKE_CASES="3 7 9 11 13"
for n in $SMOKE_CASES; do
  /usr/bin/python3 "$PLOT" case "$OUT/smoke.h5" --case "$n" -o "$OUT/plots/smoke_case$n.png" >/dev/null
done
/usr/bin/python3 "$PLOT" case "$OUT/sweep/sweep.h5" --case 15 -o "$OUT/plots/sweep_case15.png" >/dev/null
/usr/bin/python3 "$PLOT" grid "$OUT/smoke.h5" -o "$OUT/plots/smoke_grid.png" >/dev/null
/usr/bin/python3 "$PLOT" grid "$OUT/sweep/sweep.h5" -o "$OUT/plots/sweep_grid.png" >/dev/null
entries=("smoke_grid.png=grids/smoke.toml: outcomes against the physical limits"
         "sweep_grid.png=speed x gap sweep on dry and wet (population 32, 100 generations) against the physical limits")
for n in $SMOKE_CASES; do entries+=("smoke_case$n.png=@$OUT/smoke.h5:$n"); done
entries+=("sweep_case15.png=@$OUT/sweep/sweep.h5:15")
# The controller's membership functions and its steer surface over clearance x
# stopping demand, while braking is not enough and the car is straight and not yet turning.
/usr/bin/python3 "$PLOT" surface "$OUT/rules.fll" --inputs clear_ratio stopping_error_m --fix brake_ratio=3 \
  --fix turn_ratio=0 --fix heading_rad=0 --swerve "$SWERVE" -o "$OUT/plots/rules_surface.png" >/dev/null
entries+=("rules_surface.png=the rulebase learned from grids/smoke.toml: membership functions, control surfaces (steer and brake as fractions of what the tyres allow) over clear ratio x stopping error, braking not enough, heading and turn ratio 0")
for n in 0 3; do
  /usr/bin/python3 "$PLOT" replay "$OUT/replay.h5" --case "$n" -o "$OUT/plots/replay_case$n.png" >/dev/null
  entries+=("replay_case$n.png=replay of $OUT/rules.fll on held-out scenario $n: fuzzy vs optimiser vs brake-only")
done
/usr/bin/python3 "$ROOT/analysis/make_index.py" "$OUT/plots" --title "swerve demo plots" "${entries[@]}" >/dev/null
echo "plots: open $OUT/plots/index.html (or read $OUT/plots/index.md)"

echo "done: outputs in $OUT"
