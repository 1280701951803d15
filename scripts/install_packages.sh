#!/usr/bin/env bash
# Installs the Debian packages a list names (one per line, # comments) that are not installed yet.
# Needs root for apt-get (uses sudo when not root and something is missing). Used by setup.sh,
# package.sh and test_slurm.sh, each with its own list.
# Usage: scripts/install_packages.sh LIST
set -euo pipefail
mapfile -t packages < <(sed -e 's/#.*//' -e '/^[[:space:]]*$/d' "$1")
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -gt 0 ] || exit 0
echo "Installing missing packages: ${missing[*]}"
as_root=()
[ "$(id -u)" -ne 0 ] && as_root=(sudo)
"${as_root[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
