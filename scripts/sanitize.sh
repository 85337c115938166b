#!/usr/bin/env bash
# Builds swerve with a sanitizer in a build directory of its own and runs tests under it:
#   scripts/sanitize.sh asan   ASan + UBSan (any report fails the test): the whole `unit` suite
#                              but the Python plot test (it only runs the same swerve binary
#                              through matplotlib, minutes under ASan for nothing new)
#   scripts/sanitize.sh tsan   TSan: the tests whose code runs on TBB threads (sweep, kill and
#                              resume, shard, merge, replay, solve's parallel population, fit),
#                              linked against a oneTBB built with TSan from Debian's own source
#                              of the installed version: Debian's libtbb is not instrumented, and
#                              TSan then reports TBB's own synchronisation as races (it did, in
#                              solve's parallel population). TBB_TSAN_DIR: an existing build.
# Extra arguments go to ctest (e.g. -R 'sweep'). BUILD_DIR (default build-asan / build-tsan);
# JOBS (default 2) for the build and the tests; EXCLUDE: a regex of more tests to leave out
# (.ci/sanitize's shorter CI run). Exit status: ctest's.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
kind=${1:-}
shift || true
case "$kind" in
  asan) sanitizer=address ;;
  tsan) sanitizer=thread ;;
  *) echo "usage: scripts/sanitize.sh asan|tsan [ctest arguments]" >&2; exit 2 ;;
esac
BUILD=${BUILD_DIR:-$ROOT/build-$kind}
JOBS=${JOBS:-2}
launcher=()
# ccache when installed (a developer machine), unless SWERVE_NO_CCACHE=1 (to time a cold build as CI sees it).
if command -v ccache >/dev/null && [ "${SWERVE_NO_CCACHE:-}" != 1 ]; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
tbb=()
if [ "$kind" = tsan ]; then
  TBB_TSAN_DIR=${TBB_TSAN_DIR:-$BUILD/onetbb-tsan}
  if [ ! -f "$TBB_TSAN_DIR/lib/cmake/TBB/TBBConfig.cmake" ]; then
    "$ROOT/scripts/build-tbb-tsan.sh" "$TBB_TSAN_DIR"
  fi
  tbb=(-DTBB_DIR="$TBB_TSAN_DIR/lib/cmake/TBB")
fi
# Benches and pagmo are not tested here: build only what the tests run.
cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSWERVE_SANITIZE="$sanitizer" \
  -DSWERVE_BUILD_BENCH=OFF -DSWERVE_WITH_PAGMO=OFF "${launcher[@]}" "${tbb[@]}" >/dev/null
cmake --build "$BUILD" -j"$JOBS" --target swerve swerve_tests

# halt_on_error: the first report ends the process with a failure, so ctest sees it.
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
if [ "$kind" = asan ]; then
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1:${ASAN_OPTIONS:-}"
  ctest --test-dir "$BUILD" --output-on-failure -j"$JOBS" -L unit -E "^analysis_plots\$${EXCLUDE:+|$EXCLUDE}" "$@"
else
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$ROOT/scripts/tsan.supp:${TSAN_OPTIONS:-}"
  # The instrumented libtbb must be the one loaded (its RUNPATH is set by CMake; check it).
  # ldd's whole output first: `ldd | grep -q` under pipefail fails at random, when grep
  # exits on its match and ldd, still writing, dies of SIGPIPE (a CI run of d921a22 did).
  loaded=$(ldd "$BUILD/tests/swerve_tests")
  [[ "$loaded" == *"$TBB_TSAN_DIR/lib/libtbb"* ]] ||
    { echo "sanitize.sh: swerve_tests does not load the TSan libtbb of $TBB_TSAN_DIR" >&2; exit 1; }
  ctest --test-dir "$BUILD" --output-on-failure -j"$JOBS" -L unit \
    -R '(sweep|kill|shard|merge|replay|solve|fit|parallel|thread)' -E "^analysis_plots\$${EXCLUDE:+|$EXCLUDE}" "$@"
fi
