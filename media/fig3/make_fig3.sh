#!/bin/bash
# Redraws docs/fig3_timing.md's charts and tables: runs the seven Fig. 3 sweeps
# (presets/sweeps/fig3_*.ini, the full Biot film; their CSVs are kept here), draws them with
# gnuplot and prints the Markdown tables. 79 runs of 3-5 s of CPU each (6 min of CPU; on 2
# threads 5-10 min of wall on a shared 2-core machine).
# Usage: bash media/fig3/make_fig3.sh [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
for s in fig3_dip fig3_dip_amount fig3_width fig3_gamma fig3_poisson fig3_choices fig3_dip_zeta; do
    rm -f "$here/$s.csv"
    OMP_NUM_THREADS=1 "$build/gelview" sweep --threads 2 --output "$here/$s.csv" \
        "$root/presets/sweeps/$s.ini"
done
gnuplot -e "dir='$here'" "$here/fig3.gp"
python3 "$here/fig3_table.py" "$here"
# with pngquant: the committed, palette PNGs (media/compress_png.sh)
if command -v pngquant >/dev/null; then bash "$root/media/compress_png.sh" "$here"/*.png; else ls -l "$here"/*.png; fi
