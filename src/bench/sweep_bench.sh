#!/bin/bash
# The sweep benchmark (issue 11): the 32 x 32 regime map of the 1D column
# (presets/sweeps/regime_phi_r.ini) on one thread and on every core, with each run's own
# report (wall, CPU, per run) and the parallel efficiency T1 / (threads x Tn). A measurement,
# not a test: the machine's other load shows in the wall times (the CPU times stay).
# Usage: sweep_bench.sh GELVIEW PRESETS_DIR
set -eu
gelview=$1 presets=$(cd "$2" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
threads=$(nproc)
wall() {  # wall THREADS: prints the sweep's wall time in seconds
    local t0 t1
    t0=$(date +%s.%N)
    "$gelview" sweep --threads "$1" --output "$work/map_$1.csv" \
        "$presets/sweeps/regime_phi_r.ini" </dev/null 2>"$work/err_$1"
    t1=$(date +%s.%N)
    grep "runs in" "$work/err_$1" >&2
    echo "$t1 - $t0" | bc -l
}
t1=$(wall 1)
tn=$(wall "$threads")
cmp -s "$work/map_1.csv" "$work/map_$threads.csv" || { echo "the CSVs differ" >&2; exit 1; }
printf 'wall: %.2f s on 1 thread, %.2f s on %d; parallel efficiency %.0f%%; the same CSV\n' \
    "$t1" "$tn" "$threads" "$(echo "100 * $t1 / ($threads * $tn)" | bc -l)"
