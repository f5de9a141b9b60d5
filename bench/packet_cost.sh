#!/usr/bin/env bash
# What a dispersed sample costs against a shared one (docs/performance.md, "Packet cost"): a glass
# sphere filling the frame over a checkerboard lit by a point light, 320x180 at 8 spp, once of
# N-SF11 (dispersive: every camera path splits into a packet at the sphere) and once of a
# constant index 1.78 (the lanes share one ray). Per integrator, the render time of each, medians
# of RUNS renders interleaved, and their ratio; with a second binary (BEFORE, e.g. a build of an
# older commit) both are timed in the same run, interleaved.
#
#   bench/packet_cost.sh [BUILD] [BEFORE_BINARY]
# Environment: RUNS (5), SPP (8).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-build}
source "$top/bench/common.sh"
choose_binaries "$top" "$build" "${@:2}"
runs=${RUNS:-5}
spp=${SPP:-8}
start_bench packet-cost

for glass in dispersed shared; do
    ior='{"catalogue": "N-SF11"}'
    [ "$glass" = shared ] && ior=1.78
    cat > "$work/$glass.json" <<JSON
{
  "camera": {"position": [0, 1.2, 3.2], "look_at": [0, 0.75, 0], "up": [0, 1, 0], "fov": 32},
  "film": {"width": 320, "height": 180},
  "spectral": {"range": [380, 720], "bins": 16, "sampling": "jittered"},
  "render": {"integrator": "path", "spp": $spp, "max_depth": 8, "seed": 1},
  "background": {"illuminant": "D65", "scale": 0.2},
  "materials": {
    "glass": {"type": "dielectric", "ior": $ior},
    "board": {"type": "checker", "even": {"rgb": [0.85, 0.85, 0.82]}, "odd": {"rgb": [0.08, 0.08, 0.1]}, "size": 0.25}
  },
  "shapes": [
    {"type": "sphere", "center": [0, 0.75, 0], "radius": 0.75, "material": "glass"},
    {"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "board"}
  ],
  "lights": [{"type": "point", "position": [-2, 4, 3], "spectrum": {"illuminant": "D65"}, "scale": 40}]
}
JSON
done

: > "$work/rows"
for integrator in path whitted hybrid; do
    for b in "${!binaries[@]}"; do  # build and cache the kernels
        for glass in dispersed shared; do
            "${binaries[$b]}" render "$work/$glass.json" --integrator "$integrator" --spp 1 -q -o "$work/warm.exr" \
                --kernel-cache "$work/kc-$b" > /dev/null
        done
    done
    for i in $(seq "$runs"); do
        for b in "${!binaries[@]}"; do
            for glass in dispersed shared; do
                "${binaries[$b]}" render "$work/$glass.json" --integrator "$integrator" -q -o "$work/out.exr" \
                    --kernel-cache "$work/kc-$b" --stats "$work/s.json" > /dev/null
                echo "$integrator ${names[$b]} $glass $(stat "$work/s.json" render_seconds)" >> "$work/rows"
            done
        done
    done
done
python3 - "$work/rows" "$spp" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
spp = int(sys.argv[2])
med = {}
for r in rows:
    med.setdefault(tuple(r[:3]), []).append(float(r[3]))
med = {k: statistics.median(v) for k, v in med.items()}
print(f"{'integrator':<10} {'binary':<7} {'shared ms/spp':>14} {'dispersed ms/spp':>17} {'dispersed/shared':>17}")
for integrator in ("path", "whitted", "hybrid"):
    for binary in ("before", "after"):
        if (integrator, binary, "shared") not in med:
            continue
        s, d = med[(integrator, binary, "shared")], med[(integrator, binary, "dispersed")]
        print(f"{integrator:<10} {binary:<7} {1000 * s / spp:>14.2f} {1000 * d / spp:>17.2f} {d / s:>16.2f}x")
PY
