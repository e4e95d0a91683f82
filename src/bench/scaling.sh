#!/bin/bash
# Scaling (issue 25 item 4): the cost of gelview's headless runs against the grid, and the
# peak memory of every shipped scene, as CSVs and log-log charts with fitted power laws.
#
#   scaling.sh [--quick] GELVIEW PRESETS_DIR OUT_DIR
#
# Sweeps: the film (strong_acid) over nx at its 36 + 90 cells and over its z cells (gel and
# supernatant scaled together) at nx = ZNX; the column (strong_acid_1d) over its cells (gel
# and supernatant scaled together, 32 : 76 as in the preset). Each point is run
#   - once under callgrind to T_CG (instructions: within 0.2 % whatever the load), and to
#     T_SETUP (one step: start, create, first output), so that the instructions per step
#     leave the set-up out;
#   - REPS times plainly to t = 12 (median CPU and wall time, steps, max RSS).
# The film runs the full Biot model without advection (what a run whose outputs show the flow
# takes) on one thread (OMP_NUM_THREADS=1: the arithmetic's exponents, not the thread
# tuner's). Then every scene preset at its defaults, as a user runs it, for its max RSS.
# Writes OUT_DIR/scaling.csv, OUT_DIR/memory.csv and, with gnuplot, scaling_film.png and
# scaling_column.png (src/bench/scaling.gp). --quick: three points a sweep, tiny runs (the smoke
# test). SCALING_T_RUN sets the film's T_CG (0.3: the burst, 4.5 minutes of CPU for the
# whole script; 12, whole runs: an estimated 12). Needs GNU time (/usr/bin/time) and valgrind.
set -eu
shopt -s inherit_errexit  # a failure inside $(...) stops the script too
quick=0
[ "${1:-}" = --quick ] && { quick=1; shift; }
[ $# -eq 3 ] || { echo "usage: scaling.sh [--quick] GELVIEW PRESETS_DIR OUT_DIR" >&2; exit 2; }
gelview=$1 presets=$(cd "$2" && pwd) out=$3
here=$(cd "$(dirname "$0")" && pwd)
for tool in /usr/bin/time valgrind; do
    command -v "$tool" >/dev/null || { echo "scaling.sh: $tool not found" >&2; exit 77; }
done
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive

if [ $quick -eq 1 ]; then
    NX="16 32 64" ZMUL="0.5 1 2" ZNX=16 COLS="16 32 64" REPS=1 T_CG=0.02 T_FILM=0.05 T_COL=1
else
    NX="16 32 64 128 256" ZMUL="0.5 1 2 4 8" ZNX=32 COLS="16 32 64 128 256 512 1024 2048 4096"
    REPS=3 T_CG=${SCALING_T_RUN:-0.3} T_FILM=12 T_COL=12
fi
T_SETUP=1e-9
FILM=(--set model.lateral_mechanics=full --set model.advection=off)

steps_of() {  # steps_of STDERR_FILE: the steps of gelview's last report ('..., N steps (...')
    local n
    n=$(grep -o '[0-9]* steps' "$1" | tail -1 | cut -d' ' -f1)
    [ -n "$n" ] && echo "$n" && return
    echo "scaling.sh: no 'N steps' in gelview's report:" >&2
    cat "$1" >&2
    return 1
}

median() {  # of the numbers on stdin, one a line
    sort -g | awk '{ v[NR] = $1 } END { print NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}

instructions() {  # instructions PRESET T ARGS...: "INSTRUCTIONS STEPS" of one run to T
    local p=$1 t=$2 n
    shift 2
    valgrind --tool=callgrind --callgrind-out-file=/dev/null "$gelview" --headless "$p" \
        --until "$t" "$@" </dev/null >/dev/null 2>"$work/cg" || { cat "$work/cg" >&2; exit 1; }
    n=$(steps_of "$work/cg")
    echo "$(sed -n 's/.*Collected : \([0-9]*\).*/\1/p' "$work/cg") $n"
}

# GNU time's CPU and wall times come in 10 ms steps, too coarse for the column: the CPU time
# is perf's task-clock where perf runs, the wall time the clock's
perf=()
cpu_from="user + sys"
if perf stat -x, -e task-clock -o /dev/null true 2>/dev/null; then
    perf=(perf stat -x, -e task-clock -o "$work/perf") cpu_from="perf's task-clock"
fi

run() {  # run PRESET T ARGS...: one plain run; $work/t1 gets "CPU_S MAXRSS_KB WALL_S"
    local p=$1 t=$2 t0 t1 cpu
    shift 2
    t0=$(date +%s%N)
    "${perf[@]}" /usr/bin/time -f '%U %S %M' -o "$work/t1" "$gelview" --headless "$p" \
        --until "$t" "$@" </dev/null >/dev/null 2>"$work/err" || { cat "$work/err" >&2; exit 1; }
    t1=$(date +%s%N)
    cpu=$(awk '{ print $1 + $2 }' "$work/t1")
    [ ${#perf[@]} -gt 0 ] && cpu=$(awk -F, '$3 == "task-clock" { print $1 / 1000 }' "$work/perf")
    echo "$cpu $(cut -d' ' -f3 "$work/t1") $(((t1 - t0) / 1000))e-6" >"$work/t1"
}

timed() {  # timed PRESET T ARGS...: "CPU WALL STEPS MAXRSS_KB", medians of REPS runs to T
    local i n
    : >"$work/times"
    for ((i = 0; i < REPS; i++)); do
        run "$@"
        awk '{ printf "%.4f %.4f %d\n", $1, $3, $2 }' "$work/t1" >>"$work/times"
    done
    n=$(steps_of "$work/err")
    echo "$(cut -d' ' -f1 "$work/times" | median) $(cut -d' ' -f2 "$work/times" | median)" \
        "$n $(cut -d' ' -f3 "$work/times" | sort -g | tail -1)"
}

# point SWEEP PRESET NX GEL SUP SUP_FIRST T_CG T: one row of scaling.csv
point() {
    local sweep=$1 p=$presets/$2 nx=$3 g=$4 s=$5 first=$6 t_cg=$7 t=$8 args i0 i1 tm
    args=(--set grid.gel_cells="$g" --set grid.sup_cells="$s" --set grid.sup_first="$first")
    [ "$nx" -gt 0 ] && args+=(--set grid.nx="$nx" "${FILM[@]}")
    i0=$(instructions "$p" $T_SETUP "${args[@]}" --set run.output_dt=$T_SETUP)
    i1=$(instructions "$p" "$t_cg" "${args[@]}")
    tm=$(timed "$p" "$t" "${args[@]}")
    echo "$sweep,$nx,$g,$s,$first,$((g + s)),${i0% *},${i1% *},${i1#* },$tm,$t_cg,$t" | tr ' ' , \
        >>"$out/scaling.csv"
    tail -1 "$out/scaling.csv" >&2
}

about() {  # the first line of a CSV: when, the load, which gelview
    echo "# $(date -u '+%F %H:%M') UTC, $(uptime | sed 's/.*load/load/');" \
        "$("$gelview" --version | paste -sd ' ')"
}
{
    about
    echo "# instr_run, steps_run: to t = t_run under callgrind; instr_setup: to t = $T_SETUP;" \
        "cpu_s ($cpu_from), wall_s (medians of $REPS), steps," \
        "max_rss_kB (largest): to t = t_end; one thread"
    echo "sweep,nx,gel_cells,sup_cells,sup_first,z_cells,instr_setup,instr_run,steps_run,cpu_s,"\
"wall_s,steps,max_rss_kB,t_run,t_end"
} >"$out/scaling.csv"
# the z grids refined as a whole: m times the cells, the first supernatant cell (0.2 H in the
# presets) 1/m as high
for nx in $NX; do point film_nx strong_acid "$nx" 36 90 0.2 $T_CG $T_FILM; done
for m in $ZMUL; do
    point film_z strong_acid $ZNX "$(awk "BEGIN { print int(36 * $m) }")" \
        "$(awk "BEGIN { print int(90 * $m) }")" "$(awk "BEGIN { print 0.2 / $m }")" $T_CG $T_FILM
done
# the column is cheap enough for callgrind over the whole run
for g in $COLS; do
    point column strong_acid_1d 0 "$g" $((g * 76 / 32)) "$(awk "BEGIN { print 0.2 * 32 / $g }")" \
        $T_COL $T_COL
done

# Peak memory: every scene preset (a preset file with a [scene] section) at its defaults, as
# `gelview --headless PRESET` runs it (threads and model as chosen automatically).
unset OMP_NUM_THREADS OMP_WAIT_POLICY
{
    about
    echo "preset,geometry,nx,gel_cells,sup_cells,t_end,wall_s,cpu_s,steps,max_rss_kB"
} >"$out/memory.csv"
key() { sed -n "s/^$1 *= *\([^ ;]*\).*/\1/p" "$f" | head -1; }  # key NAME: its value in $f
for f in "$presets"/*; do
    [ -f "$f" ] && grep -q '^\[scene\]' "$f" || continue
    t=$(key t_end) args=()
    if [ $quick -eq 1 ]; then  # a short run (its acid event, if any, within it)
        t=0.02
        [ -n "$(key time)" ] && args=(--set event.time=0.01)
    fi
    run "$f" "$t" "${args[@]}"
    read -r cpu rss wall <"$work/t1"
    steps=$(steps_of "$work/err")
    awk -v id="$(basename "$f"),$(key geometry),$(key nx),$(key gel_cells),$(key sup_cells),$t" \
        -v steps="$steps" "BEGIN { printf \"%s,%.3f,%.3f,%s,%d\\n\", id, $wall,
        $cpu, steps, $rss }" >>"$out/memory.csv"
    tail -1 "$out/memory.csv" >&2
done

if command -v gnuplot >/dev/null; then
    gnuplot -e "dir='$out'" "$here/scaling.gp"
    echo "charts: $out/scaling_film.png $out/scaling_column.png"
else
    echo "gnuplot not found (apt-get install gnuplot-nox): CSVs written, no charts"
fi
