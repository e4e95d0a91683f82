#!/bin/bash
# Methods beyond their stability limits stop with a reason (the models' per-step check),
# keeping every row before; below them they run. Usage: stability.sh GELVIEW PRESETS_DIR
# Limits on strong_acid_1d, measured by bisection (docs/benchmarks.md "Speed and accuracy"):
# IMEX (reactions explicit) 6.6e-3 = 2.96/(r phi*); forward Euler 6.50e-7, predicted
# dz^2/(2 xi_a) = 6.51e-7 (32 gel cells).
set -u
gelview=$1 presets=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(cd "$(dirname "$0")" && pwd)/checks.sh"

run() {  # run NAME ARGS...: strong_acid_1d with ARGS, CSV in $work/NAME.csv
    local name=$1
    shift
    "$gelview" --headless "$presets/strong_acid_1d" --csv "$work/$name.csv" --quiet "$@" \
        </dev/null >"$work/out" 2>"$work/err"
    status=$?
}

# The failure time from "gelview: run failed at t = T: ..." on stderr.
fail_time() { sed -n 's/^gelview: run failed at t = \([0-9.e+-]*\): .*/\1/p' "$work/err"; }

# The CSV holds the rows t = 0, 0.01, ... up to the last before t_fail, and no later one; the
# last is finite with h > 0. $1: CSV, $2: t_fail, $3: step.
rows_kept() {
    awk -F, -v tf="$2" -v dt="$3" 'NR > 1 {
            if ($1 != (NR - 2) * 0.01 && ($1 - (NR - 2) * 0.01) ^ 2 > 1e-18) bad = "gap at row " NR
            for (i = 1; i <= NF; i++) if ($i ~ /nan|inf/) bad = "non-finite row " NR
            t = $1; h = $2 }
        END {
            if (bad == "" && !(t < tf && t >= tf - dt - 0.01 - 1e-9)) bad = "last row t = " t " for t_fail = " tf
            if (bad == "" && !(h > 0)) bad = "last h = " h
            if (bad != "") { print "  " bad; exit 1 } }' "$1"
}

# ---- IMEX beyond its limit (1.2x): negative acid, exit 1, one line, rows kept
run imex_over --set solver.method=4 --set solver.fixed_dt=0.008
check "imex at dt = 0.008: exit 1" status_is 1
check "imex at dt = 0.008: one line naming the time and the cause" \
    one_line_matching "^gelview: run failed at t = [0-9.]+: negative volume fraction [a-z]+ = -"
tf=$(fail_time)
check "imex at dt = 0.008: every row before t = $tf kept" rows_kept "$work/imex_over.csv" "${tf:-0}" 0.008

# ---- and below it (0.6x) to the end
run imex_under --set solver.method=4 --set solver.fixed_dt=0.004
check "imex at dt = 0.004: runs to t = 12" status_is 0
check "imex at dt = 0.004: 1201 rows" [ "$(wc -l <"$work/imex_under.csv")" -eq 1202 ]

# ---- forward Euler across its diffusion limit: 1.5x fails, 0.9x runs
run euler_over --set solver.method=6 --set solver.fixed_dt=9.8e-7 --until 0.002 --set run.output_dt=0.0005
check "euler at 1.5x dz^2/2xi_a: exit 1" status_is 1
check "euler at 1.5x dz^2/2xi_a: one line naming the time and the cause" \
    one_line_matching "^gelview: run failed at t = [0-9.e-]+: (negative volume fraction|non-finite)"
run euler_under --set solver.method=6 --set solver.fixed_dt=5.9e-7 --until 0.002 --set run.output_dt=0.0005
check "euler at 0.9x dz^2/2xi_a: runs" status_is 0

echo "stability: $((checks - failures)) of $checks checks passed"
[ "$failures" -eq 0 ]
