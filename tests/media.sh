#!/bin/bash
# Every chart script in media/ (and src/bench/'s: gelview-bench --charts-only, scaling.gp) run on
# the committed CSVs and tables, each in a temporary copy of its directory: gnuplot must exit 0
# with nothing on stderr (no warning such as "All points out of range", no missing column),
# and make every PNG that media/ commits, each a real chart (a PNG of at least 480 x 300 px
# and 16 kB as pngcairo writes it: two empty panels with titles, labels and keys are 11 kB,
# the smallest chart, s5_eq13_terms, 20 kB). Every chart PNG committed in media/ must be
# made by one of the scripts (the two frame sheets of make_media.sh excepted). Skipped (77)
# without gnuplot. Usage: media.sh GELVIEW_BENCH SOURCE_ROOT
set -u
bench=$1 root=$2
command -v gnuplot >/dev/null || { echo "gnuplot not found (apt-get install gnuplot-nox): skipped"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$root/tests/checks.sh"
media=$root/media

quiet() {  # quiet LABEL COMMAND...: exit 0 and an empty stderr
    local what=$1
    shift
    "$@" >"$work/out" 2>"$work/err"
    local rc=$?
    check "$what: exit 0 (got $rc)" [ "$rc" -eq 0 ]
    check "$what: nothing on stderr" eval '[ ! -s "$work/err" ] || { sed "s/^/  /" "$work/err"; false; }'
}

png_ok() {  # png_ok FILE: a PNG, >= 480 x 300 pixels, >= 16000 bytes
    local f=$1 w h
    [ -f "$f" ] || { echo "  $f: not made"; return 1; }
    [ "$(head -c 8 "$f" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || { echo "  $f: not a PNG"; return 1; }
    w=$((16#$(od -An -tx1 -j16 -N4 "$f" | tr -d ' \n'))) h=$((16#$(od -An -tx1 -j20 -N4 "$f" | tr -d ' \n')))
    [ "$w" -ge 480 ] && [ "$h" -ge 300 ] || { echo "  $f: $w x $h"; return 1; }
    [ "$(stat -c %s "$f")" -ge 16000 ] || { echo "  $f: $(stat -c %s "$f") bytes"; return 1; }
}

made=""
expect() {  # expect DIR NAME...: each DIR/NAME.png made and a real chart
    local dir=$1 sub=$2 n
    shift 2
    for n in "$@"; do
        check "$sub/$n.png" png_ok "$dir/$n.png"
        made="$made $sub/$n.png"
    done
}

# the benchmark charts (src/bench/*.gp) from media/bench/'s CSVs
mkdir "$work/bench" && cp "$media"/bench/*.csv "$work/bench/"
quiet "gelview-bench --charts-only" "$bench" --charts-only --out "$work/bench"
expect "$work/bench" bench wp_strong_acid_1d wp_weak_acid_1d wp_strong_acid convergence stability
quiet "bench/scaling.gp" gnuplot -e "dir='$work/bench'" "$root/src/bench/scaling.gp"
expect "$work/bench" bench scaling_film scaling_column

# the paper's figures from media/paper/data/
mkdir "$work/paper"
quiet "paper/figures.gp" gnuplot -e "data='$media/paper/data'; out='$work/paper'" "$media/paper/figures.gp"
expect "$work/paper" paper fig2_height fig2_bound s2_displacement s3_bound s4_free s5_eq13_terms \
    s6_timescales s8_hysteresis

# the regime maps and the Fig. 3 charts: they write beside their CSVs, so on copies
for d in regime:maps.gp fig3:fig3.gp finite:finite.gp; do
    sub=${d%%:*} gp=${d#*:}
    mkdir "$work/$sub" && cp "$media/$sub"/*.csv "$work/$sub/"
    quiet "$sub/$gp" gnuplot -e "dir='$work/$sub'" "$media/$sub/$gp"
done
expect "$work/regime" regime regime_phi_r regime_phi_nu
expect "$work/finite" finite h_strong_acid_1d h_strong_burst_1d
expect "$work/fig3" fig3 fig3_dip fig3_params fig3_coupling

# every committed chart is one of those
for f in "$media"/*/*.png; do
    rel=${f#"$media"/}
    check "media/$rel is drawn by a chart script" eval '[[ " $made " == *" $rel "* ]]'
done

echo "$failures of $checks checks failed"
[ "$failures" -eq 0 ]
