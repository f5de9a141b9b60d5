#!/usr/bin/env bash
# What an environment map costs (docs/performance.md, "Environment maps"): scenes/diamond-studio.json
# under its map (scenes/studio.exr) against the same scene under a constant background of the
# map's mean colour (about its power), at a fixed size and sample count: render seconds per
# sample, medians of RUNS interleaved renders, and the estimated error at equal samples
# (bench/common.sh, compare_kinds).
#   bench/environment.sh [BUILD]
# Environment: RUNS (5), SPP (16), WIDTH (240), HEIGHT (180).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-build}
source "$top/bench/common.sh"
start_bench environment
mean=$(oiiotool "$top/scenes/studio.exr" --printstats | sed -n 's/.*Stats Avg: \([0-9.e-]*\) \([0-9.e-]*\) \([0-9.e-]*\).*/\1, \2, \3/p')
python3 - "$top/scenes/diamond-studio.json" "$work" "$mean" <<'PY'
import json, os, sys
scene = json.load(open(sys.argv[1]))
scene["shapes"][0]["file"] = os.path.join(os.path.dirname(sys.argv[1]), scene["shapes"][0]["file"])
scene["background"]["image"] = os.path.join(os.path.dirname(sys.argv[1]), scene["background"]["image"])
json.dump(scene, open(os.path.join(sys.argv[2], "map.json"), "w"))
scene["background"] = {"rgb": [float(v) for v in sys.argv[3].split(",")]}
json.dump(scene, open(os.path.join(sys.argv[2], "constant.json"), "w"))
PY
size=(--spp "${SPP:-16}" --width "${WIDTH:-240}" --height "${HEIGHT:-180}" --target-error 0 --time 0 -q)
echo "constant background: rgb $mean"
compare_kinds background map constant
