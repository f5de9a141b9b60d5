#!/bin/bash
# docs/convergence.md, "A 2 % target through the stop rule": newton-prism at its defaults and
# cornell-spectral at 64x64 stopped by --target-error 0.02 (no sample cap), three seeds each,
# their true error against a long reference (its own estimated error printed beside it).
set -e
top=$(cd "$(dirname "$0")/.." && pwd)
export POCL_CACHE_DIR="$(cd "$(dirname "$0")/.." && pwd)/build/pocl-cache"
B="$(cd "$(dirname "$0")/.." && pwd)/build/spectrace"
cd /tmp
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2)"
# newton-prism at its defaults (480x270): reference 256 spp
$B render $top/scenes/newton-prism.json --spp 256 --seed 9999 -q -o /tmp/ref-newton.exr --stats /tmp/ref-newton.json > /dev/null
for seed in 1 2 3; do
  $B render $top/scenes/newton-prism.json --target-error 0.02 --seed $seed -q -o /tmp/t-newton.exr --stats /tmp/t-newton.json > /dev/null
  echo "newton-prism seed $seed: $(python3 -c "import json; d=json.load(open('/tmp/t-newton.json')); print(d['samples_per_pixel'], 'spp', round(d['render_seconds'],2), 's estimated', round(100*d['relative_error'],3), d['stop_reason'])") true $($B compare /tmp/t-newton.exr /tmp/ref-newton.exr --json | python3 -c "import json,sys; print(round(100*json.load(sys.stdin)['error'],3))") ref-own $(python3 -c "import json; print(round(100*json.load(open('/tmp/ref-newton.json'))['relative_error'],3))")"
done
# cornell-spectral at 64x64: reference 16384 spp
$B render $top/scenes/cornell-spectral.json --width 64 --height 64 --spp 16384 --seed 9999 -q -o /tmp/ref-cornell.exr --stats /tmp/ref-cornell.json > /dev/null
for seed in 1 2 3; do
  $B render $top/scenes/cornell-spectral.json --width 64 --height 64 --target-error 0.02 --seed $seed -q -o /tmp/t-cornell.exr --stats /tmp/t-cornell.json > /dev/null
  echo "cornell-spectral 64x64 seed $seed: $(python3 -c "import json; d=json.load(open('/tmp/t-cornell.json')); print(d['samples_per_pixel'], 'spp', round(d['render_seconds'],2), 's estimated', round(100*d['relative_error'],3), d['stop_reason'])") true $($B compare /tmp/t-cornell.exr /tmp/ref-cornell.exr --json | python3 -c "import json,sys; print(round(100*json.load(sys.stdin)['error'],3))") ref-own $(python3 -c "import json; print(round(100*json.load(open('/tmp/ref-cornell.json'))['relative_error'],3))")"
done
