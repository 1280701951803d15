#!/usr/bin/env bash
# Copies what a batch folder's results need into a folder under docs/results/: batch.json, the
# report (summary.csv, summary.md, and of figures/ the batch-wide PNGs: fitness_by_experiment,
# fitness_<robot>, champions, reference) and every run's config.json and
# champion.json (small files: anyone can replay and re-check each champion from them; the CSV
# logs stay behind).
#
#   scripts/publish_batch.sh runs/physics-sweep/dt0.01-slip docs/results/physics-sweep/dt0.01-slip
set -euo pipefail
src=${1:?usage: publish_batch.sh BATCH_DIR DEST_DIR}
dest=${2:?usage: publish_batch.sh BATCH_DIR DEST_DIR}
[ -f "$src/batch.json" ] || { echo "error: $src: not a batch folder (no batch.json)" >&2; exit 2; }
mkdir -p "$dest"
for f in batch.json summary.csv summary.md; do
  [ -f "$src/$f" ] && cp "$src/$f" "$dest/$f"
done
if [ -d "$src/figures" ]; then
  mkdir -p "$dest/figures"
  for f in "$src"/figures/fitness_*.png "$src"/figures/champions.png "$src"/figures/reference.png; do
    [ -f "$f" ] && cp "$f" "$dest/figures/"
  done
fi
count=0
skipped=0
while IFS= read -r champion; do
  run=$(dirname "$champion")
  # Only finished runs: an unfinished one's champion is the best so far, not its result.
  if ! grep -q '"finished":true' "$run/checkpoint.json"; then
    skipped=$((skipped + 1))
    continue
  fi
  rel=${run#"$src"/}
  mkdir -p "$dest/$rel"
  cp "$run/champion.json" "$run/config.json" "$dest/$rel/"
  count=$((count + 1))
done < <(find "$src" -name champion.json | sort)
echo "$dest: $count finished runs (config.json, champion.json) and the report; $skipped unfinished left out"
