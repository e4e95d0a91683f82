#!/bin/bash
# gelview --frames / --size / --movie, end to end on small frames. Usage:
# render_cli.sh GELVIEW PRESETS_DIR. Prints FAIL lines; exits 1 if any check failed.
set -u
gelview=$1 presets=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
run() { "$gelview" "$@" </dev/null >"$work/out" 2>"$work/err"; status=$?; }

# Frames of the 1D column view: one per render.frame_every from t = 0, PNG, 320x128.
run --headless "$presets/strong_acid_1d" --frames "$work/f" --size 320x128 --until 0.5 --quiet \
    --set model.nu=226
[ "$status" -eq 0 ] || fail "frames: exit $status: $(cat "$work/err")"
n=$(ls "$work/f" | grep -c '^frame_[0-9]\{5\}\.png$')
[ "$n" -eq 11 ] || fail "frames: $n frames for t = 0..0.5 every 0.05, want 11"
[ -z "$(ls -A "$work/f" | grep -v '^frame_[0-9]\{5\}\.png$')" ] || fail "frames: stray files: $(ls -A "$work/f")"
sig=$(head -c 8 "$work/f/frame_00000.png" | od -An -tx1 | tr -d ' \n')
[ "$sig" = "89504e470d0a1a0a" ] || fail "frames: frame_00000.png is not a PNG ($sig)"
ihdr=$(head -c 24 "$work/f/frame_00010.png" | tail -c 8 | od -An -tx1 | tr -d ' \n')
[ "$ihdr" = "0000014000000080" ] || fail "frames: frame_00010.png is not 320x128 ($ihdr)"
grep -aq "gelview" "$work/f/frame_00003.png" && grep -aq "strong_acid_1d" "$work/f/frame_00003.png" ||
    fail "frames: no tEXt metadata (Software, preset)"
grep -aq "model.nu=226" "$work/f/frame_00003.png" || fail "frames: no --set in the tEXt metadata"
grep -aq "provenance" "$work/f/frame_00003.png" || fail "frames: no provenance record (zTXt)"

# render.backend: the EGL backend through the loaded module; a name it does not know is bad
# input (exit 2, one line, nothing written).
run --headless "$presets/strong_acid_1d" --frames "$work/egl" --size 64x32 --until 0.05 --quiet \
    --set render.backend=egl
[ "$status" -eq 0 ] && [ "$(ls "$work/egl" | wc -l)" -eq 2 ] || fail "egl: exit $status: $(cat "$work/err")"
run --headless "$presets/strong_acid_1d" --frames "$work/gpu" --until 0.05 --set render.backend=gpu
[ "$status" -eq 2 ] && [ "$(wc -l <"$work/err")" -eq 1 ] && grep -q "render.backend.*auto, osmesa, egl" "$work/err" ||
    fail "backend gpu: exit $status: $(cat "$work/err")"
[ ! -e "$work/gpu" ] || fail "backend gpu: $work/gpu written"

# --movie without ffmpeg on PATH: found before the run: a clear message, exit 2, nothing written.
PATH=/nonexistent run --headless "$presets/strong_acid_1d" --movie "$work/m.mp4" --until 0.1
[ "$status" -eq 2 ] || fail "no ffmpeg: exit $status, want 2"
[ ! -e "$work/m.mp4" ] || fail "no ffmpeg: $work/m.mp4 written"
grep -q "ffmpeg is not installed" "$work/err" || fail "no ffmpeg: stderr: $(cat "$work/err")"

# --movie with a stand-in ffmpeg: the raw frames arrive on its standard input (asked for its
# encoder first, it says it has it).
mkdir "$work/bin"
printf '#!/bin/sh\ncase "$*" in *encoder=libx264*) echo "Encoder libx264 [stand-in]:"; exit 0;; esac\nfor a; do out=$a; done\ncat > "$out"\n' >"$work/bin/ffmpeg"
chmod +x "$work/bin/ffmpeg"
PATH="$work/bin:$PATH" run --headless "$presets/strong_acid_1d" --movie "$work/m.mp4" \
    --size 64x32 --until 0.2 --quiet
[ "$status" -eq 0 ] || fail "movie: exit $status: $(cat "$work/err")"
bytes=$(stat -c %s "$work/m.mp4" 2>/dev/null || echo 0)
[ "$bytes" -eq $((5 * 64 * 32 * 3)) ] || fail "movie: $bytes bytes, want 5 raw 64x32 frames"
[ ! -e "$work/m.mp4.partial" ] || fail "movie: the partial file is left"

