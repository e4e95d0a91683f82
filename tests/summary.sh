#!/bin/bash
# --summary FILE and the block a headless run ends with. Usage: summary.sh GELVIEW PRESETS_DIR
set -u
gelview=$1 presets=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(cd "$(dirname "$0")" && pwd)/checks.sh"
: >"$work/null"
run() {
    "$gelview" "$@" <"$work/null" >"$work/out" 2>"$work/err"
    status=$?
}
json_value() {  # json_value FILE PYTHON-EXPRESSION-ON-d: prints it
    python3 -c "import json, sys; d = json.load(open(sys.argv[1])); print($2)" "$1"
}

run --headless "$presets/strong_acid_1d" --until 2 --summary "$work/s.json"
check "summary: exit 0" status_is 0
check "summary: valid JSON" json_value "$work/s.json" 'd["preset"]'
check "summary: read to --until, not past it" json_value "$work/s.json" 'exit(d["t_end"] != 2)'
check "summary: peak h 0.98505 at t = 0.819" json_value "$work/s.json" \
    'exit(not (abs(d["h_peak"] - 0.98505) < 1e-4 and abs(d["t_peak"] - 0.819) < 2e-3))'
check "summary: the 1D run has no film block" json_value "$work/s.json" 'exit("film" in d)'
check "summary: block on stderr" grep -Eq "^gelview: h\(0\) = .*peak h = 0\.9850[45][0-9]* at t = 0\.819" "$work/err"
check "summary: the block's tau_r1" grep -q "^gelview: tau_r1 = " "$work/err"
check "summary: the run's line counts its Newton iterations, no Krylov in the column" grep -Eq \
    "^gelview: .*: t = 2 reached, 201 output rows, [0-9]+ steps \([0-9]+ rejected\), [1-9][0-9]* Newton iterations, " "$work/err"

run --headless "$presets/strong_acid" --until 0.02 --set grid.nx=16 --summary "$work/f.json"
check "summary 2D: exit 0" status_is 0
check "summary 2D: what has not happened is absent, named with its reason" json_value "$work/f.json" \
    'exit("t_max_leaves_centre" in d["film"] or not d["not_reached"]["film.t_max_leaves_centre"].startswith("not reached by t_end = 0.02"))'
check "summary 2D: the text block says not reached" grep -q "^gelview: film: fronts not reached H/tau" "$work/err"
check "summary 2D: the run's line counts Newton and Krylov iterations" grep -Eq \
    " steps \([0-9]+ rejected\), [1-9][0-9]* Newton, [1-9][0-9]* Krylov iterations, " "$work/err"

# A run whose peak is its start (the first steps rejected, h never above h(0)): no mean rate.
run --headless "$presets/strong_acid" --until 0.001 --set grid.nx=16 --set run.output_dt=0.001 \
    --set solver.dt_init=0.001 --summary "$work/p.json"
check "summary, peak at t = 0: the mean strain rate not reached, not NaN" eval \
    'status_is 0 && grep -q "^gelview: strain rate mean not reached, max" "$work/err" && ! grep -qi nan "$work/err"'
check "summary, peak at t = 0: rate_mean_per_s under not_reached" json_value "$work/p.json" \
    'exit("rate_mean_per_s" in d["strain"] or "strain.rate_mean_per_s" not in d["not_reached"])'

# Units, the provenance, 17 digits, and standard output.
run --headless "$presets/strong_acid_1d" --until 2 --summary - --quiet
check "summary -: exit 0" status_is 0
check "summary -: the JSON on standard output" json_value "$work/out" 'd["format"]'
check "summary -: no file named -" eval '[ ! -e ./- ] && [ ! -e "$work/-" ]'
check "summary: every number has its unit" json_value "$work/out" '
exit(not (d["units"]["h_peak"] == "H" and d["units"]["hysteresis.power_mW_per_kg"] == "mW/kg"
          and d["units"]["bound_cu.release[].t"] == "tau" and d["units"]["strain.rate_max_per_s"] == "1/s"))'
check "summary: the fit not reached by t = 2 is absent" json_value "$work/out" \
    'exit("tau" in d["decay_fits"][1] or "decay_fits[1].tau" not in d["not_reached"])'
check "summary: the provenance inside" json_value "$work/out" \
    'exit(d["provenance"]["format"] != "gelview provenance 1" or "preset" not in d["provenance"])'
check "summary: 17 digits (the value reads back exactly)" eval \
    'grep -Eq "\"h_peak\": 0\.9850[0-9]{12}" "$work/out"'
run --headless "$presets/strong_acid_1d" --until 2 --summary - --csv -
check "summary - and csv -: exit 2" status_is 2
check "summary - and csv -: one line" one_line_matching "both want standard output"

# The shipped film's summary alone: its flow quantities are the full Biot film's (model auto),
# the model named on stderr and in the JSON.
run --headless "$presets/strong_acid" --until 0.5 --summary "$work/film.json"
check "summary strong_acid: exit 0" status_is 0
check "summary strong_acid: the full film's flow reversal 0.31 +- 0.01" json_value "$work/film.json" \
    'exit(not abs(d["film"]["t_flow_reversal"] - 0.31) <= 0.01)'
check "summary strong_acid: the maximum leaves the centre at 0.34-0.35" json_value "$work/film.json" \
    'exit(not 0.34 <= d["film"]["t_max_leaves_centre"] <= 0.35)'
check "summary strong_acid: the model in the JSON" json_value "$work/film.json" \
    'exit(not d["model"].startswith("full Biot film"))'
check "summary strong_acid: the model on stderr, with the reason" \
    grep -q "^gelview: model: full Biot film, no advection (auto: --summary" "$work/err"
check "summary strong_acid: no warning" eval '! grep -q warning "$work/err"'

run --headless "$presets/strong_acid_1d" --resume "$work/none.ck" --summary "$work/r.json"
check "summary with --resume: exit 2" status_is 2
check "summary with --resume: one line" one_line_matching "summary cannot be used with --resume"
check "summary with --resume: nothing written" eval '[ ! -e "$work/r.json" ]'

run --headless "$presets/strong_acid_1d" --summary "$work/s.json" --csv "$work/s.json"
check "summary and CSV the same file: exit 2" status_is 2

echo "$failures of $checks checks failed"
[ "$failures" -eq 0 ]
