#!/usr/bin/env bash
# Adaptive sampling against uniform sampling (docs/convergence.md, "Adaptive sampling"): the same
# --target-error reached with and without --no-adaptive, seconds and true error against a long
# reference, medians of RUNS seeds, both modes interleaved in one run.
#   bench/adaptive.sh [BUILD]        Environment: RUNS (3), TARGET (0.02).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-build}
runs=${RUNS:-3}
target=${TARGET:-0.02}
bin="$top/$build/spectrace"
work=$(mktemp -d /tmp/spectrace-adaptive.XXXXXX)
trap 'rm -rf "$work"' EXIT
export POCL_CACHE_DIR="$top/$build/pocl-cache"
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), $(nproc) cores; $(date -u +%F); target $target"
printf '%-30s %-10s %9s %12s %10s %10s\n' scene mode seconds "mean spp" estimated true
for spec in "cornell-spectral 64 64 16384" "prism-view 320 180 1024"; do
    read -r scene width height ref_spp <<< "$spec"
    size=(--width "$width" --height "$height")
    "$bin" render "$top/scenes/$scene.json" "${size[@]}" --spp "$ref_spp" --seed 999 -q -o "$work/ref.exr" > /dev/null
    : > "$work/rows"
    for seed in $(seq "$runs"); do
        for mode in adaptive uniform; do
            flag=()
            [ "$mode" = uniform ] && flag=(--no-adaptive)
            "$bin" render "$top/scenes/$scene.json" "${size[@]}" --seed "$seed" --target-error "$target" "${flag[@]}" -q \
                -o "$work/r.exr" --stats "$work/r.json" > /dev/null
            true_error=$("$bin" compare "$work/r.exr" "$work/ref.exr" --json | python3 -c "import json,sys; print(json.load(sys.stdin)['error'])")
            python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(sys.argv[2], d['render_seconds'], d['mean_samples_per_pixel'], d['relative_error'], sys.argv[3])" \
                "$work/r.json" "$mode" "$true_error" >> "$work/rows"
        done
    done
    python3 - "$work/rows" "$scene ${width}x${height}" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
med = {}
for mode in ("adaptive", "uniform"):
    r = [[float(x) for x in row[1:]] for row in rows if row[0] == mode]
    med[mode] = [statistics.median(c) for c in zip(*r)]
    s, spp, est, true = med[mode]
    print(f"{sys.argv[2]:<30} {mode:<10} {s:>9.2f} {spp:>12.1f} {100 * est:>9.2f}% {100 * true:>9.2f}%")
print(f"  adaptive reaches the target {med['uniform'][0] / med['adaptive'][0]:.2f}x sooner")
PY
done
