#!/usr/bin/env bash
# Where a render's time goes: samples the whole `spectrace render` process with perf and sums
# the kernel functions by what they do (intersection, light sampling, scattering and shading,
# the path loop and surface records, camera rays and accumulation, the host): CPU seconds (perf
# samples at 1999 Hz) and shares of all samples; kernel build excluded (built and cached first).
#   tools/profile.sh SCENE [BINARY (default build/spectrace)] [render options ...]
# Needs perf (linux-perf) and perf_event_paranoid <= 2.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
scene=$1
binary=${2:-$top/build/spectrace}
shift $(($# >= 2 ? 2 : 1))
work=$(mktemp -d /tmp/spectrace-profile.XXXXXX)
trap 'rm -rf "$work"' EXIT
export POCL_CACHE_DIR="$work/pocl"
args=(render "$scene" --target-error 0 --time 0 -q -o "$work/out.exr" --kernel-cache "$work/kc" "$@")
"$binary" "${args[@]}" > /dev/null 2>&1
perf record -q -o "$work/perf.data" -F 1999 -- "$binary" "${args[@]}" > /dev/null 2>&1
perf report -i "$work/perf.data" --no-children -n --sort symbol --stdio 2> /dev/null | python3 -c '
import re, sys
groups = [
    ("intersection", r"intersect|enter_children|block_distances|push_children|occluded|hit_box|ray_shear|nearest_lane|in_shape_block"),
    ("light sampling (next-event estimation)", r"emitter|point_light|light_arriving|beam|spot|cone_factor|visibility|segment_to|found_emission"),
    ("scattering and shading", r"scatter|shade|bsdf|fresnel|dielectric|mirror|phong|lambert|glossy|checker|sample_cosine|sample_phong|__pocl_e|_cl_|argReduction|powr|onb"),
    ("path loop and surface records", r"path_step|whitted_step|next_surface|surface_at|surface_point|leave_surface|take_shape_hit|roulette|branch|offset_ray|_workgroup|packet"),
    ("camera rays, accumulation, batches", r"camera_ray|accumulate|add_to_batch|splat|work_item|drop_nonfinite|connect_camera"),
    ("host (build, estimate, resolve, I/O)", r"spectrace::|std::|Imf|OpenImageIO|OCIO|lookup|mem|malloc|free|pthread|pocl|_dl_|page_fault|str|clear_page|exc_|syscall|^0x"),
]
totals = {g: 0 for g, _ in groups + [("other", "")]}
others = {}
for line in sys.stdin:
    m = re.match(r"\s*[\d.]+%\s+(\d+)\s+\[[.k]\]\s+(.+?)\s*$", line)
    if not m:
        continue
    n, sym = int(m.group(1)), re.split(r"\s{2,}", m.group(2))[0]
    for g, pattern in groups:
        if re.search(pattern, sym):
            totals[g] += n
            break
    else:
        totals["other"] += n
        others[sym] = others.get(sym, 0) + n
all_samples = sum(totals.values())
print("%-42s %8s %7s" % ("part", "CPU s", "share"))
for g, n in totals.items():
    print("%-42s %8.2f %6.1f %%" % (g, n / 1999.0, 100.0 * n / all_samples))
print("largest of other: " + ", ".join(s for s, _ in sorted(others.items(), key=lambda kv: -kv[1])[:5]))
'
