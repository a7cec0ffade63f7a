#!/bin/bash
# One array task of a sharded ftk campaign: shard K of N of `TOOL ARGS...`, where K is this
# task's place in the array (from 1) and N the array's size, written to PREFIX.shard_K.csv.
#
#   sbatch --array=1-N examples/slurm/shard.sbatch TOOL PREFIX ARGS...
#   e.g. sbatch --array=1-8 examples/slurm/shard.sbatch ftk_design results/pa10 \
#          --dh data/baselines/pa10.csv --restarts 64
#
# TOOL is ftk_design (shards of the restarts) or ftk_map (shards of the chunks of 16
# locations); it is looked up in $FTK_BIN when set, else on PATH. --resume makes a task that is
# requeued (preempted, node failure: --requeue below) keep the rows it had written. The threads
# follow --cpus-per-task (default 1). Merge with merge.sbatch (submit.sh does both).
#SBATCH --job-name=ftk-shard
#SBATCH --cpus-per-task=1
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=ftk-shard-%A_%a.log
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: sbatch --array=1-N shard.sbatch TOOL PREFIX ARGS..." >&2; exit 2; }
tool=$1 prefix=$2
shift 2
: "${SLURM_ARRAY_TASK_ID:?not an array task: submit with sbatch --array=1-N}"
k=$((SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN + 1))
n=$SLURM_ARRAY_TASK_COUNT
exe=${FTK_BIN:+$FTK_BIN/}$tool
echo "ftk-shard: $tool shard $k/$n on $(hostname) -> $prefix.shard_$k.csv" >&2
exec "$exe" "$@" --threads "${SLURM_CPUS_PER_TASK:-1}" --shard "$k/$n" --resume \
  --out "$prefix.shard_$k.csv" --quiet
