#!/bin/bash
# A design sweep on a Slurm cluster: `sbatch scripts/sweep.slurm SPEC.yaml OUT_DIR`.
# Rank 0 hands designs out to every rank as they finish (each rank also computes) and writes OUT_DIR;
# resubmitting the same job continues from OUT_DIR/journal.jsonl (--resume computes only what is missing).
#SBATCH --job-name=seahop-sweep
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=1          # one rank per node ...
#SBATCH --cpus-per-task=32           # ... using all its cores (threads, or worker processes for OCP metrics)
#SBATCH --time=04:00:00
#SBATCH --output=seahop-sweep-%j.log
#SBATCH --signal=TERM@120            # SIGTERM to the ranks two minutes before the time limit: the journal is kept
set -euo pipefail
SPEC=${1:?usage: sbatch scripts/sweep.slurm SPEC.yaml OUT_DIR}
OUT=${2:?usage: sbatch scripts/sweep.slurm SPEC.yaml OUT_DIR}
SEAHOP=${SEAHOP:-seahop}              # path to the seahop binary if it is not on PATH
RESUME=""
[ -f "$OUT/journal.jsonl" ] && RESUME=--resume
# Either launcher works; srun needs Slurm's PMIx plugin (srun --mpi=list).
if srun --mpi=list 2>&1 | grep -q pmix; then
  srun --mpi=pmix "$SEAHOP" sweep "$SPEC" --out "$OUT" --threads "$SLURM_CPUS_PER_TASK" $RESUME
else
  # --enable-recovery: a rank that dies does not abort the job; rank 0 re-queues its designs.
  mpirun --enable-recovery -n "$SLURM_NTASKS" --map-by ppr:1:node:PE="$SLURM_CPUS_PER_TASK" \
    "$SEAHOP" sweep "$SPEC" --out "$OUT" --threads "$SLURM_CPUS_PER_TASK" $RESUME
fi
