#!/bin/bash
# Merges the N shards PREFIX.shard_1.csv .. PREFIX.shard_N.csv of shard.sbatch into PREFIX.csv
# (ftk_merge: same metadata and header, every index once, sorted; for an ftk_map campaign also
# PREFIX.summary.csv, the region's figures). Submitted after the array by submit.sh:
#
#   sbatch --dependency=afterok:ARRAY_JOB_ID --kill-on-invalid-dep=yes \
#     examples/slurm/merge.sbatch PREFIX N [--summary]
#SBATCH --job-name=ftk-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=ftk-merge-%j.log
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: sbatch merge.sbatch PREFIX N [--summary]" >&2; exit 2; }
prefix=$1 n=$2
summary=()
[ "${3:-}" = --summary ] && summary=(--summary "$prefix.summary.csv")
shards=()
for ((k = 1; k <= n; ++k)); do shards+=("$prefix.shard_$k.csv"); done
exec "${FTK_BIN:+$FTK_BIN/}ftk_merge" "$prefix.csv" "${shards[@]}" "${summary[@]}"
