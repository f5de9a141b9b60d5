#!/usr/bin/env bash
# Intersection at the vector width (docs/performance.md, "Wide intersection"), against the commit
# before it, built here in a temporary worktree:
#  1. rays per second of the render loop on the 99k-triangle mesh and on phong-spheres
#     (spectrace_bench), both binaries interleaved, medians of RUNS runs, and per core;
#  2. milliseconds per sample on the shipped scenes, plain and dispersive, the two binaries side
#     by side on one core each (on this shared machine, one after the other drifts by +-25 %).
#     The images are bit-identical (tools/image-digests.sh), so the error at equal samples is the
#     same and the time to equal error changes by the same ratio.
#
#   bench/intersection.sh [BUILD] [BEFORE]      (defaults: build, 39b1904)
# BEFORE is a commit, or a build folder of it that has spectrace and bench/spectrace_bench.
# Environment: RUNS (5); SPP (16), WIDTH (240), HEIGHT (136) for part 2.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-build}
before=${2:-39b1904}
runs=${RUNS:-5}
source "$top/bench/common.sh"
start_bench intersection
cleanup() {
    git -C "$top" worktree remove --force "$work/src" > /dev/null 2>&1 || true
    rm -rf "$work"
}
trap cleanup EXIT

if [ -d "$before" ]; then
    old_build=$(cd "$before" && pwd)
else
    echo "building $before in a temporary worktree ..."
    git -C "$top" worktree add --detach "$work/src" "$before" > /dev/null 2>&1
    cmake -S "$work/src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log" 2>&1
    cmake --build "$work/build" -j2 --target spectrace spectrace_bench > "$work/build.log" 2>&1
    old_build="$work/build"
fi

echo
echo "1. render-loop rays per second (spectrace_bench, 640x400, 16 bins), medians of $runs interleaved runs of 5 repetitions"
: > "$work/rays"
for run in $(seq "$runs"); do
    for side in before after; do
        bin="$top/$build/bench/spectrace_bench"
        [ "$side" = before ] && bin="$old_build/bench/spectrace_bench"
        "$bin" --benchmark_filter='mesh_100k|phong_spheres_640x400_16bins' 2>/dev/null |
            sed 's/\x1b\[[0-9;]*m//g' | awk -v s="$side" '/manual_time_median/ {split($1, n, "/"); print s, n[1], $(NF-2)}' >> "$work/rays"
    done
done
python3 - "$work/rays" "$(nproc)" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
cores = int(sys.argv[2])
print(f"{'benchmark':<32} {'before Mrays/s':>15} {'after Mrays/s':>14} {'after/core':>11} {'speed-up':>9}")
for name in dict.fromkeys(r[1] for r in rows):
    b = statistics.median(float(r[2]) for r in rows if r[1] == name and r[0] == "before")
    a = statistics.median(float(r[2]) for r in rows if r[1] == name and r[0] == "after")
    print(f"{name:<32} {b:>15.2f} {a:>14.2f} {a / cores:>11.2f} {a / b:>8.2f}x")
PY

echo
echo "2. seconds per sample on the shipped scenes, both binaries side by side on one core each (swapped"
echo "   every run, so that the machine's other load falls on both alike), medians of $runs runs"
SIDE_BY_SIDE=1 RUNS=$runs SPP=${SPP:-16} \
    SCENES="cornell-spectral phong-spheres lambert-d65 dispersion-spheres prism-view newton-prism caustic diamond" \
    bash "$top/bench/sample_cost.sh" "$old_build/spectrace" "$build" | tail -n +2
