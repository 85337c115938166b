#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan; fuzz/README.md) if needed
# and runs each for SECONDS (default 60) under `nice -n 10`, two at a time:
#
#   scripts/fuzz.sh [SECONDS] [TARGET ...]      TARGET: grid vehicle csv fll h5 (default: all)
#
# Seeds come from the shipped files (grids/, examples/, fuzz/seeds/) and, for
# h5, from files the gcc build's `swerve` writes now (a dataset, a solve file,
# a training set, a replay file). The corpora and findings live in
# ${FUZZ_WORK:-build-fuzz/work}/<target>/ (not in git) and grow from run to run.
# Prints executions, exec/s, corpus size and findings per target; exits 1 if
# any target found something (crash-*, timeout-*, oom-*, leak-* files beside
# its corpus: replay one with `build-fuzz/fuzz/fuzz_<target> FILE`).
#
# Environment: FUZZ_BUILD_DIR (build-fuzz), FUZZ_WORK, FUZZ_JOBS (2; at most 2),
# FUZZ_TIMEOUT_S (10: an input running longer is a hang finding), SWERVE_BIN
# (build/cli/swerve, for the HDF5 seeds; built with scripts/build.sh if missing).
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_PER_TARGET=${1:-60}
shift || true
TARGETS=("$@")
[ "${#TARGETS[@]}" -gt 0 ] || TARGETS=(grid vehicle csv fll h5)
BUILD=${FUZZ_BUILD_DIR:-build-fuzz}
WORK=${FUZZ_WORK:-$BUILD/work}
JOBS=${FUZZ_JOBS:-2}
[ "$JOBS" -le 2 ] || JOBS=2  # a shared 2-core machine
TIMEOUT_S=${FUZZ_TIMEOUT_S:-10}
SWERVE_BIN=${SWERVE_BIN:-build/cli/swerve}
case "$SECONDS_PER_TARGET" in '' | *[!0-9]*) echo "fuzz.sh: SECONDS must be a whole number (got '$SECONDS_PER_TARGET')" >&2; exit 2 ;; esac
for t in "${TARGETS[@]}"; do
  case "$t" in grid | vehicle | csv | fll | h5) ;; *) echo "fuzz.sh: unknown target '$t' (grid vehicle csv fll h5)" >&2; exit 2 ;; esac
done

