#!/usr/bin/env bash
# Cost per sample of two binaries on the same scenes: each scene at a fixed size and sample count
# (no time budget or target), the median of RUNS renders' seconds per sample each, and their
# ratio (after / before). Kernels are built and cached before timing.
#
#   bench/sample_cost.sh BEFORE_BINARY [BUILD]
# Environment: RUNS (5), SPP (32), WIDTH (240), HEIGHT (136), SCENES (lambert-d65 phong-spheres
# newton-prism dispersion-spheres cornell-spectral), SIDE_BY_SIDE (0). By default the two binaries
# take turns on the whole machine; with SIDE_BY_SIDE=1 they run at once on one core each (one
# PoCL thread, cores swapped every run), so that the machine's other load falls on both alike:
# on this shared machine the same binary's time moves by 20-50 % from run to run, which takes
# turns cannot separate from a 10 % difference. The ratio's range over the runs is printed too.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
source "$top/bench/common.sh"
choose_binaries "$top" "${2:-build}" "$1"
runs=${RUNS:-5}
side=${SIDE_BY_SIDE:-0}
scenes=${SCENES:-"lambert-d65 phong-spheres newton-prism dispersion-spheres cornell-spectral"}
start_bench sample-cost
[ "$side" = 1 ] && export POCL_MAX_PTHREAD_COUNT=1
size=(--spp "${SPP:-32}" --width "${WIDTH:-240}" --height "${HEIGHT:-136}" --target-error 0 --time 0 -q)
render() {  # binary index, core ('' for the whole machine), stats file
    local pin=()
    [ -n "$2" ] && pin=(taskset -c "$2")
    "${pin[@]}" "${binaries[$1]}" render "$path" "${size[@]}" -o "$work/$1.exr" --kernel-cache "$work/kc-$1" \
        --stats "$3" > /dev/null 2>&1
}
per_sample() { python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print(s['render_seconds'] / s['samples_per_pixel'])" "$1"; }
: > "$work/rows"
for scene in $scenes; do
    path="$top/scenes/$scene.json"
    for b in "${!binaries[@]}"; do render "$b" "" "$work/warm.json"; done
    for run in $(seq "$runs"); do
        if [ "$side" = 1 ]; then
            render 0 $((run % 2)) "$work/s0.json" &
            render 1 $((1 - run % 2)) "$work/s1.json" &
            wait
        else
            render 0 "" "$work/s0.json"
            render 1 "" "$work/s1.json"
        fi
        echo "$scene $(per_sample "$work/s0.json") $(per_sample "$work/s1.json")" >> "$work/rows"
    done
done
python3 - "$work/rows" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
print(f"{'scene':<20} {'before ms/spp':>14} {'after ms/spp':>13} {'after/before':>13} {'range':>14}")
for scene in dict.fromkeys(r[0] for r in rows):
    b = [float(r[1]) for r in rows if r[0] == scene]
    a = [float(r[2]) for r in rows if r[0] == scene]
    ratio = [y / x for x, y in zip(b, a)]
    print(f"{scene:<20} {1e3 * statistics.median(b):>14.2f} {1e3 * statistics.median(a):>13.2f} "
          f"{statistics.median(ratio):>13.3f} {min(ratio):>6.3f}-{max(ratio):.3f}")
PY
