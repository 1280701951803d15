#!/usr/bin/env bash
# The engine and the command line built with AddressSanitizer and UndefinedBehaviorSanitizer
# (preset asan-headless), and their tests: any memory error, leak or undefined behaviour fails
# the test that met it. CI runs it after scripts/test.sh (which installs the packages).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
[ -f build/asan-headless/build.ninja ] || cmake --preset asan-headless > /dev/null
cmake --build build/asan-headless -j "$jobs"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp:print_suppressions=0
ctest --test-dir build/asan-headless --output-on-failure -j "$jobs" "$@"
