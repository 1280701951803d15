#!/usr/bin/env bash
# Walks per second of a small batch of the paper's twelve experiments (1 seed, 20 individuals,
# 2 generations, 20 s walks, no reference check: 480 walks) run one run after another
# (--sequential) and through the batch queue, both with 2 local workers, alternating, and as an
# MPI job of 2, 3 and 4 ranks (1, 2, 3 walkers; past 2 the 2 cores here are oversubscribed);
# with the coordinator's CPU per walk (its own CPU time: the walks run in other processes).
# Prints a Markdown table (docs/cluster.md). Usage: scripts/bench_cluster.sh [leggen-cli] [repeats]
set -euo pipefail
cd "$(dirname "$0")/.."
cli=$(realpath "${1:-build/release/app/leggen-cli}")
repeats=${2:-2}
work=$(mktemp -d /tmp/leggen-bench-cluster.XXXXXX)
trap 'rm -rf "$work"' EXIT
small=(--seeds 1 --set ga.population=20 --set ga.generations=1 --set walk.time=20
       --set verify.time_step=0 --no-report)
mpirun="mpirun --allow-run-as-root --oversubscribe --mca btl self,vader --mca oob_tcp_if_include lo"

# One batch, LAUNCHER leggen-cli batch ... OPTIONS (each a string of words): prints
# "walks/s coordinator-CPU-ms-per-walk".
measure() {
  rm -rf "$work/out"
  local log
  # shellcheck disable=SC2086  # the launcher and the options are lists of words
  log=$($1 "$cli" batch experiments/paper.json --out "$work/out" "${small[@]}" $2 2>&1 >/dev/null)
  local walks
  walks=$(cat "$work"/out/*/seed-1/individuals.csv | grep -vc '^generation')
  echo "$log" | sed -n 's/^Coordinator: \([0-9.]*\) s of CPU; \([0-9.]*\) walks\/s$/\2 \1/p' |
    awk -v n="$walks" '{printf "%.1f %.2f\n", $1, 1000 * $2 / n}'
}

echo "| arm | walks/s | coordinator CPU per walk (ms) |"
echo "|---|---|---|"
for r in $(seq "$repeats"); do
  read -r w c < <(measure "" "--workers 2 --sequential")
  echo "| sequential, 2 workers (repeat $r) | $w | $c |"
  read -r w c < <(measure "" "--workers 2")
  echo "| queue, 2 workers (repeat $r) | $w | $c |"
done
for np in 2 3 4; do
  read -r w c < <(measure "$mpirun -np $np" "")
  echo "| MPI, $np ranks ($((np - 1)) walking) | $w | $c |"
done
