#!/usr/bin/env bash
# The sanitizer builds and their tests (docs/sanitizers.md). CI runs both after scripts/test.sh,
# which installs the packages.
#   asan  everything (engine, leggen-cli, leggen-render, the window) built by clang-14 with
#         AddressSanitizer and UndefinedBehaviorSanitizer (preset asan), and the whole test suite,
#         the window's and the OpenGL viewport's tests included
#   tsan  everything built with ThreadSanitizer (preset tsan), and the tests of the engine's parts
#         that run on more than one thread: the process pool (interrupted from another thread,
#         its watchdog), the reference check's threads, whole runs (docs/sanitizers.md says why the
#         window's threads, which hand over through Qt, are not among them)
# Usage: scripts/test_sanitizers.sh [asan|tsan|all] [ctest options, e.g. -R regex]  (default: all)
# Any memory error, leak, data race or undefined behaviour fails the test that met it.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
which=all
case "${1:-}" in asan | tsan | all) which=$1 && shift ;; esac

# The tests of the threaded parts, by name.
threaded='^(EvaluatorTest|ReferenceCheckTest|EvolutionRunTest|CliTest\.Verify)'

build() {
  [ -f "build/$1/build.ninja" ] || cmake --preset "$1" > /dev/null
  cmake --build "build/$1" -j "$jobs"
}

if [ "$which" != tsan ]; then
  build asan
  # Not strict_string_checks: libxkbcommon-x11 (under Xvfb) rightly strndup()s names that are
  # not NUL-terminated, which that check takes for an overflow.
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp:print_suppressions=0 \
    ctest --test-dir build/asan --output-on-failure -j "$jobs" "$@"
fi
if [ "$which" != asan ]; then
  build tsan
  [ $# -gt 0 ] || set -- -R "$threaded"
  TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
    ctest --test-dir build/tsan --output-on-failure -j "$jobs" "$@"
fi
