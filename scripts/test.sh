#!/usr/bin/env bash
# Builds swerve and runs the test suite (the fast `unit` label; pass -L slow for the rest).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
BUILD_DIR=${BUILD_DIR:-build}
if [ "$#" -eq 0 ]; then set -- -L unit; fi
ctest --test-dir "$BUILD_DIR" --output-on-failure -j"$(nproc)" "$@"
