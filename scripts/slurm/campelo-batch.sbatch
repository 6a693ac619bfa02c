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
usage="usage: campelo-batch.sbatch MANIFEST.json [SHARDS (8)] [extra sbatch flags…]"
[[ $# -ge 1 ]] || { echo "$usage" >&2; exit 2; }
[[ -f $1 ]] || { echo "campelo-batch.sbatch: $1: no such manifest" >&2; exit 2; }
manifest=$(realpath "$1")
shards=${2:-8}
# SHARDS goes into the tasks' command line: a whole number, nothing else.
[[ $shards =~ ^[1-9][0-9]{0,4}$ ]] ||
  { echo "campelo-batch.sbatch: SHARDS must be a whole number 1..99999, not '$shards'" >&2; exit 2; }
shift $(($# > 1 ? 2 : 1))
campelo=${CAMPELO:-campelo}
# Slurm runs --wrap with /bin/sh: each word single-quoted, a quote inside as '\'' (POSIX sh
# has no $'…'), so a path with spaces, quotes or $(…) reaches campelo as the one word it is.
quote() { local s=${1//\'/\'\\\'\'}; printf "'%s'" "$s"; }
logs="$(dirname "$manifest")/slurm-logs"
mkdir -p "$logs"
array=$(sbatch --parsable --job-name=campelo-batch --array="1-$shards" \
  --output="$logs/shard-%a.out" "$@" \
  --wrap="$(quote "$campelo") batch $(quote "$manifest") --shard \$SLURM_ARRAY_TASK_ID/$shards --resume -q")
merge=$(sbatch --parsable --job-name=campelo-merge --dependency="afterok:$array" \
  --output="$logs/merge.out" "$@" \
  --wrap="$(quote "$campelo") batch $(quote "$manifest") --shard 1/$shards --merge")
echo "array $array ($shards shards), merge $merge; logs in $logs"
