#!/usr/bin/env bash
# True error at 16 and 64 spp, measured against one long reference per scene with the estimate's
# own definition (`spectrace compare`, host/render/error_estimate.h), rms over SEEDS seeds, for
# one binary or two (BEFORE, e.g. a build of an older commit) in the same run; with the mean of
# the estimated over the true error (calibration) and its spread over the seeds (standard
# deviation of the per-seed ratio).
#
#   bench/true_error.sh [BUILD] [BEFORE_BINARY]
# Environment: SEEDS (4), REF_SPP (2048), SCENES (lambert-d65 phong-spheres newton-prism
# dispersion-spheres cornell-spectral), WIDTH (240), HEIGHT (136), SPPS (16 64).
# The calibration set of #23: SCENES="lambert-d65 laser-prism newton-prism cornell-spectral
# dispersion-spheres caustic rainbow diamond" SEEDS=8.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-build}
source "$top/bench/common.sh"
choose_binaries "$top" "$build" "${@:2}"
after=${binaries[-1]}
seeds=${SEEDS:-4}
ref_spp=${REF_SPP:-2048}
scenes=${SCENES:-"lambert-d65 phong-spheres newton-prism dispersion-spheres cornell-spectral"}
width=${WIDTH:-240}
height=${HEIGHT:-136}
start_bench true-error
size=(--width "$width" --height "$height" --target-error 0 --time 0 -q)
: > "$work/rows"
for scene in $scenes; do
    path="$top/scenes/$scene.json"
    "$after" render "$path" "${size[@]}" --spp "$ref_spp" --seed 1000 -o "$work/ref.exr" --kernel-cache "$work/kc" > /dev/null
    for spp in ${SPPS:-16 64}; do
        for b in "${!binaries[@]}"; do
            for seed in $(seq "$seeds"); do
                "${binaries[$b]}" render "$path" "${size[@]}" --spp "$spp" --seed "$seed" -o "$work/a.exr" \
                    --stats "$work/s.json" --kernel-cache "$work/kc-$b" > /dev/null
                true_error=$("$after" compare "$work/a.exr" "$work/ref.exr" --json |
                             python3 -c "import json,sys; print(json.load(sys.stdin)['error'])")
                estimate=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['relative_error'])" "$work/s.json")
                echo "$scene $spp ${names[$b]} $true_error $estimate" >> "$work/rows"
            done
        done
    done
done
python3 - "$work/rows" <<'PY'
import math, sys
rows = {}
for line in open(sys.argv[1]):
    scene, spp, binary, t, e = line.split()
    rows.setdefault((scene, int(spp), binary), []).append((float(t), float(e)))
print(f"{'scene':<20} {'spp':>4} {'binary':<7} {'true error (rms)':>17} {'estimated/true':>15} {'spread':>7}")
for (scene, spp, binary), v in rows.items():
    rms = math.sqrt(sum(t * t for t, _ in v) / len(v))
    ratios = [e / t for t, e in v]
    ratio = sum(ratios) / len(ratios)
    spread = math.sqrt(sum((r - ratio) ** 2 for r in ratios) / max(1, len(ratios) - 1))
    print(f"{scene:<20} {spp:>4} {binary:<7} {100 * rms:>16.3f}% {ratio:>15.2f} {spread:>7.2f}")
PY
