#!/bin/bash
# Redraws the regime maps in media/regime/ (docs/user_guide.md "Sweeps"): runs the two shipped sweeps
# (presets/sweeps/regime_phi_r.ini, regime_phi_nu.ini; their CSVs are kept here) and plots
# them with gnuplot. About 10 s on 2 cores. Usage: bash media/regime/make_maps.sh [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
for map in regime_phi_r regime_phi_nu; do
    rm -f "$here/$map.csv"
    "$build/gelview" sweep --output "$here/$map.csv" "$root/presets/sweeps/$map.ini"
done
gnuplot -e "dir='$here'" "$here/maps.gp"
# with pngquant: the committed, palette PNGs (media/compress_png.sh)
if command -v pngquant >/dev/null; then bash "$root/media/compress_png.sh" "$here"/*.png; else ls -l "$here"/*.png; fi
