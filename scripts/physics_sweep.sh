#!/usr/bin/env bash
# The physics sweep of docs/physics.md: for each candidate setting, the paper's twelve
# experiments evolved at a small budget (3 seeds, population 20, 15 generations bred, 30 s walks)
# under the default method, each champion walked again at the reference steps when its run ends.
# Resumable: run it again and finished runs are skipped. Then `scripts/reference_gap.py` tabulates
# the gaps:
#
#   scripts/physics_sweep.sh [OUT] [SETTING ...]      (default OUT runs/physics-sweep, all settings)
#   scripts/reference_gap.py runs/physics-sweep
#
# Settings are named NAME=OVERRIDES (comma-separated --set assignments); see SETTINGS below.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/physics-sweep}
shift || true
# The program is copied first, so that a rebuild while the sweep runs cannot mix two builds in
# one sweep (each walk worker is started from the program's file).
bin="$out/bin"
mkdir -p "$bin"
cp build/release/app/leggen-cli "$bin/leggen-cli.new" && mv "$bin/leggen-cli.new" "$bin/leggen-cli"
cli="$bin/leggen-cli"

SETTINGS=(
  "dt0.01-slip=physics.time_step=0.01,physics.friction_directions=slip"
  "dt0.01-noise=physics.time_step=0.01,physics.friction_directions=slip,noise.friction=0.1,noise.contact_softness=0.5,noise.time_step_subdivisions=1"
  "dt0.005-slip=physics.time_step=0.005,physics.friction_directions=slip"
  "dt0.01-fixed=physics.time_step=0.01,physics.friction_directions=fixed"
  "dt0.0025-slip=physics.time_step=0.0025,physics.friction_directions=slip"
)
[ $# -gt 0 ] && SETTINGS=("$@")

budget=(--seeds 3 --set ga.population=20 --set ga.generations=15 --set walk.time=30)
for setting in "${SETTINGS[@]}"; do
  name=${setting%%=*}
  overrides=()
  IFS=',' read -ra assignments <<< "${setting#*=}"
  for a in "${assignments[@]}"; do overrides+=(--set "$a"); done
  echo "== $name: ${assignments[*]}"
  nice -n 10 "$cli" batch experiments/paper.json --out "$out/$name" --no-report "${budget[@]}" "${overrides[@]}"
  "$cli" report "$out/$name" --no-figures
done
