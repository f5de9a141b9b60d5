#!/usr/bin/env bash
# Dispersion packets, measured (docs/performance.md, "Dispersion packets"):
#  1. against the commit before them (built here in a temporary worktree): prism-view,
#     dispersion-spheres and newton-prism at their defaults, both binaries interleaved, medians
#     of RUNS renders; the time to the same estimated error is t * error^2 (error ~ 1/sqrt(t)),
#     and newton-prism's light tracer particles per second;
#  2. against the hero-wavelength baseline (--dispersion hero) at equal render time: relMSE
#     against a long reference over the pixels that see a dispersive object (the mask from
#     bench/dispersive_mask.py) and over the whole image, medians over RUNS seeds.
#
#   bench/dispersion.sh [BUILD] [BEFORE]      (defaults: build, 8386141)
# Environment: RUNS (5), REF_SPP (256).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-build}
before=${2:-8386141}
runs=${RUNS:-5}
ref_spp=${REF_SPP:-256}
new="$top/$build/spectrace"
work=$(mktemp -d /tmp/spectrace-dispersion.XXXXXX)
cleanup() {
    git -C "$top" worktree remove --force "$work/src" > /dev/null 2>&1 || true
    rm -rf "$work"
}
trap cleanup EXIT
export POCL_CACHE_DIR="$work/pocl-cache"
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), $(nproc) cores; $(date -u +%F)"

echo "building $before in a temporary worktree ..."
git -C "$top" worktree add --detach "$work/src" "$before" > /dev/null 2>&1
cmake -S "$work/src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log" 2>&1
cmake --build "$work/build" -j2 --target spectrace > "$work/build.log" 2>&1
old="$work/build/spectrace"
source "$top/bench/common.sh"  # stat


echo
echo "1. before ($before) and after, scene defaults, medians of $runs interleaved renders"
printf '%-20s %10s %10s %9s %11s %11s %16s\n' scene "before s" "after s" speed-up "err before" "err after" "time-to-error x"
for scene in prism-view dispersion-spheres newton-prism; do
    file="$top/scenes/$scene.json"
    for bin in old new; do  # build and cache the kernels
        "${!bin}" render "$file" --spp 1 -q -o "$work/warm.exr" --kernel-cache "$work/kc-$bin" > /dev/null
    done
    : > "$work/$scene.times"
    for i in $(seq "$runs"); do
        for bin in old new; do
            "${!bin}" render "$file" -q -o "$work/$scene-$bin.exr" --kernel-cache "$work/kc-$bin" --stats "$work/s.json" > /dev/null
            echo "$bin $(stat "$work/s.json" render_seconds) $(stat "$work/s.json" relative_error) $(stat "$work/s.json" width) $(stat "$work/s.json" height) $(stat "$work/s.json" samples_per_pixel)" >> "$work/$scene.times"
        done
    done
    python3 - "$work/$scene.times" "$scene" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
med = {b: statistics.median(float(r[1]) for r in rows if r[0] == b) for b in ("old", "new")}
err = {b: statistics.median(float(r[2]) for r in rows if r[0] == b) for b in ("old", "new")}
w, h, spp = (int(x) for x in rows[0][3:6])
tte = med["old"] * err["old"] ** 2 / (med["new"] * err["new"] ** 2)
print(f"{sys.argv[2]:<20} {med['old']:>10.3f} {med['new']:>10.3f} {med['old'] / med['new']:>8.2f}x "
      f"{100 * err['old']:>10.3f}% {100 * err['new']:>10.3f}% {tte:>15.2f}x")
if sys.argv[2] == "newton-prism":
    particles = w * h * spp
    print(f"  newton-prism light tracer: {particles / med['old'] / 1e6:.3f} M particles/s before, "
          f"{particles / med['new'] / 1e6:.3f} M particles/s after ({med['old'] / med['new']:.2f}x), "
          f"error per particle {err['old']:.5f} / {err['new']:.5f} at {particles} particles")
PY
done

echo
echo "2. packets against the hero baseline at equal render time (relMSE against $ref_spp spp, medians of $runs seeds)"
printf '%-20s %-10s %12s %12s %12s %12s\n' scene pixels "packets" "hero" "hero/packets" "(per second)"
for spec in "prism-view 320 180" "dispersion-spheres 280 158"; do
    read -r scene width height <<< "$spec"
    file="$top/scenes/$scene.json"
    size=(--width "$width" --height "$height")
    "$new" render "$file" "${size[@]}" --spp "$ref_spp" --seed 999 -q -o "$work/ref.exr" --kernel-cache "$work/kc-new" > /dev/null
    python3 "$top/bench/dispersive_mask.py" "$file" "$work/mask-scene.json"  # (these scenes name no mesh files)
    "$new" render "$work/mask-scene.json" "${size[@]}" -q -o "$work/mask.exr" --kernel-cache "$work/kc-new" > /dev/null
    : > "$work/hero.rows"
    for seed in $(seq "$runs"); do
        "$new" render "$file" "${size[@]}" --seed "$seed" -q -o "$work/p.exr" --kernel-cache "$work/kc-new" --stats "$work/p.json" > /dev/null
        t=$(stat "$work/p.json" render_seconds)
        "$new" render "$file" "${size[@]}" --seed "$seed" --dispersion hero --spp 4096 --time "$t" -q -o "$work/h.exr" \
            --kernel-cache "$work/kc-new" --stats "$work/h.json" > /dev/null
        th=$(stat "$work/h.json" render_seconds)
        for m in mask whole; do
            mask=()
            [ "$m" = mask ] && mask=(--mask "$work/mask.exr")
            rp=$("$new" compare "$work/p.exr" "$work/ref.exr" "${mask[@]}" --json | python3 -c "import json,sys; d=json.load(sys.stdin); print(d['relmse'], d['pixels'])")
            rh=$("$new" compare "$work/h.exr" "$work/ref.exr" "${mask[@]}" --json | python3 -c "import json,sys; print(json.load(sys.stdin)['relmse'])")
            echo "$m $rp $rh $t $th" >> "$work/hero.rows"
        done
    done
    python3 - "$work/hero.rows" "$scene" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
for m in ("mask", "whole"):
    r = [x for x in rows if x[0] == m]
    p = statistics.median(float(x[1]) for x in r)
    h = statistics.median(float(x[3]) for x in r)
    # relMSE x seconds: the efficiency, so that unequal times (a pass is indivisible) compare fairly
    pe = statistics.median(float(x[1]) * float(x[4]) for x in r)
    he = statistics.median(float(x[3]) * float(x[5]) for x in r)
    label = f"{'dispersive' if m == 'mask' else 'all'} ({r[0][2]})"
    print(f"{sys.argv[2]:<20} {label:<10} {p:>12.3e} {h:>12.3e} {h / p:>11.2f}x {he / pe:>11.2f}x")
print(f"  render seconds: packets {statistics.median(float(x[4]) for x in rows):.3f}, hero {statistics.median(float(x[5]) for x in rows):.3f}")
PY
done
