#!/usr/bin/env bash
# Quick start, second command: installs what is missing, builds, and runs the whole test suite;
# then the same for the build without Qt.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
jobs=$(nproc 2>/dev/null || echo 2)
ctest --test-dir build/release --output-on-failure -j "$jobs" "$@"
# The engine and the command line alone, built without Qt (-DLEG_BUILD_UI=OFF), and their tests.
[ -f build/headless/build.ninja ] || cmake --preset headless > /dev/null
cmake --build build/headless -j "$jobs"
ctest --test-dir build/headless --output-on-failure -j "$jobs" "$@"
