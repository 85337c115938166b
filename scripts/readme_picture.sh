#!/usr/bin/env bash
# The README's picture: the shipped learned rulebase, the optimiser and full braking
# on one of the learned rulebase's training scenarios (grids/learn.toml: 90 km/h on
# wet, a stopped car at 1.6x the combined brake+steer limit). A training scenario,
# so that drawing it is no replay of the held-out grid.
#   scripts/readme_picture.sh [OUT.png]   (default docs/img/replay_learned_wet_90kmh.png)
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
OUT=${1:-$ROOT/docs/img/replay_learned_wet_90kmh.png}
SWERVE="$ROOT/${BUILD_DIR:-build}/cli/swerve"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat >"$work/scenario.toml" <<'TOML'
name = "readme picture"
description = "one scenario of grids/learn.toml: 90 km/h, wet, a stopped car at 1.6x the combined limit"
[cases]
speed_kmh = 90
surface = "wet"
gap_over_limit = 1.6
TOML
"$SWERVE" replay "$ROOT/examples/replay/learned.fll" "$work/scenario.toml" -o "$work/replay.h5" --no-cache --quiet >/dev/null
/usr/bin/python3 "$ROOT/analysis/swerve_plot.py" replay "$work/replay.h5" -o "$OUT" >/dev/null
echo "$OUT"
