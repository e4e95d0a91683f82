#!/bin/bash
# The data of the finite-strain charts (docs/finite_strain.md): h(t) of the linear and the
# finite column on the 1 M scene and on the stronger burst, to t = 6 (1 s of CPU).
# usage: media/finite/make_finite.sh [GELVIEW]   (then: gnuplot -e "dir='media/finite'" media/finite/finite.gp)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
gelview=${1:-$here/../../build/gelview}
presets=$here/../../presets
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run() {  # run NAME PRESET MECHANICS: t, h, h - h(0) every 0.02 tau into NAME.csv
    OMP_NUM_THREADS=1 "$gelview" --headless "$presets/$2" --quiet --until 6 \
        --set model.mechanics="$3" --set run.output_dt=0.02 --csv "$work/$1.csv"
    awk -F, 'NR == 1 { print "t,h,swelling"; next } NR == 2 { h0 = $2 }
             { printf "%s,%s,%.9g\n", $1, $2, $2 - h0 }' "$work/$1.csv" > "$here/$1.csv"
}
run strong_linear strong_acid_1d linear
run strong_finite strong_acid_1d finite
run strong_finite_read strong_acid_finite_1d finite
run burst_linear strong_burst_finite_1d linear
run burst_finite strong_burst_finite_1d finite
