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
echo "done: outputs in $OUT"
