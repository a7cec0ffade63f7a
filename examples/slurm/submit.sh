#!/bin/bash
# Submits a sharded ftk campaign to Slurm: an array of N shard tasks (shard.sbatch) and a merge
# job that starts when all of them succeeded (merge.sbatch, --dependency=afterok), and prints
# the two job ids. The result is PREFIX.csv (and, for ftk_map, PREFIX.summary.csv).
#
#   examples/slurm/submit.sh N PREFIX TOOL ARGS...
#   e.g. FTK_BIN=$PWD/build/release/apps examples/slurm/submit.sh 16 results/pa10 \
#          ftk_design --dh data/baselines/pa10.csv --restarts 256
#
# Environment: FTK_BIN, the folder of ftk_design, ftk_map and ftk_merge (default: PATH);
# FTK_SBATCH_ARGS, more sbatch options for both jobs (e.g. "--partition=short --time=1:00:00");
# FTK_CPUS, --cpus-per-task of a shard (default 1); FTK_WAIT=1: wait for the array and then the
# merge to end (sbatch --wait), exit with the merge's code — what tests/slurm does.
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: submit.sh N PREFIX TOOL ARGS..." >&2; exit 2; }
n=$1 prefix=$2 tool=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$(dirname "$prefix")"
read -r -a extra <<< "${FTK_SBATCH_ARGS:-}"
wait_flag=()
[ "${FTK_WAIT:-0}" = 1 ] && wait_flag=(--wait)
summary=()
[ "$(basename "$tool")" = ftk_map ] && summary=(--summary)
logs=$(dirname "$prefix")
array=$(sbatch --parsable "${wait_flag[@]}" "${extra[@]}" --array="1-$n" \
  --cpus-per-task="${FTK_CPUS:-1}" --output="$logs/%x-%A_%a.log" \
  "$here/shard.sbatch" "$tool" "$prefix" "$@")
array=${array%%;*}
merge=$(sbatch --parsable "${wait_flag[@]}" "${extra[@]}" --dependency="afterok:$array" \
  --kill-on-invalid-dep=yes --output="$logs/%x-%j.log" \
  "$here/merge.sbatch" "$prefix" "$n" "${summary[@]}")
echo "array job ${array} (shards 1-$n), merge job ${merge%%;*} -> $prefix.csv"
