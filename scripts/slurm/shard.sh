#!/usr/bin/env bash
# One task of a Slurm job array: shard K of N of `balancelab analyze COMMAND` (chart, sweep or
# identify; K = the array index, 1..N; N = the array's size), written to OUTDIR/part-K.csv. No
# modules, no paths assumed: the binary and the output directory are arguments, the command's
# options follow.
#   sbatch --array=1-N shard.sh BALANCELAB OUTDIR COMMAND [options...]
# submit.sh submits this array and the dependent merge.
#SBATCH --job-name=balancelab-shard
#SBATCH --ntasks=1
set -euo pipefail
bin=$1
outdir=$2
command=$3
shift 3
k=${SLURM_ARRAY_TASK_ID:?run as a job array: sbatch --array=1-N}
n=${SLURM_ARRAY_TASK_COUNT:?run as a job array: sbatch --array=1-N}
threads=${SLURM_CPUS_PER_TASK:-1}
exec "$bin" analyze "$command" "$@" --threads "$threads" --shard "$k/$n" \
  --out "$outdir/part-$k.csv"
