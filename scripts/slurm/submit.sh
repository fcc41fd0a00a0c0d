#!/usr/bin/env bash
# Submits a sharded `balancelab analyze COMMAND` (chart, sweep or identify) to Slurm: an
# array of N shards (shard.sh) and a merge job that starts when every shard succeeded
# (merge.sh).
#   submit.sh N BALANCELAB OUTDIR OUT COMMAND [options...]
# e.g. submit.sh 8 /opt/balancelab/bin/balancelab /scratch/$USER/chart chart.csv chart \
#        --plant stick-cart --actuation force --delay 0.05 --x P:0.75:1.75:2000 --y D:0:0.2:2000
#      submit.sh 8 /opt/balancelab/bin/balancelab /scratch/$USER/ids ids.csv identify \
#        /data/study.db --subject S01 --no-store
# Extra sbatch options (partition, time, account) go in SBATCH_EXTRA, e.g.
# SBATCH_EXTRA="--partition=short --time=00:30:00". Prints the two job ids.
set -euo pipefail
if [ $# -lt 5 ]; then
  echo "usage: submit.sh N BALANCELAB OUTDIR OUT COMMAND [options...] (COMMAND: chart, sweep, identify)" >&2
  exit 2
fi
n=$1
bin=$2
outdir=$3
out=$4
command=$5
shift 5
case "$command" in
  chart | sweep | identify) ;;
  *)
    echo "submit.sh: COMMAND '$command' does not shard; give chart, sweep or identify" >&2
    exit 2
    ;;
esac
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$outdir"
rm -f "$outdir"/part-*.csv
# shellcheck disable=SC2086
array=$(sbatch --parsable ${SBATCH_EXTRA:-} --array="1-$n" --output="$outdir/shard-%a.log" \
  "$here/shard.sh" "$bin" "$outdir" "$command" "$@")
array=${array%%;*}
# shellcheck disable=SC2086
merge=$(sbatch --parsable ${SBATCH_EXTRA:-} --dependency="afterok:$array" \
  --output="$outdir/merge.log" "$here/merge.sh" "$bin" "$outdir" "$out")
merge=${merge%%;*}
echo "array job $array ($n shards), merge job $merge -> $out"
