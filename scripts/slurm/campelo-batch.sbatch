#!/usr/bin/env bash
# A campelo batch manifest on Slurm: a job array, one task per shard, then a merge job that
# joins the shards' indexes into index.json (and makes any turntable videos) once every task
# has ended well. `campelo batch --shard I/N` is deterministic and disjoint, so Slurm's array
# index is all a task needs.
#
#   scripts/slurm/campelo-batch.sbatch MANIFEST.json [SHARDS (8)] [extra sbatch flags…]
#
# Submits both jobs and prints their ids. Needs `campelo` on PATH on the compute nodes (or
# CAMPELO=/path/to/campelo) and the manifest's folder on a shared file system. Re-running it
# after a failure resumes: each task runs with --resume, so finished jobs are skipped.
set -euo pipefail
manifest=$(realpath "$1")
shards=${2:-8}
shift $(($# > 1 ? 2 : 1))
campelo=${CAMPELO:-campelo}
logs="$(dirname "$manifest")/slurm-logs"
mkdir -p "$logs"
array=$(sbatch --parsable --job-name=campelo-batch --array="1-$shards" \
  --output="$logs/shard-%a.out" "$@" \
  --wrap="'$campelo' batch '$manifest' --shard \$SLURM_ARRAY_TASK_ID/$shards --resume -q")
merge=$(sbatch --parsable --job-name=campelo-merge --dependency="afterok:$array" \
  --output="$logs/merge.out" "$@" \
  --wrap="'$campelo' batch '$manifest' --shard 1/$shards --merge")
echo "array $array ($shards shards), merge $merge; logs in $logs"
