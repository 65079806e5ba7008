#!/bin/bash
# One shard of a sharded `lcl sweep` or `lcl reproduce` per array task.
#   jid=$(sbatch --parsable --array=1-16 scripts/slurm_sweep.sh sweep --trials 50)
#   sbatch --dependency=afterok:$jid --wrap 'lcl merge parts/sweep-*.json --out sweep.json'
# The first argument is the command (sweep or reproduce), the rest its options;
# every task must get the same options. `lcl` must be on PATH
# (cargo install --path . --bin lcl, or set LCL).
#SBATCH --job-name=lcl-shard
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
#SBATCH --output=parts/slurm-%A_%a.out
set -euo pipefail
cmd=${1:?usage: slurm_sweep.sh sweep|reproduce [OPTIONS]}
shift
: "${SLURM_ARRAY_TASK_ID:?run as a job array: sbatch --array=1-N}"
: "${SLURM_ARRAY_TASK_COUNT:?run as a job array: sbatch --array=1-N}"
k=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-1} + 1))
n=$SLURM_ARRAY_TASK_COUNT
mkdir -p parts
# rayon keeps its parallelism inside the part, on the task's cores.
export RAYON_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
"${LCL:-lcl}" "$cmd" "$@" --shard "$k/$n" --out "parts/$cmd-$k.json"
