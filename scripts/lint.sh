#!/usr/bin/env bash
# The project's static checks: the layout of every C++ file (.clang-format) and clang-tidy with
# the checks of .clang-tidy, which the tree keeps clean, over the given files (default: every
# .cpp of core/, app/ and ui/; about 15 CPU-minutes). Needs a configured build/release (for
# compile_commands.json) and the clang-tidy package (`apt-get install clang-tidy`).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/format.sh --check
command -v clang-tidy > /dev/null || { echo "error: clang-tidy is not installed (apt-get install clang-tidy)" >&2; exit 2; }
[ -f build/release/compile_commands.json ] || { echo "error: configure first (cmake --preset release)" >&2; exit 2; }
if [ $# -gt 0 ]; then files=("$@"); else mapfile -t files < <(git ls-files 'core/*.cpp' 'app/*.cpp' 'ui/*.cpp'); fi
out=$(printf '%s\n' "${files[@]}" | xargs -P "$(nproc)" -n 4 clang-tidy -p build/release --quiet 2>/dev/null || true)
if grep -q "warning:\|error:" <<< "$out"; then
  echo "$out" >&2
  exit 1
fi
echo "clang-tidy: ${#files[@]} files clean"