# An unknown kind of movie is refused before the run: exit 2, one line, nothing written.
PATH="$work/bin:$PATH" run --headless "$presets/strong_acid_1d" --movie "$work/m.avi" --csv "$work/avi.csv"
[ "$status" -eq 2 ] && [ "$(wc -l <"$work/err")" -eq 1 ] && grep -q "^gelview: --movie .*m.avi: the name must end in .mp4" "$work/err" ||
    fail "movie .avi: exit $status: $(cat "$work/err")"
[ ! -e "$work/m.avi" ] && [ ! -e "$work/avi.csv" ] || fail "movie .avi: files written"

# A failed encoding (a stand-in ffmpeg that fails part way) leaves no movie, unless asked.
mkdir "$work/badbin"
printf '#!/bin/sh
case "$*" in *encoder=*) echo "Encoder libx264 [stand-in]:"; exit 0;; esac
for a; do out=$a; done
head -c 100 > "$out"
exit 1
' >"$work/badbin/ffmpeg"
chmod +x "$work/badbin/ffmpeg"
PATH="$work/badbin:$PATH" run --headless "$presets/strong_acid_1d" --movie "$work/bad.mp4" --size 64x32 --until 0.2 --quiet
[ "$status" -eq 1 ] || fail "failed movie: exit $status, want 1"
[ ! -e "$work/bad.mp4" ] && [ ! -e "$work/bad.mp4.partial" ] || fail "failed movie: a file is left: $(ls "$work")"
PATH="$work/badbin:$PATH" run --headless "$presets/strong_acid_1d" --movie "$work/bad.mp4" --size 64x32 --until 0.2 --quiet --keep-partial
[ "$status" -eq 1 ] && [ -s "$work/bad.mp4.partial" ] && [ ! -e "$work/bad.mp4" ] || fail "--keep-partial: exit $status, $(ls "$work")"

