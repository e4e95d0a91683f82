#!/bin/bash
# gelview sweep: bad sweep files, a 3 x 3 sweep against --summary, resume (a torn last row
# included), thread counts, a failed point, Ctrl-C, --jobs under GNU parallel and --collect.
# Usage: sweep.sh GELVIEW PRESETS_DIR
set -u
gelview=$(cd "$(dirname "$1")" && pwd)/$(basename "$1") presets=$(cd "$2" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(cd "$(dirname "$0")" && pwd)/checks.sh"
cd "$work" || exit 1
: >null
run() {
    "$gelview" sweep "$@" <null >out 2>err
    status=$?
}
sweep_file() {  # sweep_file NAME [SET LINES...] -- AXIS LINES...: writes NAME.ini
    local name=$1
    shift
    { printf '; a test sweep\n[sweep]\npreset = %s\n[set]\n' "$presets/strong_acid_1d"
      while [ "$1" != -- ]; do printf '%s\n' "$1"; shift; done
      shift
      printf '[axes]\n'
      printf '%s\n' "$@"; } >"$name.ini"
}

# ---- bad files: FILE:LINE: message, exit 2, nothing written
bad() {  # bad NAME LINE REGEX: the sweep file NAME.ini is refused at LINE
    run --output "$1.csv" "$1.ini"
    check "$1: exit 2" status_is 2
    check "$1: one line FILE:LINE: message" one_line_matching "^$1.ini:$2: $3"
    check "$1: nothing written" eval "[ ! -e $1.csv ] && [ ! -e $1.csv.parts ]"
}
sweep_file unknown_key -- 'acid.phi_x = 1:2:3'
bad unknown_key 6 "unknown preset key 'acid.phi_x'"
sweep_file out_of_range -- 'model.r = 1250:125000:3 log' 'acid.phi_i = 6e-3, 2'
bad out_of_range 7 "acid.phi_i"
sweep_file bad_range -- 'acid.phi_i = 6e-5:6e-3'
bad bad_range 6 "acid.phi_i: expected start:stop:count"
sweep_file bad_log -- 'acid.phi_i = 0:6e-3:3 log'
bad bad_log 6 "acid.phi_i: a log axis needs start and stop > 0"
sweep_file bad_set 'model.nu = lots' -- 'acid.phi_i = 6e-5, 6e-3'
bad bad_set 5 "model.nu: 'lots' is not a number"
sweep_file twice 'acid.phi_i = 1e-3' -- 'acid.phi_i = 6e-5, 6e-3'
bad twice 7 "acid.phi_i is set twice"
sweep_file cross 'event.phi_i = 1e-3' -- 'event.time = 1, 30'
bad cross 7 "event"
printf '[sweep]\npreset = x\n  [axes]\n' >indented.ini
bad indented 3 "indented line"
printf '[sweep]\npreset = %s\n[axes]\n' "$presets/strong_acid_1d" >no_axis.ini
bad no_axis 0 "no axis"

# ---- a 3 x 3 sweep: rows against --summary of the same point
sweep_file small 'run.t_end = 1.5' -- 'acid.phi_i = 6e-5:6e-3:3 log' 'model.r = 1250:125000:3 log'
run small.ini
check "small: exit 0" status_is 0
check "small: header and 9 rows" eval '[ "$(wc -l <small.csv)" -eq 10 ]'
check "small: every point ok" eval '[ "$(grep -c ",ok," small.csv)" -eq 9 ]'
check "small: the middle axis value is tidy" grep -q '^0.0006,12500,ok,' small.csv
check "small: progress on stderr" grep -q "9 of 9 points, 0 failed" err
check "small: timing on stderr" grep -q "ms CPU per run, threads busy" err
"$gelview" --headless "$presets/strong_acid_1d" --until 1.5 --set acid.phi_i=0.006 \
    --set model.r=1250 --summary s.json --quiet </dev/null
check "small: the row has --summary's h0, h_peak, t_peak, release, h_end, dw" python3 - <<'PY'
import csv, json
d = json.load(open("s.json"))
row = next(r for r in csv.DictReader(open("small.csv"))
           if r["acid.phi_i"] == "0.006" and r["model.r"] == "1250")
rel = d["bound_cu"]["release"]
want = {"h0": d["h0"], "h_peak": d["h_peak"], "t_peak": d["t_peak"], "h_end": d["h_end"],
        "t_release_50": rel[0].get("t"), "t_release_90": rel[1].get("t"),
        "dw": d["hysteresis"]["dw"]}
for k, v in want.items():  # the row has 10 digits, the summary 17; not reached: empty
    if (v is None) != (row[k] == "") or (v is not None and abs(float(row[k]) - v) > 1e-9 * abs(v)):
        raise SystemExit(f"{k}: row {row[k]}, summary {v}")
if abs(float(row["swelling"]) - (d["h_peak"] - d["h0"])) > 1e-9:
    raise SystemExit("swelling is not h_peak - h0")
PY

# ---- the record beside the CSV: version, the sweep file, the preset as applied, the columns
meta_ok() {  # meta_ok CSV SWEEPFILE: CSV.meta.json is the sweep's record
    python3 - "$1" "$2" "$("$gelview" --version | head -1)" <<'PY'
import csv, json, sys
path, sweep, version = sys.argv[1:]
m = json.load(open(path + ".meta.json"))
fail = lambda why: sys.exit(f"{path}.meta.json: {why}")
if "gelview " + m["gelview_version"] != version: fail(f"version {m['gelview_version']}")
if m["sweep"] != open(sweep).read(): fail("not the sweep file's text")
if m["command"][:2] != ["gelview", "sweep"]: fail(f"command {m['command']}")
header = next(csv.reader(open(path)))
if [c["name"] for c in m["columns"]] != header: fail(f"columns {m['columns']}")
if not all(c["unit"] for c in m["columns"]): fail("a column without its unit")
if "\nt_end = 1.5 " not in m["preset"]: fail("the preset text lacks [set]'s run.t_end")
if [a["key"] for a in m["axes"]] != header[:len(m["axes"])]: fail(f"axes {m['axes']}")
if "solver.rtol" not in m["solver"] or not m["date"]: fail("no solver settings or date")
PY
}
check "small: its record" meta_ok small.csv small.ini
check "small: no temporary record left" eval '[ -z "$(ls | grep "meta.json.meta.json")" ]'

# ---- thread counts give the same file
run --threads 1 --output one.csv small.ini
check "one thread: exit 0" status_is 0
check "one thread: the same CSV" cmp small.csv one.csv

# ---- 2D points, one per thread (one core each): the same rows on 1 and 2 threads
printf '[sweep]\npreset = %s\n[set]\nrun.t_end = 0.01\ngrid.nx = 16\n[axes]\nmodel.nu = 0, 225\n' \
    "$presets/strong_acid" >film.ini
run film.ini
check "film: exit 0" status_is 0
check "film: two points ok" eval '[ "$(grep -c ",ok," film.csv)" -eq 2 ]'
check "film: the film's columns" eval 'head -n 1 film.csv | grep -q ",t_peak_2,t_max_leaves_centre,t_flow_reversal,qz_up_max,flow_sign_changes,range_max,t_range_max,steps,"'
check "column sweep: no film columns" eval '! head -n 1 small.csv | grep -q t_flow_reversal'
"$gelview" --headless "$presets/strong_acid" --until 0.01 --set grid.nx=16 --summary f.json \
    --quiet </dev/null
check "film: the row has --summary's film quantities" python3 - <<'PY'
import csv, json
f = json.load(open("f.json"))["film"]
row = next(r for r in csv.DictReader(open("film.csv")) if r["model.nu"] == "225")
for k in ("t_max_leaves_centre", "t_flow_reversal", "qz_up_max", "range_max", "t_range_max"):
    want = f.get(k)  # absent: not reached, an empty cell
    if (want is None) != (row[k] == "") or (want is not None and abs(float(row[k]) - want) > 1e-9 * abs(want)):
        raise SystemExit(f"{k}: row {row[k]!r}, summary {want}")
if int(row["flow_sign_changes"]) != f["flow_sign_changes"]:
    raise SystemExit("flow_sign_changes")
PY
run --threads 1 --output film1.csv film.ini
check "film on one thread: the same CSV" cmp film.csv film1.csv

# ---- resume: the rows there are kept, a torn last row is cut, the rest run
head -n 6 small.csv >resumed.csv
printf '0.006,1250,ok,0.9' >>resumed.csv
echo stale >resumed.csv.meta.json
run --output resumed.csv small.ini
check "resume: exit 0" status_is 0
check "resume: the record rewritten" meta_ok resumed.csv small.ini
check "resume: 4 runs" grep -q "sweep: 4 runs in" err
check "resume: the same CSV" cmp small.csv resumed.csv
run --output resumed.csv small.ini
check "resume of a finished sweep: nothing runs" eval '! grep -q "runs in" err && cmp small.csv resumed.csv'
sweep_file other 'run.t_end = 1.5' -- 'acid.phi_i = 6e-5:6e-3:3 log' 'model.nu = 0, 225'
run --output small.csv other.ini
check "another sweep's CSV: exit 2" status_is 2
check "another sweep's CSV: one line" one_line_matching "^small.csv:1: not the header"
check "another sweep's CSV: its record kept" meta_ok small.csv small.ini

# ---- a failed point is a row with its reason, the sweep goes on
sweep_file failing 'run.t_end = 0.002' 'run.output_dt = 0.0005' 'solver.method = 6' -- \
    'solver.fixed_dt = 4.6e-7, 7.7e-7'
run failing.ini
check "failing: exit 0" status_is 0
check "failing: the stable point ok" grep -q '^4.6e-07,ok,' failing.csv
check "failing: the unstable one failed with its reason" grep -Eq '^7.7e-07,failed,.*,"run failed at t = ' failing.csv
check "failing: counted" grep -q "1 failed" err

# ---- Ctrl-C: whole rows, exit 130, and the same command finishes it
sweep_file long 'run.t_end = 4' -- 'acid.phi_i = 6e-5:6e-3:12 log' 'model.r = 1250:125000:12 log'
"$gelview" sweep --threads 1 long.ini <null >out 2>err &
pid=$!
while kill -0 $pid 2>/dev/null && { [ ! -s long.csv ] || [ "$(wc -l <long.csv)" -lt 3 ]; }; do
    sleep 0.05
done
kill -INT $pid
wait $pid
status=$?
check "ctrl-c: exit 130" status_is 130
check "ctrl-c: says how to go on" grep -q "run the same command again" err
check "ctrl-c: whole rows only" awk -F, 'NF != 24 { exit 1 }' long.csv
check "ctrl-c: the last byte is a newline" eval '[ "$(tail -c 1 long.csv | od -An -c | tr -d " ")" = "\n" ]'
check "ctrl-c: fewer than all rows" eval '[ "$(wc -l <long.csv)" -lt 145 ]'
run long.ini
check "ctrl-c, then again: exit 0" status_is 0
check "ctrl-c, then again: all 144 points" eval '[ "$(wc -l <long.csv)" -eq 145 ]'
sed -n 2p long.csv | cut -d, -f1,2 >first_point
check "ctrl-c, then again: in point order" eval '[ "$(cat first_point)" = "6e-05,1250" ]'

# ---- --jobs under GNU parallel, --collect: the same CSV as in-process
if command -v parallel >/dev/null; then
    run --jobs --output jobs.csv small.ini
    check "jobs: exit 0" status_is 0
    check "jobs: one line per point" eval '[ "$(wc -l <out)" -eq 9 ]'
    check "jobs: self-contained (absolute paths)" grep -q "^'/.*' sweep --point --set 'acid.phi_i=6e-05' --set 'model.r=1250' --result '/.*/jobs.csv.parts/point_0000000.csv' '/.*/small.ini'$" out
    parallel -j 2 <out >/dev/null 2>perr
    check "jobs: GNU parallel ran them" eval '[ "$(ls jobs.csv.parts/point_*.csv | wc -l)" -eq 9 ]'
    check "jobs: no temporary files left" eval '! ls jobs.csv.parts | grep -q tmp'
    run --jobs --output jobs.csv small.ini
    check "jobs again: nothing left to do" eval '[ ! -s out ]'
    run --collect --output jobs.csv small.ini
    check "collect: exit 0" status_is 0
    check "collect: the in-process sweep's CSV" cmp small.csv jobs.csv
    check "collect: the record" meta_ok jobs.csv small.ini
    rm jobs.csv jobs.csv.parts/point_0000004.csv
    run --collect --output jobs.csv small.ini
    check "collect with a point missing: exit 1" status_is 1
    check "collect with a point missing: says so" one_line_matching "1 has no result yet"
else
    echo "GNU parallel not found (apt-get install parallel): its checks are left out"
fi
run --point --set acid.phi_i=0.001 --set model.r=1250 --result p.csv small.ini
check "point not on the grid: exit 2" status_is 2
check "point not on the grid: nothing written" eval '[ ! -e p.csv ]'

# A sweep over the film's h and b quantities runs the reduced film (model auto): the record
# says so, and its heights are the reduced film's (a one-point run of it, explicitly); with
# the flow's columns (the default: every quantity) it runs the full film.
printf '[sweep]\npreset = %s\nquantities = h_peak, t_peak, t_release_50\n[set]\nrun.t_end = 0.1\ngrid.nx = 16\n[axes]\nmodel.nu = 225\n' \
    "$presets/strong_acid" >hb.ini
run -o hb.csv hb.ini
check "film sweep: exit 0" status_is 0
check "film sweep: the record names the reduced film" python3 -c '
import json, sys
m = json.load(open("hb.csv.meta.json"))
sys.exit(not m.get("model", "").startswith("reduced film, no advection"))'
"$gelview" --headless "$presets/strong_acid" --until 0.1 --set grid.nx=16 --quiet \
    --set model.lateral_mechanics=reduced --set model.advection=off --summary hb1.json 2>/dev/null
check "film sweep: h_peak is the reduced film's" python3 -c '
import csv, json, sys
row = next(csv.DictReader(open("hb.csv")))
s = json.load(open("hb1.json"))
sys.exit(abs(float(row["h_peak"]) - s["h_peak"]) > 1e-9)'
check "film sweep: only the columns asked for" eval \
    '[ "$(head -n 1 hb.csv)" = "model.nu,status,h_peak,t_peak,t_release_50,steps,rejected,reason" ]'
check "film sweep with the flow's columns: the full film" python3 -c '
import json, sys
m = json.load(open("film.csv.meta.json"))
sys.exit(not m.get("model", "").startswith("full Biot film"))'
printf '[sweep]\npreset = %s\nquantities = h_peak, tau\n[axes]\nmodel.nu = 225\n' "$presets/strong_acid" >badq.ini
bad badq 3 "quantities: unknown quantity 'tau' \\(known: h0, h_peak"

echo "$failures of $checks checks failed"
[ "$failures" -eq 0 ]
