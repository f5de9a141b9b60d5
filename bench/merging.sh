#!/usr/bin/env bash
# Photon merging (hybrid's L S+ ... D S+ E part, and the sppm comparison integrator), at 320x180:
#  1. photons and visible points per second on mirror-spectrum, caustic, newton-prism and
#     glass-of-water, and the render seconds per sample with merging and with "merging": "off"
#     (RUNS renders interleaved, medians);
#  2. the caustic at equal time (TIME seconds each): hybrid with merging against hybrid without it,
#     the image's mean luminance (merging adds the caustic seen through the lens) and the error;
#  3. the bias of merging's radius, on bench/merging-screen.json (a beam turned by a mirror onto a
#     screen, seen directly): sppm against hybrid (whose light tracer links the same light to the
#     camera, unbiased) beside the lit patch's edge, where the radius blurs light across it, and in
#     the patch's middle, where it cannot, after 1, 8, 64 and 512 passes (SEEDS seeds each).
#
#   bench/merging.sh [BUILD [BEFORE_BINARY]]   (a before binary: section 1 measures both, interleaved)
# Environment: RUNS (5), TIME (10), SEEDS (4), SECTIONS ("1 2 3").
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-build}
source "$top/bench/common.sh"
choose_binaries "$top" "$build" ${2:+"$2"}
sections_from "1 2 3"
start_bench merging
bin=${binaries[${#binaries[@]} - 1]}  # sections 2 and 3: the build's own
size=(--width 320 --height 180)
# A copy of a scene with "merging": "off", beside the original (its meshes resolve from scenes/).
merging_off() { python3 -c "
import json, sys
d = json.load(open(sys.argv[1])); d['render']['merging'] = 'off'; json.dump(d, open(sys.argv[2], 'w'))" "$1" "$2"; }

if want 1; then
    echo
    echo "1. merging's throughput and cost, ${RUNS:-5} interleaved renders at equal samples (medians)"
    printf '%-16s %-7s %6s %14s %14s %12s %12s %8s\n' scene binary spp photons/s "visible pts/s" "ms/spp on" "ms/spp off" "on/off"
    for name in mirror-spectrum caustic newton-prism glass-of-water; do
        merging_off "$top/scenes/$name.json" "$top/scenes/.bench-$name-off.json"
        n=32
        for i in "${!binaries[@]}"; do for v in on off; do : > "$work/$name-$i-$v"; done; done
        for run in $(seq "${RUNS:-5}"); do
            for i in "${!binaries[@]}"; do
                for v in on off; do
                    scene="$top/scenes/$name.json"
                    [ $v = off ] && scene="$top/scenes/.bench-$name-off.json"
                    "${binaries[$i]}" render "$scene" "${size[@]}" --spp $n --time 0 --target-error 0 -o "$work/o.exr" \
                        --kernel-cache "$work/kc-$i" --stats "$work/s.json" > /dev/null 2>&1
                    python3 -c "
import json, sys
s = json.load(open(sys.argv[1])); t = s['render_seconds']
print(1e3 * t / s['samples_per_pixel'], s['photons'] / t, s['visible_points'] / t)" "$work/s.json" >> "$work/$name-$i-$v"
                done
            done
        done
        rm -f "$top/scenes/.bench-$name-off.json"
        for i in "${!binaries[@]}"; do
            on=$(cut -d' ' -f1 "$work/$name-$i-on" | median); off=$(cut -d' ' -f1 "$work/$name-$i-off" | median)
            photons=$(cut -d' ' -f2 "$work/$name-$i-on" | median); points=$(cut -d' ' -f3 "$work/$name-$i-on" | median)
            printf '%-16s %-7s %6d %14.3g %14.3g %12.2f %12.2f %8.2f\n' "$name" "${names[$i]}" $n "$photons" "$points" "$on" \
                "$off" "$(python3 -c "print($on / $off)")"
        done
    done
fi

if want 2; then
    echo
    echo "2. caustic at equal time (${TIME:-10} s each): hybrid with and without merging"
    merging_off "$top/scenes/caustic.json" "$top/scenes/.bench-caustic-off.json"
    printf '%-10s %6s %12s %10s\n' merging spp "mean G" error
    for v in on off; do
        scene="$top/scenes/caustic.json"
        [ $v = off ] && scene="$top/scenes/.bench-caustic-off.json"
        "$bin" render "$scene" "${size[@]}" --spp 1000000 --time "${TIME:-10}" --target-error 0 -o "$work/c-$v.exr" \
            --kernel-cache "$work/kc" --stats "$work/c.json" > /dev/null 2>&1
        y=$(oiiotool "$work/c-$v.exr" --printstats 2>/dev/null | sed -n 's/.*Stats Avg: *\([^ ]*\) \([^ ]*\) .*/\2/p' | head -1)
        printf '%-10s %6d %12s %9.2f%%\n' $v "$(stat "$work/c.json" samples_per_pixel)" "$y" \
            "$(python3 -c "print(100 * $(stat "$work/c.json" relative_error))")"
    done
    rm -f "$top/scenes/.bench-caustic-off.json"
fi

if want 3; then
    echo
    echo "3. merging's bias against the radius on bench/merging-screen.json, sppm against hybrid (whose light tracer"
    echo "   links the same light, unbiased), ${SEEDS:-4} seeds, mean +- standard error: the two columns on each side of the lit"
    echo "   patch's edge, (sppm - hybrid) / the patch's middle, where the radius blurs light across; and sppm / hybrid in the middle"
    printf '%8s %14s %22s %22s %22s\n' passes "last radius px" "inside the edge" "outside the edge" "middle"
    for n in 1 8 64 512; do
        : > "$work/ratios"
        for seed in $(seq "${SEEDS:-4}"); do
            for integrator in hybrid sppm; do
                "$bin" render "$top/bench/merging-screen.json" --integrator $integrator --seed "$seed" --spp $n --time 0 \
                    -o "$work/$integrator.exr" --kernel-cache "$work/kc" > /dev/null 2>&1
            done
            # Rows 40..55 of 96; the edge (z = 0.15 on the screen) falls between columns 79 and 80.
            python3 - "$work" >> "$work/ratios" <<'PY'
import subprocess, sys
def mean(path, x, w):
    out = subprocess.run(["oiiotool", path, "--crop", f"{w}x16+{x}+40", "--printstats"], capture_output=True, text=True).stdout
    for line in out.splitlines():
        if "Stats Avg" in line:
            v = [float(t) for t in line.split(":")[1].split()[:3]]
            return sum(v) / 3
w = sys.argv[1]
level = mean(f"{w}/hybrid.exr", 40, 16)
inside = (mean(f"{w}/sppm.exr", 78, 2) - mean(f"{w}/hybrid.exr", 78, 2)) / level
outside = (mean(f"{w}/sppm.exr", 80, 2) - mean(f"{w}/hybrid.exr", 80, 2)) / level
print(inside, outside, mean(f"{w}/sppm.exr", 40, 16) / level)
PY
        done
        python3 - "$work/ratios" $n <<'PY'
import math, statistics, sys
rows = [list(map(float, l.split())) for l in open(sys.argv[1])]
n = int(sys.argv[2])
lg = math.lgamma
radius = 2 * math.exp(0.5 * (lg(n + 2 / 3) - lg(1 + 2 / 3) - lg(n + 1)))
def fmt(vals):
    m = statistics.mean(vals)
    e = statistics.stdev(vals) / math.sqrt(len(vals)) if len(vals) > 1 else float("nan")
    return f"{m:+.4f} +- {e:.4f}"
print(f"{n:8d} {radius:14.3f} {fmt([r[0] for r in rows]):>22} {fmt([r[1] for r in rows]):>22} {fmt([r[2] for r in rows]):>22}")
PY
    done
fi
