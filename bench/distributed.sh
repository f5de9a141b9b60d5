#!/usr/bin/env bash
# The split render's overheads (docs/distributed.md): a shard's cost beyond its samples (process,
# scene load, kernel build and warm-up, the film write), and the merge's time and peak memory for
# 2, 8 and 64 films. The films are copies of one real shard film with their sample ranges
# rewritten, so only the merge is timed. Usage: bench/distributed.sh [build] [work dir]
set -euo pipefail
build=$(realpath "${1:-build}") work=$(realpath -m "${2:-/tmp/spectrace-distributed}")
top=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$work"
export POCL_CACHE_DIR="$work/pocl"
spectrace="$build/spectrace"
scene="$top/scenes/prism-view.json"
echo "CPU: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//'), $(nproc) cores, $(date -u +%F)"
seconds() { /usr/bin/time -f "%e %M" "$@" 2>&1 > /dev/null | tail -1; }
# A shard's overhead: the whole process against the render time it reports.
for size in "480 270" "1920 1080"; do
  set -- $size
  "$spectrace" render "$scene" --width "$1" --height "$2" --spp 1 --bins 64 -o "$work/warm.film" --shard 0/1 --quiet \
      --kernel-cache "$work/kc" > /dev/null
  out=$( { /usr/bin/time -f "%e" "$spectrace" render "$scene" --width "$1" --height "$2" --spp 4 --bins 64 --shard 0/1 \
      -o "$work/shard-$1.film" --kernel-cache "$work/kc" --stats "$work/shard-$1.json" --quiet > /dev/null; } 2>&1 | tail -1)
  python3 - "$work/shard-$1.json" "$out" "$1x$2" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
total = float(sys.argv[2])
print("shard %-9s 4 spp, 64 bins: process %.2f s, render %.2f s, overhead %.2f s (build and warm-up %.2f s)" % (
    sys.argv[3], total, s["render_seconds"], total - s["render_seconds"], s["kernel_build_seconds"]))
PY
done
# Merges of copies of the 1080p film (and of a 960x540 one for 64 parts: 64 1080p films would
# need 97 GB of disk).
python3 - "$work" <<'PY'
import json, os, sys
work = sys.argv[1]
def copies(src, n, prefix):
    data = open(src, "rb").read()
    magic_end = data.index(b"\n") + 1
    header_end = data.index(b"\n", magic_end)
    header = json.loads(data[magic_end:header_end])
    for k in range(n):
        header["ranges"] = [[k * 4, 4]]
        header["planned_samples"] = 4 * n
        with open("%s-%d.film" % (prefix, k), "wb") as f:
            f.write(data[:magic_end] + json.dumps(header, separators=(",", ":")).encode() + data[header_end:])
copies(os.path.join(work, "shard-1920.film"), 8, os.path.join(work, "hd"))
PY
"$spectrace" render "$scene" --width 960 --height 540 --spp 4 --bins 64 --shard 0/1 -o "$work/shard-960.film" \
    --kernel-cache "$work/kc" --quiet > /dev/null
python3 - "$work" <<'PY'
import json, os, sys
work = sys.argv[1]
data = open(os.path.join(work, "shard-960.film"), "rb").read()
m = data.index(b"\n") + 1; h = data.index(b"\n", m); header = json.loads(data[m:h])
for k in range(64):
    header["ranges"] = [[k * 4, 4]]; header["planned_samples"] = 256
    open(os.path.join(work, "qhd-%d.film" % k), "wb").write(data[:m] + json.dumps(header, separators=(",", ":")).encode() + data[h:])
PY
size() { du -h "$1" | cut -f1; }
for n in 2 8; do
  parts=$(for k in $(seq 0 $((n - 1))); do echo "$work/hd-$k.film"; done)
  r=$(seconds "$spectrace" merge $parts -o "$work/merged.film")
  echo "merge $n films of 1920x1080, 64 bins ($(size "$work/hd-0.film") each): ${r% *} s, peak memory $(( ${r#* } / 1024 )) MiB"
done
parts=$(for k in $(seq 0 63); do echo "$work/qhd-$k.film"; done)
r=$(seconds "$spectrace" merge $parts -o "$work/merged.film")
echo "merge 64 films of 960x540, 64 bins ($(size "$work/qhd-0.film") each): ${r% *} s, peak memory $(( ${r#* } / 1024 )) MiB"
rm -f "$work"/hd-*.film "$work"/qhd-*.film "$work/merged.film"
