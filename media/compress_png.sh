#!/bin/bash
# Shrinks chart PNGs in place for committing (charts are flat colours: a 256-colour palette
# keeps them as they look, at a quarter to a half of pngcairo's size). By hand, after a
# redraw; needs pngquant (apt-get install pngquant). Usage: bash media/compress_png.sh FILE.png...
set -euo pipefail
command -v pngquant >/dev/null || { echo "compress_png.sh: pngquant not found: apt-get install pngquant" >&2; exit 1; }
for f in "$@"; do
    before=$(stat -c %s "$f")
    pngquant --quality 70-95 --speed 1 --strip --skip-if-larger --force --output "$f" "$f" || true
    echo "$f: $before -> $(stat -c %s "$f") bytes"
done