if [ ! -f "$BUILD/build.ninja" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSWERVE_FUZZ=ON >/dev/null
fi
cmake --build "$BUILD" -j2 --target $(printf 'fuzz_%s ' "${TARGETS[@]}") >/dev/null

# ---- seeds ------------------------------------------------------------------
seed_dir() { echo "$WORK/$1/seeds"; }
for t in "${TARGETS[@]}"; do
  mkdir -p "$(seed_dir "$t")" "$WORK/$t/corpus" "$WORK/$t/findings" "$WORK/$t/findings-earlier"
  # This run reports its own findings; earlier ones are kept beside them.
  find "$WORK/$t/findings" -type f -exec mv -t "$WORK/$t/findings-earlier/" {} +
done
for t in "${TARGETS[@]}"; do
  s=$(seed_dir "$t")
  case "$t" in
    grid) cp grids/*.toml "$s/" && rm "$s/band.toml" ;;  # band.toml: 10,000+ cases, seconds per run
    vehicle) cp fuzz/seeds/vehicle/*.toml "$s/" ;;
    csv) cp examples/validation/*.csv "$s/" ;;
    fll) cp examples/replay/*.fll "$s/" ;;
  esac
  [ -d "tests/fuzz_regressions/$t" ] && cp tests/fuzz_regressions/"$t"/* "$s/" 2>/dev/null || true
done
need_h5=0
for t in "${TARGETS[@]}"; do [ "$t" = h5 ] || [ "$t" = fll ] && need_h5=1; done
if [ "$need_h5" = 1 ] && [ ! -f "$WORK/h5/made/data.h5" ]; then
  [ -x "$SWERVE_BIN" ] || scripts/build.sh >/dev/null
  made="$WORK/h5/made"
  rm -rf "$made" && mkdir -p "$made"
  # Tiny budgets: the seeds must be real files of every kind, not good manoeuvres.
  # Large gaps, so braking alone succeeds and the fit has successful cases.
  cat >"$made/seed.toml" <<'EOF'
name = "fuzz-seed"
[cases]
speed_kmh = 60
gap_m = [60, 90]
[optimiser]
population = 8
generations = 3
[solve]
horizon_s = 4
output_interval_s = 0.2
search_step_s = 0.01
step_s = 0.005
reference_candidates = 2
EOF
  "$SWERVE_BIN" generate "$made/seed.toml" -o "$made/data.h5" --threads 1 --quiet >/dev/null
  "$SWERVE_BIN" solve --speed-kmh 60 --gap-m 70 --horizon-s 4 --population 8 --generations 3 -o "$made/solve.h5" >/dev/null
  "$SWERVE_BIN" fit "$made/data.h5" -o "$made/rules.fll" --tune-generations 2 --tune-population 6 --threads 1 --quiet >/dev/null
  "$SWERVE_BIN" replay "$made/rules.fll" "$made/seed.toml" -o "$made/replay.h5" --threads 1 --no-cache --quiet >/dev/null
fi
for t in "${TARGETS[@]}"; do
  case "$t" in
    h5) cp "$WORK/h5/made/"{data.h5,solve.h5,rules.train.h5,replay.h5} "$(seed_dir h5)/" ;;
    fll) cp "$WORK/h5/made/rules.fll" "$(seed_dir fll)/fit.fll" ;;
  esac
done

# ---- runs -------------------------------------------------------------------
run_target() {
  local t=$1 log="$WORK/$1/last.log" scratch dict=() mode=()
  [ -f "fuzz/dict/$t.dict" ] && dict=(-dict="fuzz/dict/$t.dict")  # the format's keywords
  # h5: libhdf5 1.10.8 itself can abort on some damaged files (dense link
  # storage; fuzz/README.md), so the run goes on past such inputs in child
  # processes, keeping each; and it leaks on damaged object headers
  # (H5O_protect), which is not swerve's to fix, so leak checks are off there.
  local asan=${ASAN_OPTIONS:-}
  if [ "$t" = h5 ]; then
    mode=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 -detect_leaks=0)
    asan="detect_leaks=0${asan:+:$asan}"  # also at a child's exit, or each one counts as a crash
  fi
  scratch=$(mktemp -d /dev/shm/swerve-fuzz-XXXXXX 2>/dev/null || mktemp -d)
  # -rss_limit_mb: libFuzzer's default (2 GB) is the machine's share; -timeout: hangs are findings.
  ASAN_OPTIONS="$asan" SWERVE_FUZZ_SCRATCH="$scratch" nice -n 10 "$BUILD/fuzz/fuzz_$t" -max_total_time="$SECONDS_PER_TARGET" \
    -timeout="$TIMEOUT_S" -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$WORK/$t/findings/" \
    "${dict[@]}" "${mode[@]}" "$WORK/$t/corpus" "$(seed_dir "$t")" >"$log" 2>&1 || true
  rm -rf "$scratch"
}
running=0
for t in "${TARGETS[@]}"; do
  run_target "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$JOBS" ]; then wait -n; running=$((running - 1)); fi
done
wait

# ---- report -----------------------------------------------------------------
status=0
printf '%-8s %8s %12s %8s %8s %s\n' target seconds executions exec/s corpus findings
for t in "${TARGETS[@]}"; do
  log="$WORK/$t/last.log"
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  secs=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)
  if [ -z "$execs" ]; then  # -fork: the parent's last status line "#N: cov: ... exec/s R ... time: Ss"
    last=$(grep -E '^#[0-9]+: cov:' "$log" | tail -1)
    execs=$(sed -n 's/^#\([0-9]*\):.*/\1/p' <<<"$last")
    secs=$(sed -n 's/.* time: \([0-9]*\)s.*/\1/p' <<<"$last")
    [ -n "$execs" ] && [ -n "$secs" ] && [ "$secs" -gt 0 ] && rate=$((execs / secs))
  fi
  corpus=$(find "$WORK/$t/corpus" -type f | wc -l)
  # Non-empty inputs only: -fork leaves an empty crash-da39a3... when it stops a child at the end.
  findings=$(find "$WORK/$t/findings" -type f -size +0 \( -name 'crash-*' -o -name 'timeout-*' -o -name 'oom-*' -o -name 'leak-*' \) | wc -l)
  [ "$findings" -eq 0 ] || status=1
  if grep -q 'ERROR: libFuzzer\|ERROR: AddressSanitizer\|runtime error:\|SUMMARY:' "$log"; then status=1; fi
  printf '%-8s %8s %12s %8s %8s %s\n' "$t" "${secs:-?}" "${execs:-?}" "${rate:-?}" "$corpus" "$findings"
done
[ "$status" -eq 0 ] || echo "fuzz.sh: findings above; see $WORK/<target>/last.log and findings/" >&2
exit "$status"
