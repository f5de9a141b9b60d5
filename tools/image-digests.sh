#!/usr/bin/env bash
# Renders every shipped scene small and prints one line per scene: the SHA-256 of its spectral EXR
# (every bin and XYZ-derived channel, float32) and its ray and split counts. Refactors that must
# keep every image bit-identical compare two runs of this script:
#   tools/image-digests.sh build > before.txt; (change, rebuild); tools/image-digests.sh build > after.txt
#   diff before.txt after.txt
# An older commit's build in another checkout compares too: tools/image-digests.sh ../other/build
# (its binary, these scenes).
# Options: a build folder (default build); SPP, WIDTH, HEIGHT and FLAGS (e.g. --generic) in the environment.
set -euo pipefail
build=${1:-build}
spp=${SPP:-4}
width=${WIDTH:-96}
height=${HEIGHT:-54}
top=$(cd "$(dirname "$0")/.." && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
export POCL_CACHE_DIR="$top/$build/pocl-cache"
for scene in "$top"/scenes/*.json; do
    name=$(basename "$scene" .json)
    "$top/$build/spectrace" render "$scene" --spp "$spp" --width "$width" --height "$height" --spectral ${FLAGS:-} \
        --kernel-cache "$top/$build/kernel-cache" --stats "$out/$name.json" -o "$out/$name.exr" > /dev/null ||
        { printf '%-20s failed (a build older than the scene?)\n' "$name"; continue; }
    digest=$(python3 - "$out/$name.exr" <<'PY'
# The EXR's bytes with the values that change from run to run blanked: capDate (DateTime), the
# render time and the scene's path (so that two checkouts' builds compare).
import hashlib, struct, sys
data = bytearray(open(sys.argv[1], "rb").read())
for name in (b"capDate\0string\0", b"spectrace:renderSeconds\0float\0", b"spectrace:scene\0string\0"):
    key = data.find(name)
    if key >= 0:
        at = key + len(name)
        size = struct.unpack_from("<i", data, at)[0]
        data[at + 4:at + 4 + size] = b"0" * size
print(hashlib.sha256(data).hexdigest()[:16])
PY
)
    counts=$(python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print(s['rays'], s['lane_splits'], s['nonfinite'], s['dropped_branches'])" "$out/$name.json")
    printf '%-20s %s rays/splits/nonfinite/dropped %s\n' "$name" "$digest" "$counts"
done
