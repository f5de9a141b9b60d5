# Sourced by the bench scripts.

# `binaries` and `names` from a build folder and an optional older binary: one binary ("after"),
# or two ("before", "after") run side by side in one run.
#   choose_binaries TOP BUILD [BEFORE_BINARY]
choose_binaries() {
    binaries=("$1/$2/spectrace")
    names=(after)
    if [ $# -ge 3 ]; then
        binaries=("$3" "${binaries[0]}")
        names=(before after)
    fi
}

# A work folder `work` (removed on exit) with the PoCL cache inside it, and the machine line
# every bench table starts with (the CPU changes between sessions).
#   start_bench NAME
start_bench() {
    work=$(mktemp -d "/tmp/spectrace-$1.XXXXXX")
    trap 'rm -rf "$work"' EXIT
    export POCL_CACHE_DIR="$work/pocl-cache"
    echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), $(nproc) cores; $(date -u +%F)"
}

# Renders $work/KIND.json for each KIND once to build its kernels, then RUNS rounds taking turns
# (the machine's drift falls on every kind alike), at the size in the array `size`; then prints
# each kind's median render seconds per sample and estimated error at equal samples, and the
# first kind's cost over the second's. `label` names the column.
#   compare_kinds LABEL KIND_A KIND_B
compare_kinds() {
    local label=$1 kind run
    shift
    : > "$work/rows"
    for kind in "$@"; do
        "$top/$build/spectrace" render "$work/$kind.json" "${size[@]}" -o "$work/o.exr" --kernel-cache "$work/kc" > /dev/null 2>&1
    done
    for run in $(seq "${RUNS:-5}"); do
        for kind in "$@"; do
            "$top/$build/spectrace" render "$work/$kind.json" "${size[@]}" -o "$work/o.exr" --kernel-cache "$work/kc" \
                --stats "$work/s.json" > /dev/null 2>&1
            python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print(sys.argv[2], s['render_seconds'] / s['samples_per_pixel'], s['relative_error'])" \
                "$work/s.json" "$kind" >> "$work/rows"
        done
    done
    python3 - "$work/rows" "$label" "$@" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
label, kinds = sys.argv[2], sys.argv[3:]
med = {k: (statistics.median(float(r[1]) for r in rows if r[0] == k), statistics.median(float(r[2]) for r in rows if r[0] == k))
       for k in kinds}
print(f"{label:<12} {'ms/spp':>8} {'error':>8}")
for k, (t, e) in med.items():
    print(f"{k:<12} {1e3 * t:>8.2f} {100 * e:>7.2f}%")
print(f"{kinds[0]} / {kinds[1]}: {med[kinds[0]][0] / med[kinds[1]][0]:.3f}x per sample")
PY
}

# A key of a --stats JSON file:  stat FILE KEY
stat() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$1" "$2"; }
# The median of the numbers on stdin, one a line.
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
# Whether section N is among the space-separated SECTIONS (default: ALL):  want N  (after sections_from "1 2 3")
sections_from() { sections=" ${SECTIONS:-$1} "; }
want() { [[ $sections == *" $1 "* ]]; }
