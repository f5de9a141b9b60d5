#!/usr/bin/env bash
# Cost per sample of two binaries on the same scenes: each scene at a fixed size and sample count
# (no time budget or target), both binaries interleaved, the median of RUNS renders' seconds per
# sample each, and their ratio (after / before). Kernels are built and cached before timing.
#
#   bench/sample_cost.sh BEFORE_BINARY [BUILD]
# Environment: RUNS (5), SPP (32), WIDTH (240), HEIGHT (136), SCENES (lambert-d65 phong-spheres
# newton-prism dispersion-spheres cornell-spectral).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
source "$top/bench/common.sh"
choose_binaries "$top" "${2:-build}" "$1"
runs=${RUNS:-5}
scenes=${SCENES:-"lambert-d65 phong-spheres newton-prism dispersion-spheres cornell-spectral"}
start_bench sample-cost
size=(--spp "${SPP:-32}" --width "${WIDTH:-240}" --height "${HEIGHT:-136}" --target-error 0 --time 0 -q)
: > "$work/rows"
for scene in $scenes; do
    path="$top/scenes/$scene.json"
    for b in "${!binaries[@]}"; do
        "${binaries[$b]}" render "$path" "${size[@]}" -o "$work/a.exr" --kernel-cache "$work/kc-$b" > /dev/null 2>&1
    done
    for run in $(seq "$runs"); do
        for b in "${!binaries[@]}"; do
            "${binaries[$b]}" render "$path" "${size[@]}" -o "$work/a.exr" --kernel-cache "$work/kc-$b" --stats "$work/s.json" \
                > /dev/null 2>&1
            python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print(sys.argv[2], sys.argv[3], s['render_seconds'] / s['samples_per_pixel'])" \
                "$work/s.json" "$scene" "${names[$b]}" >> "$work/rows"
        done
    done
done
python3 - "$work/rows" <<'PY'
import statistics, sys
rows = {}
for line in open(sys.argv[1]):
    scene, binary, t = line.split()
    rows.setdefault(scene, {}).setdefault(binary, []).append(float(t))
print(f"{'scene':<20} {'before ms/spp':>14} {'after ms/spp':>13} {'after/before':>13}")
for scene, v in rows.items():
    b, a = statistics.median(v["before"]), statistics.median(v["after"])
    print(f"{scene:<20} {1e3 * b:>14.2f} {1e3 * a:>13.2f} {a / b:>13.3f}")
PY
