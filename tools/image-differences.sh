#!/usr/bin/env bash
# How far each shipped scene's image moved between two binaries: both render every scene small
# with the same seed, and `spectrace compare` gives the relative error, the largest difference
# and the mean CIEDE2000 of the sRGB images. For changes that alter images at rounding level
# (tools/image-digests.sh says whether they are bit-identical at all).
#   tools/image-differences.sh BEFORE_BINARY [AFTER_BINARY (default build/spectrace)]
# SPP, WIDTH, HEIGHT and FLAGS (e.g. --generic) in the environment.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
before=$1
after=${2:-$top/build/spectrace}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export POCL_CACHE_DIR="$work/pocl"
size=(--spp "${SPP:-8}" --width "${WIDTH:-96}" --height "${HEIGHT:-54}" --seed 7 --target-error 0 --time 0 -q ${FLAGS:-})
printf '%-20s %12s %12s %10s\n' scene "rel. error" "max |diff|" "mean dE2000"
for scene in "$top"/scenes/*.json; do
    name=$(basename "$scene" .json)
    "$before" render "$scene" "${size[@]}" -o "$work/b.exr" --kernel-cache "$work/kb" > /dev/null 2> "$work/log" || { cat "$work/log"; exit 1; }
    "$after" render "$scene" "${size[@]}" -o "$work/a.exr" --kernel-cache "$work/ka" > /dev/null 2> "$work/log" || { cat "$work/log"; exit 1; }
    "$after" compare "$work/a.exr" "$work/b.exr" --json | python3 -c "
import json, sys
c = json.load(sys.stdin)
print('%-20s %12.3g %12.3g %10.4f' % ('$name', c['relative_error'], c['max_abs'], c['mean_delta_e2000']))"
done
