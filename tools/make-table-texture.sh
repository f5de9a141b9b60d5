#!/usr/bin/env bash
# Writes scenes/chessboard.png, the table top of scenes/glass-chessboard.json: a 512x512 8-bit
# sRGB image of an 8x8 board of maple and walnut squares with a faint horizontal grain (blurred
# noise) and plank-to-plank variation; made with oiiotool (OpenImageIO), since no texture can be
# downloaded.
#   tools/make-table-texture.sh [OUT]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$top/scenes/chessboard.png}
oiiotool --pattern checker:width=64:height=64:color1=0.78,0.68,0.52:color2=0.20,0.11,0.06 512x512 3 \
    --pattern noise:type=gaussian:mean=1:stddev=0.06:mono=1:seed=3 512x512 3 --blur 9x1 --mul \
    --pattern noise:type=uniform:min=0.93:max=1.0:mono=1:seed=5 1x512 3 --resize 512x512 --mul \
    -d uint8 -o "$out"
echo "wrote $out"
