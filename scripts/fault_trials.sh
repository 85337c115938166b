#!/usr/bin/env bash
# The long fault trials of issue 9 (docs/testing.md "Hardening"), on the build in BUILD_DIR (default build):
#   1. generate: >= 10 SIGKILLs at random moments, each followed by --resume (tests/test_sweep_kill.cpp)
#   2. replay:   12 SIGKILLs at random moments, each followed by a rerun on the same cache
#   3. merge:    20 SIGKILLs at random moments; each leaves no output or the whole one
#   4. the fast trials of the unit suite: full disk during generate (root: a small tmpfs)
#      and a read-only output directory for every command that writes
# Every trial ends by comparing the final file with an uninterrupted run's (bytes but /timing).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
TESTS="$ROOT/${BUILD_DIR:-build}/tests/swerve_tests"
status=0
for spec in "[sweep][kill][slow]" "[replay][kill][slow]" "[merge][kill][slow]" "[disk]" "[readonly]"; do
  echo "== $spec"
  start=$(date +%s.%N)
  if ! out=$("$TESTS" "$spec" 2>&1); then status=1; echo "$out"; fi
  echo "$out" | grep -E "trial:|skipped|passed|failed" | sed 's/^ */  /'
  echo "  $(echo "$(date +%s.%N) - $start" | bc | xargs printf '%.1f') s wall (load $(cut -d' ' -f1-3 /proc/loadavg))"
done
exit $status
