#!/usr/bin/env bash
#SBATCH --job-name=spectrace-merge
#SBATCH --output=spectrace-merge-%j.out
#SBATCH --cpus-per-task=1
# The merge of a split render's shards, after the array (tools/slurm/render.sbatch):
#   sbatch --dependency=afterok:ARRAY_JOB_ID tools/slurm/merge.sbatch RUN_DIR IMAGE [merge options]
# Reads RUN_DIR/part-*.film one at a time and writes IMAGE (.exr, .png, ... or .film).
set -euo pipefail
run=$1 image=$2
shift 2
shopt -s nullglob
parts=("$run"/part-*.film)
if ((${#parts[@]} == 0)); then
  echo "merge.sbatch: no part-*.film in $run" >&2
  exit 2
fi
exec "${SPECTRACE:-spectrace}" merge "${parts[@]}" -o "$image" "$@"
