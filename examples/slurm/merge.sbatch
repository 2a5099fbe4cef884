#!/usr/bin/env bash
# The merge of the shard files the job array of sweep.sbatch wrote (submit it with
# --dependency=afterok:<array job id>, see sweep.sbatch). `sweep-merge` checks that the shards
# come from one sweep and that no case is missing or repeated, and refuses otherwise.
#
#SBATCH --job-name=trackride-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=00:10:00
#SBATCH --output=logs/trackride-merge-%j.out
set -euo pipefail

trackride="${TRACKRIDE:-trackride}"
out="${TRACKRIDE_OUT:-results}"
shopt -s nullglob
shards=("$out"/shard-*.csv)
if [ "${#shards[@]}" -eq 0 ]; then
  echo "no shard files in $out/ (did the array job run?)" >&2
  exit 2
fi
"$trackride" sweep-merge "${shards[@]}" --out "$out/sweep.csv"
