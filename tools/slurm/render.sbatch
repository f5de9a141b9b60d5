#!/usr/bin/env bash
#SBATCH --job-name=spectrace-shard
#SBATCH --output=spectrace-shard-%A_%a.out
#SBATCH --cpus-per-task=1
# One shard of a split render; run it as a job array, one task per shard:
#   sbatch --array=0-$((N-1)) tools/slurm/render.sbatch SCENE RUN_DIR [render options, e.g. --spp 4096]
# Task K of the array renders the K-th of N disjoint sample ranges into RUN_DIR/part-K.film.
# RUN_DIR must be a folder every node can write (a shared file system). $SPECTRACE names the
# binary (default: spectrace on the PATH). See README, "Rendering on a cluster".
set -euo pipefail
scene=$1 run=$2
shift 2
n=${SLURM_ARRAY_TASK_COUNT:?submit as an array: sbatch --array=0-N-1}
k=${SLURM_ARRAY_TASK_ID:?submit as an array: sbatch --array=0-N-1}
mkdir -p "$run"
exec "${SPECTRACE:-spectrace}" render "$scene" --shard "$k/$n" -o "$run/part-$k.film" --quiet "$@"
