#!/usr/bin/env bash
# Submits a split render to Slurm: an array of N shards and a merge that waits for them all.
#   tools/slurm/submit.sh SCENE N RUN_DIR IMAGE [render options]
# Prints the two job ids. The same as the two sbatch lines in the README.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
scene=$1 n=$2 run=$3 image=$4
shift 4
array=$(sbatch --parsable --array=0-$((n - 1)) "$here/render.sbatch" "$scene" "$run" "$@")
merge=$(sbatch --parsable --dependency=afterok:"${array%%;*}" "$here/merge.sbatch" "$run" "$image")
echo "shards: job $array (array of $n); merge: job $merge"
