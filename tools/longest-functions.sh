#!/usr/bin/env bash
# Lists the longest functions in host/ and kernels/ (C++ and OpenCL C), longest first, with their
# length in lines, file and line, as Universal Ctags sees them (apt-get install universal-ctags).
# Usage: tools/longest-functions.sh [N]   (default 10). Exits 1 if any is over 80 lines.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
count=${1:-10}
command -v ctags >/dev/null || { echo "longest-functions: needs ctags (universal-ctags)" >&2; exit 2; }
cd "$top"
list=$(ctags --fields=+ne -o - --kinds-C++=f --kinds-C=f --langmap=C:+.cl -R host kernels |
    awk -F'\t' '{s=""; e=""; for (i = 4; i <= NF; i++) { if ($i ~ /^line:/) s = substr($i, 6); if ($i ~ /^end:/) e = substr($i, 5) }
                 if (s != "" && e != "") printf "%5d  %s:%s  %s\n", e - s + 1, $2, s, $1}' | sort -rn)
echo "$list" | head -n "$count"
over=$(echo "$list" | awk '$1 > 80' | wc -l)
if (( over > 0 )); then echo "longest-functions: $over over 80 lines" >&2; exit 1; fi
