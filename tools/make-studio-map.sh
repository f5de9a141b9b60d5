#!/usr/bin/env bash
# Writes scenes/studio.exr, the studio environment map of scenes/diamond-studio.json: an
# equirectangular 1024x512 image (centre along -z, top +y; scene/environment_map.h) of a dim grey
# room, lighter above, with four soft boxes: a warm key light front left, a cool strip light
# right, a wide box overhead and a rim light behind. Linear Rec.709, half floats; made with
# oiiotool (OpenImageIO), since no map can be downloaded.
#   tools/make-studio-map.sh [OUT]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$top/scenes/studio.exr}
# Boxes as WIDTHxHEIGHT+X+Y in texels (1024 texels = 360 degrees across, 512 = 180 down).
oiiotool --pattern fill:top=0.09,0.09,0.1:bottom=0.015,0.015,0.015 1024x512 3 \
    --fill:color=14,12,9.5 130x90+300+110 \
    --fill:color=6,7.5,9 44x170+700+120 \
    --fill:color=3.5,3.5,3.5 360x46+330+10 \
    --fill:color=5,5,5 70x110+20+150 \
    -d half --compression zip -o "$out"
echo "wrote $out"
