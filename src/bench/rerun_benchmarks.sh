#!/bin/bash
# Every benchmark chart of docs/benchmarks.md remade on the code as built: gelview-bench's
# work-precision, convergence and stability sweeps (with fresh converged references), then
# scaling.sh's scaling charts and peak-memory table, all into OUT_DIR (default media/bench),
# under nice. Prints the machine's load and the wall time of each part and of the whole.
# Usage: src/bench/rerun_benchmarks.sh BUILD_DIR [OUT_DIR]
set -eu
[ $# -ge 1 ] && [ $# -le 2 ] ||
    { echo "usage: rerun_benchmarks.sh BUILD_DIR [OUT_DIR]" >&2; exit 2; }
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "$1" && pwd) out=${2:-$root/media/bench}
mkdir -p "$out"

part() {  # part NAME COMMAND...: runs it, then prints its wall time and the load
    local name=$1 t0
    shift
    echo "== $name: started $(date -u +%H:%M:%S) UTC, $(uptime | sed 's/.*load/load/')"
    t0=$(date +%s)
    nice -n 10 "$@"
    echo "== $name: $(($(date +%s) - t0)) s wall, $(uptime | sed 's/.*load/load/')"
}

start=$(date +%s)
part gelview-bench env OMP_NUM_THREADS=1 "$build/src/bench/gelview-bench" --fresh --out "$out"
part scaling "$root/src/bench/scaling.sh" "$build/gelview" "$root/presets" "$out"
if command -v pngquant >/dev/null; then  # as media/compress_png.sh, for committing
    bash "$root/media/compress_png.sh" "$out"/*.png
fi
echo "== all: $(($(date +%s) - start)) s wall; the CSVs and charts are in $out"
