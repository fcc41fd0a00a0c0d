#!/usr/bin/env bash
# The merge job after a sharded analyze command (submit.sh makes it depend on the array):
# joins OUTDIR/part-*.csv into OUT, the file one process writes.
#   sbatch --dependency=afterok:ARRAY_JOB merge.sh BALANCELAB OUTDIR OUT
#SBATCH --job-name=balancelab-merge
#SBATCH --ntasks=1
set -euo pipefail
bin=$1
outdir=$2
out=$3
exec "$bin" analyze merge "$outdir"/part-*.csv --out "$out"
