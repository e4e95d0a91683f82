#!/bin/bash
# Memory over a sweep (issue 11): the resident set of `gelview sweep` after 100 and after
# 1100 of 1200 runs of the 1D column (t_end 12), read from /proc while it runs. Prints the
# two and their difference; a measurement, not a test. Usage: sweep_memory.sh GELVIEW PRESETS
set -eu
gelview=$1 presets=$(cd "$2" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '[sweep]\npreset = %s\n[axes]\nacid.phi_i = 6e-5:6e-3:40 log\nmodel.r = 1250:125000:30 log\n' \
    "$presets/strong_acid_1d" >"$work/m.ini"
"$gelview" sweep --quiet --output "$work/m.csv" "$work/m.ini" </dev/null &
pid=$!
rss_at() {  # rss_at ROWS: VmRSS in kB once the CSV has that many rows
    while [ "$(cat "$work/m.csv" 2>/dev/null | wc -l)" -le "$1" ]; do
        kill -0 $pid 2>/dev/null || { echo "gelview sweep ended early" >&2; exit 1; }
        sleep 0.01
    done
    awk '/^VmRSS/ { print $2 }' /proc/$pid/status
}
a=$(rss_at 100)
b=$(rss_at 1100)
wait $pid
echo "resident set after 100 runs: $a kB, after 1100 runs: $b kB, growth over 1000 runs: $((b - a)) kB"
