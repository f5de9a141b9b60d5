#!/usr/bin/env bash
# Renders every shipped scene at its defaults as one set, for the README's scene table and
# pictures: each scene once with empty kernel caches (the cold build) and once cached (the
# timed render), writing docs/images/NAME.png and printing NAME, render seconds, size, samples,
# bins, estimated error, cold and cached build seconds. Usage: tools/readme-scenes.sh [build]
set -euo pipefail
build=${1:-build}
top=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "CPU: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//'), $(nproc) cores, $(date -u +%F)"
for scene in "$top"/scenes/*.json; do
    name=$(basename "$scene" .json)
    export POCL_CACHE_DIR="$work/pocl-$name"
    cold=$("$top/$build/spectrace" render "$scene" --kernel-cache "$work/kc-$name" --quiet -o "$work/$name.png" --spp 1 \
        --width 8 --height 8 2>/dev/null | sed -n 's/^kernel build *\([0-9.]*\) s.*/\1/p')
    "$top/$build/spectrace" render "$scene" --kernel-cache "$work/kc-$name" --quiet --stats "$work/$name.json" \
        -o "$top/docs/images/$name.png" > "$work/$name.log" 2>&1
    python3 - "$work/$name.json" "$name" "$cold" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print("%-20s %7.2f s  %dx%d  %5d spp  %3d bins  error %5.2f %%  (%s)  build %s s cold, %.3f s cached" % (
    sys.argv[2], s["render_seconds"], s["width"], s["height"], s["samples_per_pixel"], s["bins"], 100 * s["relative_error"],
    s["stop_reason"], sys.argv[3], s["kernel_build_seconds"]))
PY
done
