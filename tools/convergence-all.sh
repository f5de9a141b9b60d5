#!/usr/bin/env bash
# docs/convergence.md's plots: `spectrace convergence` for every shipped scene at half its width
# and height, up to its own sample count, against a reference of 16 times that.
#   tools/convergence-all.sh [BUILD]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-build}
out="$top/docs/images/convergence"
mkdir -p "$out"
export POCL_CACHE_DIR="$top/$build/pocl-cache"
for scene in "$top"/scenes/*.json; do
    name=$(basename "$scene" .json)
    read -r width height spp <<< "$(python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print(s['film']['width']//2, s['film']['height']//2, s.get('render',{}).get('spp',16))" "$scene")"
    echo "== $name (${width}x${height}, up to $spp spp)"
    "$top/$build/spectrace" convergence "$scene" --width "$width" --height "$height" --spp "$spp" \
        --csv "$out/$name.csv" --plot "$out/$name.png" --kernel-cache "$top/$build/kernel-cache"
done