# --movie with the real ffmpeg where it is installed (.ci/setup installs it): every frame at
# --fps; H.264 and VP9 padded to even sizes, 4:2:0 tagged BT.709, the MP4's index first; a
# GIF at its own size.
if command -v ffmpeg >/dev/null && command -v ffprobe >/dev/null; then
    for kind in mp4:h264,66,34,yuv420p,bt709,bt709,bt709,25/1,5 webm:vp9,66,34,yuv420p,bt709,bt709,bt709,25/1,5 \
        gif:gif,65,33,bgra,unknown,unknown,unknown,25/1,5; do
        ext=${kind%%:*} want=${kind#*:}
        run --headless "$presets/strong_acid_1d" --movie "$work/m.$ext" --size 65x33 --until 0.2 --fps 25 --quiet
        [ "$status" -eq 0 ] || fail "ffmpeg $ext movie: exit $status: $(cat "$work/err")"
        got=$(ffprobe -v error -count_frames -select_streams v:0 -of csv=p=0 -show_entries \
            stream=codec_name,width,height,pix_fmt,color_space,color_primaries,color_transfer,r_frame_rate,nb_read_frames \
            "$work/m.$ext" 2>&1)
        [ "$got" = "$want" ] || fail "ffmpeg $ext movie: '$got', want $want"
    done
    moov=$(grep -boa moov "$work/m.mp4" | head -1 | cut -d: -f1)
    mdat=$(grep -boa mdat "$work/m.mp4" | head -1 | cut -d: -f1)
    [ -n "$moov" ] && [ -n "$mdat" ] && [ "$moov" -lt "$mdat" ] || fail "mp4: the index (moov $moov) not before the data (mdat $mdat)"
else
    echo "render_cli: ffmpeg or ffprobe not installed: the real --movie check is skipped"
fi

# Bad sizes and ranges are bad input (exit 2, one line naming the origin).
run --headless "$presets/strong_acid_1d" --frames "$work/g" --size 320by128
[ "$status" -eq 2 ] && grep -q "^gelview: --size 320by128: " "$work/err" || fail "bad --size: $status $(cat "$work/err")"
run --headless "$presets/strong_acid_1d" --frames "$work/g" --size 8x8
[ "$status" -eq 2 ] && grep -q "render.width" "$work/err" || fail "tiny --size: $status $(cat "$work/err")"
run --headless "$presets/strong_acid_1d" --frames "$work/g" --set render.speed_min=1
[ "$status" -eq 2 ] && grep -q "render.speed_min" "$work/err" || fail "speed range: $status $(cat "$work/err")"
[ ! -e "$work/g" ] || fail "bad input created the frame directory"

# Every size in the documented range 16..8192 renders (the layout shrinks its text to fit)
# or is refused before the run because it is beyond this OpenGL's limits (supersampling
# multiplies the size): exit 2, one line naming the limit, nothing written. Corners and odd
# sizes, 1D and 2D; 8192x8192 works the same and is left out for time.
# (Under LeakSanitizer, its list of the suppressions used would add lines to stderr.)
export LSAN_OPTIONS="${LSAN_OPTIONS:+$LSAN_OPTIONS:}print_suppressions=0"
png_size() { head -c 24 "$1" | tail -c 8 | od -An -tu1 | awk '{ print $1*16777216+$2*65536+$3*256+$4 "x" $5*16777216+$6*65536+$7*256+$8 }'; }
for p in strong_acid_1d strong_acid; do
    for case in 16x16:2 16x8192:2 8192x16:1 17x33:4 333x77:3 8192x16:4 16x8192:4; do
        size=${case%:*} ss=${case#*:} d="$work/sweep-$p-$size-$ss"
        mkdir "$d"
        run --headless "$presets/$p" --until 0.01 --set grid.nx=16 --set render.supersample="$ss" \
            --size "$size" --frames "$d" --csv "$d.csv" --quiet
        what="$p --size $size, supersample $ss"
        if [ "$status" -eq 0 ]; then
            got=$(png_size "$d/frame_00000.png" 2>/dev/null)
            [ "$got" = "$size" ] || fail "$what: frame is '$got'"
        elif [ "$status" -eq 2 ]; then
            [ "$(wc -l <"$work/err")" -eq 1 ] && grep -q "beyond this OpenGL's GL_MAX_[A-Z_]* of [0-9]" "$work/err" ||
                fail "$what: refused with: $(cat "$work/err")"
            [ ! -e "$d.csv" ] && [ -z "$(ls -A "$d")" ] || fail "$what: refused after writing"
        else
            fail "$what: exit $status: $(cat "$work/err")"
        fi
    done
done
# Movie S1's frames come from the model that holds them: the shipped strong_acid (model auto)
# draws exactly what the full Biot film set explicitly draws, and not the reduced film's flow.
# Pixels are compared as the PNGs' image data (the same encoder: equal pixels, equal bytes;
# the text chunks differ by the --set values).
idat() {  # idat PNG: the hex of its IDAT chunks
    python3 -c 'import struct, sys
d = open(sys.argv[1], "rb").read()[8:]
out = b""
while d:
    n, kind = struct.unpack(">I4s", d[:8])
    if kind == b"IDAT":
        out += d[8:8 + n]
    d = d[12 + n:]
print(out.hex())' "$1"
}
s1() {  # s1 DIR [--set ...]: the strong film's frames at t = 0, 0.15, 0.3
    local dir=$1
    shift
    run --headless "$presets/strong_acid" --frames "$work/$dir" --size 256x100 --until 0.3 \
        --set render.frame_every=0.15 --quiet "$@"
    [ "$status" -eq 0 ] || fail "S1 frames ($dir): exit $status: $(cat "$work/err")"
}
s1 s1_auto
s1 s1_full --set model.lateral_mechanics=full --set model.advection=off
s1 s1_reduced --set model.lateral_mechanics=reduced
grep -q "^gelview: warning: --frames shows the flow" "$work/err" ||
    fail "S1 frames of the reduced film: no warning naming the flow: $(cat "$work/err")"
for k in 0 1 2; do
    f=frame_0000$k.png
    [ "$(idat "$work/s1_auto/$f")" = "$(idat "$work/s1_full/$f")" ] ||
        fail "S1 $f: strong_acid's pixels differ from the full film's"
done
[ "$(idat "$work/s1_auto/frame_00002.png")" != "$(idat "$work/s1_reduced/frame_00002.png")" ] ||
    fail "S1 frame_00002.png: the reduced film draws the same pixels (the comparison sees nothing)"

[ "$failures" -eq 0 ] && echo "render_cli: all checks passed"
exit $((failures != 0))
