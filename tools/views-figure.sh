#!/usr/bin/env bash
# The README's colour-views figure: newton-prism rendered once at its defaults (a one-shard film,
# merged with --partial since the scene stops at its error target), shown on
# sRGB through each view of spectrace's config, its spectrum cropped and set side by side into
# docs/images/views-newton-prism.png. Usage: tools/views-figure.sh [build]
set -euo pipefail
build=${1:-build}
top=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export POCL_CACHE_DIR="$work/pocl"
"$top/$build/spectrace" render "$top/scenes/newton-prism.json" --shard 0/1 -o "$work/prism.film" --quiet
panels=()
for view in "Hue-keeping SDR (display gamut)" "ACES 1.0 - SDR Video (display gamut)" "ACES 1.0 - SDR Video" \
            "ACES 1.0 - SDR Video (no gamut compression)" "Un-tone-mapped"; do
    n=${#panels[@]}
    "$top/$build/spectrace" merge "$work/prism.film" --partial --view "$view" -o "$work/view$n.png" > /dev/null
    oiiotool "$work/view$n.png" --cut 140x210+318+0 -o "$work/crop$n.png"
    panels+=("$work/crop$n.png")
done
oiiotool "${panels[@]}" --mosaic:pad=4 ${#panels[@]}x1 -o "$top/docs/images/views-newton-prism.png"
echo "wrote docs/images/views-newton-prism.png"
