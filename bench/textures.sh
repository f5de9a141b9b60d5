#!/usr/bin/env bash
# What an image texture costs (docs/performance.md, "Image textures"): scenes/glass-chessboard.json
# with its board textured (scenes/chessboard.png) against the same scene with the board a
# constant reflectance of the texture's mean colour, at a fixed size and sample count: render
# seconds per sample, medians of RUNS interleaved renders (bench/common.sh, compare_kinds).
#   bench/textures.sh [BUILD]
# Environment: RUNS (5), SPP (16), WIDTH (240), HEIGHT (180).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-build}
source "$top/bench/common.sh"
start_bench textures
# The texture's mean colour in linear Rec.709 (its codes decoded by the sRGB curve first).
mean=$(oiiotool "$top/scenes/chessboard.png" --colorconvert sRGB linear --printstats |
    sed -n 's/.*Stats Avg: \([0-9.e-]*\) \([0-9.e-]*\) \([0-9.e-]*\).*/\1, \2, \3/p' | head -1)
python3 - "$top/scenes/glass-chessboard.json" "$work" "$mean" <<'PY'
import json, os, sys
scene = json.load(open(sys.argv[1]))
folder = os.path.dirname(sys.argv[1])
scene["background"]["image"] = os.path.join(folder, scene["background"]["image"])
board = scene["materials"]["board"]["reflectance"]
board["texture"] = os.path.join(folder, board["texture"])
json.dump(scene, open(os.path.join(sys.argv[2], "texture.json"), "w"))
scene["materials"]["board"]["reflectance"] = {"rgb": [float(v) for v in sys.argv[3].split(",")]}
json.dump(scene, open(os.path.join(sys.argv[2], "constant.json"), "w"))
PY
size=(--spp "${SPP:-16}" --width "${WIDTH:-240}" --height "${HEIGHT:-180}" --target-error 0 --time 0 -q)
echo "constant board: rgb $mean"
compare_kinds board texture constant
