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
