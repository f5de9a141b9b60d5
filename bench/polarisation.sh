#!/usr/bin/env bash
# What tracking polarisation costs and changes (docs/performance.md and docs/numerics.md,
# "Polarisation"), at 320x180:
#  1. render seconds with --polarisation off and on at equal samples, RUNS renders interleaved,
#     medians, and their ratio, on newton-prism, the rainbow, prism-view, dispersion-spheres and
#     diamond;
#  2. (newton-prism and the rainbow)
#     how much the unpolarised approximation was off: the image's mean luminance with
#     polarisation over without, and the compare command's relative error between the two, each
#     beside the same figure between two seeds without it (the noise floor at those samples);
#  3. what polarised output (--spectral --polarised: S1..S3 measured too) costs over polarisation
#     on, at equal samples, on newton-prism, rainbow-polariser, prism-view and diamond.
#
#   bench/polarisation.sh [BUILD]
# Environment: RUNS (5); SECTIONS ("1 2 3": which to run).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-build}
source "$top/bench/common.sh"
choose_binaries "$top" "$build"
runs=${RUNS:-5}
sections_from "1 2 3"
start_bench polarisation
bin=${binaries[0]}

declare -A spp=([newton-prism]=64 [rainbow]=16 [rainbow-polariser]=16 [prism-view]=4 [dispersion-spheres]=4 [diamond]=4)
# The flags of each mode: polarisation off, on, and on with the polarised output (S0..S3 per bin).
declare -A flags=([off]="--polarisation off" [on]="--polarisation on" [polarised]="--spectral --polarised")

# time_modes SCENE MODE_A MODE_B: one table row, the median render seconds of each mode
# (interleaved, after a warm-up of each) and B over A.
time_modes() {
    local scene=$1 a=$2 b=$3
    args=("$top/scenes/$scene.json" --width 320 --height 180 --spp "${spp[$scene]}" --time 0 --target-error 0 -q
          --kernel-cache "$work/kc")
    for mode in "$a" "$b"; do "$bin" render "${args[@]}" ${flags[$mode]} -o "$work/warm.exr" > /dev/null; done
    : > "$work/rows"
    for i in $(seq "$runs"); do
        for mode in "$a" "$b"; do
            "$bin" render "${args[@]}" ${flags[$mode]} -o "$work/o.exr" --stats "$work/s.json" > /dev/null
            echo "$mode $(stat "$work/s.json" render_seconds)" >> "$work/rows"
        done
    done
    ta=$(awk -v m="$a" '$1 == m {print $2}' "$work/rows" | median)
    tb=$(awk -v m="$b" '$1 == m {print $2}' "$work/rows" | median)
    printf '%-20s %6s %12.3f %12.3f %8.2f\n' "$scene" "${spp[$scene]}" "$ta" "$tb" "$(echo "$tb / $ta" | bc -l)"
}

if want 1; then
echo "1. render seconds at equal samples (medians of $runs, interleaved)"
printf '%-20s %6s %12s %12s %8s\n' scene spp off on on/off
for scene in newton-prism rainbow prism-view dispersion-spheres diamond; do time_modes "$scene" off on; done
fi

if want 2; then
echo
echo "2. the image with polarisation against without (320x180, 16x the samples above)"
printf '%-14s %10s %18s %18s %18s\n' scene "Y on/off" "Y seed 2/seed 1" "rel. error on/off" "noise (2 seeds)"
for scene in newton-prism rainbow; do
    args=("$top/scenes/$scene.json" --width 320 --height 180 --spp $((16 * ${spp[$scene]})) --time 0 --target-error 0 -q
          --kernel-cache "$work/kc")
    "$bin" render "${args[@]}" --polarisation off -o "$work/off.exr" > /dev/null
    "$bin" render "${args[@]}" --polarisation off --seed 2 -o "$work/off2.exr" > /dev/null
    "$bin" render "${args[@]}" --polarisation on -o "$work/on.exr" > /dev/null
    # Y of the mean ACEScg pixel (the AP1 to XYZ matrix's middle row).
    luminance() { oiiotool "$1" --ch R,G,B --printstats 2>/dev/null |
                  awk '/Stats Avg/ {printf "%.9g\n", 0.2722287 * $3 + 0.6740818 * $4 + 0.0536895 * $5}'; }
    ratio=$(echo "$(luminance "$work/on.exr") / $(luminance "$work/off.exr")" | bc -l)
    seeds=$(echo "$(luminance "$work/off2.exr") / $(luminance "$work/off.exr")" | bc -l)
    diff=$("$bin" compare "$work/on.exr" "$work/off.exr" --json | python3 -c "import json,sys; print(json.load(sys.stdin)['relative_error'])")
    noise=$("$bin" compare "$work/off2.exr" "$work/off.exr" --json | python3 -c "import json,sys; print(json.load(sys.stdin)['relative_error'])")
    printf '%-14s %10.4f %18.4f %18.4f %18.4f\n' "$scene" "$ratio" "$seeds" "$diff" "$noise"
done
fi

if want 3; then
echo
echo "3. polarised output over polarisation on, render seconds at equal samples (medians of $runs, interleaved)"
printf '%-20s %6s %12s %12s %8s\n' scene spp on polarised polarised/on
for scene in newton-prism rainbow-polariser prism-view diamond; do time_modes "$scene" on polarised; done
fi
