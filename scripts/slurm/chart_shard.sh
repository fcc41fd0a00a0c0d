#!/usr/bin/env bash
# One task of a Slurm job array: shard K of N of `balancelab analyze chart` (K = the array
# index, 1..N; N = the array's size), written to OUTDIR/part-K.csv. No modules, no paths
# assumed: the binary and the output directory are arguments, the chart's options follow.
#   sbatch --array=1-N chart_shard.sh BALANCELAB OUTDIR [analyze chart options...]
# submit_chart.sh submits this array and the dependent merge.
#SBATCH --job-name=balancelab-shard
#SBATCH --ntasks=1
set -euo pipefail
bin=$1
outdir=$2
shift 2
k=${SLURM_ARRAY_TASK_ID:?run as a job array: sbatch --array=1-N}
n=${SLURM_ARRAY_TASK_COUNT:?run as a job array: sbatch --array=1-N}
threads=${SLURM_CPUS_PER_TASK:-1}
exec "$bin" analyze chart "$@" --threads "$threads" --shard "$k/$n" --out "$outdir/part-$k.csv"
