#!/usr/bin/env bash
# What an environment map costs (docs/performance.md, "Environment maps"): scenes/diamond-studio.json
# under its map (scenes/studio.exr) against the same scene under a constant background of the
# map's mean colour (about its power), at a fixed size and sample count: render seconds per
# sample, medians of RUNS interleaved renders, and the estimated error at equal samples.
#   bench/environment.sh [BUILD]
# Environment: RUNS (5), SPP (16), WIDTH (240), HEIGHT (180).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-build}
source "$top/bench/common.sh"
start_bench environment
runs=${RUNS:-5}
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
: > "$work/rows"
for kind in map constant; do
    "$top/$build/spectrace" render "$work/$kind.json" "${size[@]}" -o "$work/o.exr" --kernel-cache "$work/kc" > /dev/null 2>&1
done
for run in $(seq "$runs"); do
    for kind in map constant; do
        "$top/$build/spectrace" render "$work/$kind.json" "${size[@]}" -o "$work/o.exr" --kernel-cache "$work/kc" \
            --stats "$work/s.json" > /dev/null 2>&1
        python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print(sys.argv[2], s['render_seconds'] / s['samples_per_pixel'], s['relative_error'])" \
            "$work/s.json" "$kind" >> "$work/rows"
    done
done
echo "constant background: rgb $mean"
python3 - "$work/rows" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
med = {k: (statistics.median(float(r[1]) for r in rows if r[0] == k), statistics.median(float(r[2]) for r in rows if r[0] == k))
       for k in ("map", "constant")}
print(f"{'background':<12} {'ms/spp':>8} {'error':>8}")
for k, (t, e) in med.items():
    print(f"{k:<12} {1e3 * t:>8.2f} {100 * e:>7.2f}%")
print(f"map / constant: {med['map'][0] / med['constant'][0]:.3f}x per sample")
PY
