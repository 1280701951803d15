#!/bin/bash
# The paper's experiment set (experiments/paper.json: 12 experiments × 10 seeds) as one Slurm job:
# rank 0 of leggen-cli coordinates (optimizers, files), the other tasks walk (docs/cluster.md).
# Submit from the repository's folder, after building (scripts/setup.sh):
#     sbatch scripts/slurm/paper-set.sbatch
# A job that hits its time limit, is cancelled or is requeued stops at once; submitting it again
# (or the requeue) resumes every run from its last checkpoint and ends with the same folders.
# Chain the next part ahead:  sbatch --dependency=afterany:<jobid> scripts/slurm/paper-set.sbatch
#
# What to change (environment, or sbatch --export=ALL,LEGGEN_OUT=...):
#   LEGGEN_SET   the experiment-set file   (default experiments/paper.json)
#   LEGGEN_OUT   the batch folder, on a file system every node sees (default runs/paper-set)
#   LEGGEN_CLI   the program               (default build/release/app/leggen-cli)
#   LEGGEN_ARGS  more batch options, e.g. "--seeds 3 --set walk.time=30"
#
# 129 tasks: 128 walkers and the coordinator (rank 0, which needs little CPU). About 57 CPU-hours
# of walks: about half an hour on 128 cores; past about 256 walkers rank 0 becomes the limit
# (docs/cluster.md, "Figures").
#SBATCH --job-name=leggen-paper
#SBATCH --ntasks=129
#SBATCH --cpus-per-task=1
#SBATCH --mem-per-cpu=500M
#SBATCH --time=02:00:00
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=leggen-paper-%j.log
set -euo pipefail
cd "${SLURM_SUBMIT_DIR:-.}"
set_file=${LEGGEN_SET:-experiments/paper.json}
out=${LEGGEN_OUT:-runs/paper-set}
cli=${LEGGEN_CLI:-build/release/app/leggen-cli}
[ -x "$cli" ] || { echo "error: $cli: not built (run scripts/setup.sh, or set LEGGEN_CLI)" >&2; exit 2; }
echo "leggen: job ${SLURM_JOB_ID:-?} (restart ${SLURM_RESTART_COUNT:-0}) on ${SLURM_NTASKS:-?} tasks: $set_file -> $out"
# shellcheck disable=SC2086  # LEGGEN_ARGS is a list of options
srun --mpi=pmix "$cli" batch "$set_file" --out "$out" ${LEGGEN_ARGS:-}
