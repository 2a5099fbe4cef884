#!/usr/bin/env bash
# One shard of a trackride sweep per task of a Slurm job array (the README's "On a cluster").
# Submit the array, then the merge once every task has succeeded:
#
#   mkdir -p logs
#   jobid=$(sbatch --parsable examples/slurm/sweep.sbatch)
#   sbatch --dependency=afterok:"$jobid" examples/slurm/merge.sbatch
#
# Task i of N runs the cases numbered i-1 mod N (`--shard i/N`): deterministic, whatever the
# node or its thread count, so the merged file is byte for byte the one a single machine writes.
# Edit the sweep below, and --array to the number of shards wanted.
#
#SBATCH --job-name=trackride-sweep
#SBATCH --array=1-8
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
#SBATCH --output=logs/trackride-sweep-%A_%a.out
set -euo pipefail

: "${SLURM_ARRAY_TASK_ID:?not a Slurm array task: submit with sbatch (see the top of this file)}"
# Slurm sets the task count of the array; the shard count must be the same for every task.
shards="${SLURM_ARRAY_TASK_COUNT:?not a Slurm array task: SLURM_ARRAY_TASK_COUNT is not set}"
trackride="${TRACKRIDE:-trackride}"   # the executable (target/release/trackride in a checkout)
out="${TRACKRIDE_OUT:-results}"       # the directory of the shard files and of the merged file
mkdir -p "$out"

# The sweep: M113 A2, Model II, front shock absorber and track tension, over two terrains and
# four speeds (3 x 3 x 2 x 4 = 72 cases), statistical linearization.
"$trackride" sweep \
  --vehicle m113a2 --model II \
  --vary 'shock_absorbers[1].c1_ns_per_m=30000:60000:3' \
  --vary 'track.inter_wheel_stiffness_n_per_m=40000:90000:3' \
  --terrains pasture,plowed-field \
  --speeds 10:40:10 \
  --metrics total_w,total_10hz_w,pitch_hz \
  --shard "$SLURM_ARRAY_TASK_ID/$shards" \
  --out "$out/shard-$SLURM_ARRAY_TASK_ID-of-$shards.csv"
