#!/usr/bin/env bash
# The sweep figures (docs/studies/2026-12-22-optimiser-figures.md, "Sweep figures"), measured on this machine:
#   1. grids/smoke.toml with 1 and 2 threads, REPEAT times each: wall and CPU
#      time, the median speed-up, and whether every file has the same content;
#   2. a 200-case slice of grids/band.toml (every 53rd case) on 2 threads:
#      cases per hour, CPU seconds per case, and the band grid's estimated time;
#   3. peak RSS of a 4,000-case run (small budget) against a 100-case run of
#      the same cases: memory must not grow with the grid;
#   4. the kill-and-resume trial (>= 10 SIGKILLs, each followed by --resume).
# The machine may be shared: the load average is printed beside every figure.
#
#   scripts/bench_sweep.sh [OUT_DIR] [--skip-band]     (BUILD_DIR, REPEAT=3)
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
OUT=$(mkdir -p "${1:-out/bench_sweep}" && cd "${1:-out/bench_sweep}" && pwd)
SKIP_BAND=${2:-}
BUILD=${BUILD_DIR:-build}
SWERVE="$ROOT/$BUILD/cli/swerve"
REPEAT=${REPEAT:-3}
load() { cut -d' ' -f1-3 /proc/loadavg; }
# run NAME ARGS...: /usr/bin/time into NAME.time, stdout JSON into NAME.json
run() {
  local name=$1; shift
  rm -rf "$OUT/$name.h5" "$OUT/$name.h5.parts"
  /usr/bin/time -f '%e %U %S %M' -o "$OUT/$name.time" "$SWERVE" generate "$@" -o "$OUT/$name.h5" --quiet --json \
    >"$OUT/$name.json"
}
field() { /usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$1" "$2"; }
median() { sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }

echo "== 1. smoke.toml, 1 vs 2 threads, $REPEAT runs each"
: >"$OUT/smoke_walls"
for i in $(seq "$REPEAT"); do
  for t in 1 2; do
    l=$(load)
    run "smoke_t${t}_$i" "$ROOT/grids/smoke.toml" --threads "$t"
    read -r wall user sys rss <"$OUT/smoke_t${t}_$i.time"
    echo "$t $wall" >>"$OUT/smoke_walls"
    printf '  threads %d run %d: %6.1f s wall, %6.1f s CPU, digest %s (load %s)\n' "$t" "$i" "$wall" \
      "$(echo "$user + $sys" | bc)" "$(field "$OUT/smoke_t${t}_$i.json" content_digest)" "$l"
  done
done
w1=$(awk '$1 == 1 {print $2}' "$OUT/smoke_walls" | median)
w2=$(awk '$1 == 2 {print $2}' "$OUT/smoke_walls" | median)
digests=$(for f in "$OUT"/smoke_t*.json; do field "$f" content_digest; done | sort -u | wc -l)
echo "  median wall: 1 thread $w1 s, 2 threads $w2 s: speed-up $(echo "scale=2; $w1 / $w2" | bc)x;" \
  "distinct content digests over all runs: $digests"

if [ "$SKIP_BAND" != "--skip-band" ]; then
  echo "== 2. band.toml: 200-case slice (--cases ::53) on 2 threads"
  "$SWERVE" generate "$ROOT/grids/band.toml" --dry-run | sed -n '1p;4p'
  l=$(load)
  run band_slice "$ROOT/grids/band.toml" --cases ::53 --threads 2
  read -r wall user sys rss <"$OUT/band_slice.time"
  n=$(field "$OUT/band_slice.json" cases)
  total=$("$SWERVE" generate "$ROOT/grids/band.toml" --dry-run --json | /usr/bin/python3 -c \
    "import json,sys; print(json.load(sys.stdin)['grid_cases'])")
  echo "  $n cases in $wall s wall, $(echo "$user + $sys" | bc) s CPU (load at start $l, at end $(load))"
  echo "  $(echo "scale=0; $n * 3600 / $wall" | bc) cases/hour on 2 threads;" \
    "$(echo "scale=2; ($user + $sys) / $n" | bc) CPU s per case;" \
    "band.toml: $total cases, estimated $(echo "scale=1; $total * $wall / $n / 3600" | bc) h at this rate;" \
    "success $(field "$OUT/band_slice.json" success) of $n"
fi

echo "== 3. peak RSS: 4,000 cases against 100 of the same kind (population 8, 3 generations)"
cat >"$OUT/rss.toml" <<'EOF'
name = "rss"
[cases]
speed_kmh = {start = 30, stop = 120, step = 10}
surface = ["dry", "wet", "snow", "ice"]
gap_over_limit = {start = 1.1, stop = 3.55, step = 0.1}
obstacle_speed_kmh = [0, 15, 25, 10]
[optimiser]
population = 8
generations = 3
[solve]
reference_candidates = 1
EOF
for sel in 0:100 all; do
  l=$(load)
  run "rss_${sel/:/_}" "$OUT/rss.toml" --cases "$sel" --threads 2
  read -r wall user sys rss <"$OUT/rss_${sel/:/_}.time"
  echo "  --cases $sel: $(field "$OUT/rss_${sel/:/_}.json" cases) cases, peak RSS $((rss / 1024)) MiB," \
    "$wall s wall, file $(du -m "$OUT/rss_${sel/:/_}.h5" | cut -f1) MiB (load $l)"
done

echo "== 4. kill-and-resume trial"
"$ROOT/$BUILD/tests/swerve_tests" "[kill][slow]" 2>&1 | grep -E "kill-and-resume trial|passed|failed" | sed 's/^/  /'
echo "done: outputs in $OUT"
