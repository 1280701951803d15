#!/usr/bin/env bash
# Installs the Debian packages listed in scripts/packages.txt that are missing, then configures
# and builds the project (Release, build/release). Idempotent: quick when nothing changed.
# Needs root for apt-get (uses sudo when not root and something is missing).
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install_packages.sh scripts/packages.txt

jobs=$(nproc 2>/dev/null || echo 2)
if [ ! -f build/release/build.ninja ]; then
  cmake --preset release
fi
cmake --build build/release -j "$jobs"
