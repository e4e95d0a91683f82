#!/bin/bash
# Makes the contact sheets in media/ that README.md shows: frames of Movies S1 and S2 as
# gelview renders them, stacked four in a column like the panels of the paper's Fig. 3.
# Run by hand from the root of a checkout after building (CI does not run it); about a
# minute. Needs ImageMagick's montage (apt-get install imagemagick).
#
#   bash media/make_media.sh [BUILD_DIR]      (default: build)
#
# media/s1_strong_acid.png: presets/strong_acid at t = 0.1, 0.3, 0.5, 0.7 tau, the times of
#   Fig. 3b-e: the bump and its convection roll, the flow reversing over x = L/2 as the bump
#   splits (0.5), and the two fronts running apart (0.7).
# media/s2_weak_acid.png: presets/weak_acid at t = 0.5, 9.2, 16, 24 tau: the weak flow of
#   the first, 0.01 M acid; the strongest flow, 0.8 tau after the 0.05 M acid arrives at
#   t = 8.4; the copper release slowing; and the end of the run, copper gone and the flow
#   almost still. 9.2, 16 and 24 are times of the SI's Fig. S7; its 8.5 (0.1 tau after
#   the new acid) shows hardly anything yet, so the sheet starts in the first acid step.
#
# The frames are 1280x512 (the presets' render size); the sheets are RGB PNG at zlib level
# 9 without metadata chunks, so the same frames give the same files.
set -euo pipefail
build=${1:-build}
gelview=$build/gelview
[ -x "$gelview" ] || { echo "make_media.sh: no $gelview (build first)" >&2; exit 1; }
command -v montage >/dev/null || { echo "make_media.sh: montage not found: apt-get install imagemagick" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Frame k is at t = k * render.frame_every: 0.05 tau for S1, 0.1 tau for S2.
"$gelview" --headless presets/strong_acid --until 0.7 --frames "$work/s1" --quiet
"$gelview" --headless presets/weak_acid --until 24 --frames "$work/s2" --quiet

sheet() {
    local out=$1 dir=$2
    shift 2
    local files=()
    for k in "$@"; do
        files+=("$dir/$(printf 'frame_%05d.png' "$k")")
    done
    montage "${files[@]}" -tile 1x -geometry +0+6 -background white -strip \
        -define png:compression-level=9 -define png:exclude-chunks=date,time "PNG24:$out"
    echo "$out: $(stat -c %s "$out") bytes"
}
sheet media/s1_strong_acid.png "$work/s1" 2 6 10 14
sheet media/s2_weak_acid.png "$work/s2" 5 92 160 240
