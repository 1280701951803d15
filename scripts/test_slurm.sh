#!/usr/bin/env bash
# End-to-end test of the Slurm job script (docs/cluster.md): starts a single-node Slurm on this
# machine (munge, slurmctld, slurmd; its configuration and state in a scratch folder, nothing
# under /etc/slurm), submits scripts/slurm/paper-set.sbatch with a tiny experiment set over 4
# tasks (srun --mpi=pmix: rank 0 coordinates, 3 ranks walk), waits for it, checks its batch
# folder against the same batch run here without MPI, byte for byte (wall-clock columns aside),
# and stops the daemons it started. Needs root (the daemons) and a built leggen-cli.
# Usage: scripts/test_slurm.sh [path/to/leggen-cli]   (default build/release/app/leggen-cli)
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$PWD
cli=$(realpath "${1:-build/release/app/leggen-cli}")
[ -x "$cli" ] || { echo "error: $cli: not built" >&2; exit 2; }

scripts/install_packages.sh scripts/packages-slurm.txt

work=$(mktemp -d /tmp/leggen-slurm.XXXXXX)
mkdir -p "$work/state" "$work/spool" "$work/log"
host=$(hostname -s)
export SLURM_CONF=$work/slurm.conf
started_munged=""
# Stops what this script started (by the pids they wrote), then removes the scratch folder.
cleanup() {
  local pids=()
  for pidfile in "$work/slurmd.pid" "$work/slurmctld.pid"; do
    [ -f "$pidfile" ] && pids+=("$(cat "$pidfile")")
  done
  [ -n "$started_munged" ] && pids+=("$started_munged")
  for pid in "${pids[@]}"; do kill "$pid" 2> /dev/null || true; done
  for _ in $(seq 20); do
    alive=0
    for pid in "${pids[@]}"; do kill -0 "$pid" 2> /dev/null && alive=1; done
    [ $alive = 0 ] && break
    sleep 0.5
  done
  cd /
  rm -rf "$work"
}
trap cleanup EXIT

# Ports of their own, so a Slurm already on the machine is left alone. config_overrides lets
# the node claim 8 CPUs on fewer cores, so 4 tasks fit anywhere.
cat > "$SLURM_CONF" <<CONF
ClusterName=leggen-test
SlurmctldHost=$host
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ReturnToService=2
SlurmdParameters=config_overrides
NodeName=$host CPUs=8 RealMemory=16000 State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP OverSubscribe=YES
CONF

if ! munge -n 2> /dev/null | unmunge > /dev/null 2>&1; then
  mkdir -p /run/munge && chown munge:munge /run/munge
  su -s /bin/sh munge -c /usr/sbin/munged
  started_munged=$(cat /run/munge/munged.pid)
  munge -n | unmunge > /dev/null
fi
slurmctld
slurmd
for _ in $(seq 60); do
  sinfo -h -o %t 2> /dev/null | grep -q idle && break
  sleep 1
done
sinfo -h -o %t | grep -q idle || { echo "error: the Slurm node did not come up" >&2; tail "$work"/log/*; exit 1; }

# The tiny set: two experiments × two seeds, a few generations, the reference check.
cat > "$work/tiny.json" <<SET
{"schema": "leggen.experiments/1", "name": "slurm-test", "seeds": 2,
 "set": {"ga.population": 6, "ga.generations": 4, "walk.time": 2, "verify.time_step": 0.005, "verify.steps": 2},
 "experiments": [
   {"label": "angles", "robot": "$repo/robots/tetra_l2j.json", "method": "angles"},
   {"label": "ellipse", "robot": "$repo/robots/tetra_l2j.json", "method": "ellipse", "pattern": "walk"}]}
SET

cd "$work"
sbatch --wait -n 4 --time=10 --output="$work/job.log" \
  --export=ALL,LEGGEN_SET="$work/tiny.json",LEGGEN_OUT="$work/on-slurm",LEGGEN_CLI="$cli",LEGGEN_ARGS=--no-report \
  "$repo/scripts/slurm/paper-set.sbatch" || { cat "$work/job.log"; exit 1; }
cat "$work/job.log"
grep -q "3 MPI walker ranks" "$work/job.log" || { echo "error: the job did not walk on 3 ranks" >&2; exit 1; }
"$cli" batch "$work/tiny.json" --out "$work/here" --workers 2 --no-report > /dev/null 2>&1
/usr/bin/python3 "$repo/scripts/same_batch_folders.py" "$work/here" "$work/on-slurm"
echo "Slurm end-to-end test passed"
