#!/usr/bin/env bash
# A scene's degree of linear polarisation as a picture: renders it with --spectral --polarised and
# writes sqrt(S1^2 + S2^2) / S0 of each pixel, every channel of each Stokes component summed (bins
# and lines alike), through OpenImageIO's viridis colour map: 0 (unpolarised) dark blue, 1 (fully
# polarised) yellow. Pixels where S0 is 0 are 0.
#   tools/polarisation-figure.sh SCENE OUT.png [render flags: --width, --spp, ...]
# Environment: BUILD (build).
set -euo pipefail
[[ $# -ge 2 ]] || { echo "usage: $0 SCENE OUT.png [render flags]" >&2; exit 2; }
scene=$1 out=$2
shift 2
top=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD:-build}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export POCL_CACHE_DIR="$top/$build/pocl-cache"
"$top/$build/spectrace" render "$scene" --spectral --polarised --kernel-cache "$top/$build/kernel-cache" -q "$@" \
    -o "$work/stokes.exr" > /dev/null
channels=$(iinfo "$work/stokes.exr" | sed -n 's/.*, *\([0-9]*\) channel.*/\1/p')
n=$(((channels - 3) / 4))  # channels per Stokes component, after R, G, B
# component K's channels, by index (their names hold commas, which --ch splits at)
indices() { seq -s, $((3 + $1 * n)) $((3 + ($1 + 1) * n - 1)); }
for k in 0 1 2; do oiiotool "$work/stokes.exr" --ch "$(indices "$k")" --chsum -o "$work/s$k.exr"; done
oiiotool "$work/s1.exr" "$work/s1.exr" --mul "$work/s2.exr" "$work/s2.exr" --mul --add --powc 0.5 \
    "$work/s0.exr" --div --fixnan black --clamp:min=0:max=1 --colormap viridis -d uint8 -o "$out"
echo "wrote $out (degree of linear polarisation, $n channels per Stokes component)"
