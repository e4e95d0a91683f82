#!/bin/bash
# Redraws the paper's figures in media/paper/ from gelview's own outputs (by hand, not in CI;
# needs gnuplot and python3): runs the four presets with --csv and --summary, the columns with
# --profiles, keeps what the figures draw in media/paper/data/ (tables.py; committed, so
# tests/media.sh and anyone can redraw the figures without running gelview) and draws them.
# About 10 s of CPU. Usage: bash media/paper/make_figures.sh [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
run=$(mktemp -d)
trap 'rm -rf "$run"' EXIT
export OMP_NUM_THREADS=1
g() { "$build/gelview" --headless "$@" --quiet; }
g "$root/presets/strong_acid_1d" --csv "$run/s1.csv" --summary "$run/s1.json" --profiles "$run/s1_prof.csv"
g "$root/presets/weak_acid_1d" --csv "$run/w1.csv" --summary "$run/w1.json" --profiles "$run/w1_prof.csv"
g "$root/presets/strong_acid" --csv "$run/s2.csv"
g "$root/presets/weak_acid" --csv "$run/w2.csv"
python3 "$here/tables.py" "$run" "$root/presets/strong_acid_1d" "$here/data"
gnuplot -e "data='$here/data'; out='$here'" "$here/figures.gp"
# with pngquant: the committed, palette PNGs (media/compress_png.sh)
if command -v pngquant >/dev/null; then bash "$root/media/compress_png.sh" "$here"/*.png; else ls -l "$here"/*.png; fi
