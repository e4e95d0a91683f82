#!/bin/bash
# The gelview command line, end to end. Usage: cli.sh GELVIEW PRESETS_DIR
# Each check prints FAIL with what it saw; the script exits 1 if any check failed.
set -u
gelview=$(realpath "$1") presets=$(realpath "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(cd "$(dirname "$0")" && pwd)/checks.sh"

# The renderer (OSMesa, and with it LLVM) is a module loaded only by runs that render: the
# executable itself must not link it, or every CSV-only run pays LLVM's start-up.
check "gelview does not link OSMesa" bash -c "! ldd '$gelview' | grep -q libOSMesa"

# run ARGS...: runs gelview (stdin not a terminal), keeping status, stdout and stderr.
run() {
    "$gelview" "$@" <"$work/null" >"$work/out" 2>"$work/err"
    status=$?
}
: >"$work/null"

lines() { wc -l <"$1"; }
has() { grep -q -- "$1" "$2"; }
absent() { [ ! -e "$1" ] || { echo "  $1 exists"; false; }; }

# ---- bad input: exit 2, one line FILE:LINE: message, no CSV file ----
printf '; a bad preset\n[model]\ngamma = 1\nnot_a_key = 3\n' >"$work/bad.ini"
run --headless "$work/bad.ini" --csv "$work/bad.csv"
check "unknown key: exit 2" status_is 2
check "unknown key: one line FILE:4:" one_line_matching "^$work/bad.ini:4: .*not_a_key"
check "unknown key: no CSV created" absent "$work/bad.csv"

printf '[model]\ngamma = 1.0abc\n' >"$work/num.ini"
run --headless "$work/num.ini" --csv "$work/num.csv"
check "malformed number: exit 2" status_is 2
check "malformed number: one line FILE:2:" one_line_matching "^$work/num.ini:2: .*1\.0abc"
check "malformed number: no CSV created" absent "$work/num.csv"

run --headless "$work/missing.ini" --csv "$work/missing.csv"
check "missing preset: exit 2" status_is 2
check "missing preset: one line FILE:0:" one_line_matching "^$work/missing.ini:0: cannot open"
check "missing preset: no CSV created" absent "$work/missing.csv"

run --headless "$presets/strong_acid_1d" --set model.xi_a=-1 --csv "$work/set.csv"
check "bad --set: exit 2" status_is 2
check "bad --set: one line naming it" one_line_matching "^gelview: --set model.xi_a=-1: .*out of range"
check "bad --set: no CSV created" absent "$work/set.csv"

sed 's/^mechanics = linear/mechanics = finite/' "$presets/strong_acid" > "$work/film_finite.ini"
line=$(grep -n '^mechanics = finite' "$work/film_finite.ini" | cut -d: -f1)
run --headless "$work/film_finite.ini" --csv "$work/film_finite.csv"
check "finite strain on a film: exit 2" status_is 2
check "finite strain on a film: FILE:LINE" one_line_matching "^$work/film_finite.ini:$line: model.mechanics = finite is the column's only"
check "finite strain on a film: no CSV created" absent "$work/film_finite.csv"

run --headless "$presets/weak_acid_1d" --until 5 --csv "$work/until.csv"
check "--until before the event: exit 2" status_is 2
check "--until before the event: blamed" one_line_matching "^gelview: --until 5: event.time = 8.4"
check "--until before the event: no CSV created" absent "$work/until.csv"

printf '[scene]\n\ndimension = 2\n[grid]\nnx = 30\n' >"$work/2d.ini"
run --headless "$work/2d.ini" --csv "$work/2d.csv"
check "2D grid.nx not a multiple of 4: exit 2" status_is 2
check "2D grid.nx: one line FILE:5: naming grid.nx" one_line_matching "^$work/2d.ini:5: .*grid.nx"
check "2D grid.nx: no CSV created" absent "$work/2d.csv"

# scene.geometry = column | film; the old scene.dimension (1, 2) is still read.
run --headless "$presets/strong_acid_1d" --until 0.01 --set scene.geometry=film --set grid.nx=8 --csv "$work/g.csv" --quiet
check "scene.geometry=film: a film" eval 'grep -q "geometry = film" "$work/g.csv.meta.json" && [ "$(head -1 "$work/g.csv" | tr -cd , | wc -c)" -gt 5 ]'
run --headless "$presets/strong_acid" --until 0.01 --set scene.dimension=1 --csv "$work/g1.csv" --quiet
check "scene.dimension=1: the column, written as scene.geometry" grep -q "geometry = column" "$work/g1.csv.meta.json"

# "Did you mean": the nearest key, section, option or shipped preset by edit distance.
run --headless "$presets/strong_acid_1d" --set model.gama=5 --csv "$work/dym.csv"
check "did you mean: a --set key" one_line_matching "^gelview: --set model.gama=5: unknown key 'model.gama' \(did you mean 'model.gamma'\?\); gelview --help-keys lists them"
printf '[modle]\ngamma = 1\n' >"$work/dym1.ini"
run --headless "$work/dym1.ini"
check "did you mean: a section" one_line_matching "^$work/dym1.ini:2: unknown section \[modle\] \(did you mean 'model'\?\)"
printf '[model]\ngama = 1\n' >"$work/dym2.ini"
run --headless "$work/dym2.ini"
check "did you mean: a key in its section" one_line_matching "^$work/dym2.ini:2: unknown key 'gama' in \[model\] \(did you mean 'gamma'\?\)"
printf '[model]\nzzzzzz = 1\n' >"$work/dym3.ini"
run --headless "$work/dym3.ini"
check "did you mean: nothing near, no guess" one_line_matching "^$work/dym3.ini:2: unknown key 'zzzzzz' in \[model\]; gelview --help-keys lists them$"
run --headless "$presets/strong_acid_1d" --sumary x
check "did you mean: an option" one_line_matching "unknown option '--sumary'; did you mean '--summary'\?"
run --headless strong_acd_1d
check "did you mean: a shipped preset" one_line_matching "^strong_acd_1d:0: cannot open: .*did you mean 'strong_acid_1d'\?"

# --help-keys --json: every key with its unit, range, default, meaning, layer and how it applies.
run --help-keys --json
check "--help-keys --json: every key, with its fields" python3 -c '
import json, sys
keys = json.load(open(sys.argv[1]))
k = {d["name"]: d for d in keys}
g, m = k["model.gamma"], k["solver.method"]
sys.exit(not (len(keys) > 40 and g["unit"] == "pbar" and g["layer"] == "physics"
              and g["applies"] == "live" and g["default"] == 5.2389 and g["range"]["max"] == 1000
              and m["default"] == "esdirk32" and m["applies"] == "restart"
              and "bdf2" in [v["name"] for v in m["values"]] and k["render.width"]["layer"] == "render"))' "$work/out"
run --json
check "--json alone: exit 2" status_is 2
check "--json alone: one line" one_line_matching "json goes with --help-keys"
# The manual page: every subcommand, examples, and the build's date.
run --man
check "man: the subcommands" eval 'grep -q "^.SH SUBCOMMANDS" "$work/out" && grep -q "gelview fit FITFILE" "$work/out" && grep -q "gelview sweep" "$work/out"'
check "man: examples" grep -q "^.SH EXAMPLES" "$work/out"
check "man: dated" grep -Eq '^\.TH GELVIEW 1 "20[0-9]{2}-[0-9]{2}-[0-9]{2}"' "$work/out"

# The film's model options: names (or numbers), auto the shipped default.
printf '[scene]\ndimension = 2\n[model]\nlateral_mechanics = sideways\n' >"$work/lat.ini"
run --headless "$work/lat.ini" --csv "$work/lat.csv"
check "unknown model value: exit 2" status_is 2
check "unknown model value: one line FILE:4: with the values" \
    one_line_matching "^$work/lat.ini:4: model.lateral_mechanics: 'sideways' is not one of auto, reduced, full"
check "unknown model value: no CSV created" absent "$work/lat.csv"
run --headless "$presets/strong_acid" --set model.advection=2 --csv "$work/adv.csv"
check "model value out of range: exit 2" status_is 2
check "model value out of range: one line" one_line_matching "^gelview: --set model.advection=2: .*auto, off, on"
check "model value out of range: no CSV created" absent "$work/adv.csv"
# solver.method and the render fields by name, numbers still read; a wrong name lists them.
run --headless "$presets/strong_acid_1d" --until 0.02 --set solver.method=bdf2 --set solver.fixed_dt=0.01 \
    --set render.gel_field=pressure --csv "$work/bdf2.csv"
run --headless "$presets/strong_acid_1d" --until 0.02 --set solver.method=2 --set solver.fixed_dt=0.01 \
    --set render.gel_field=4 --csv "$work/bdf2n.csv"
check "solver.method=bdf2 runs as solver.method=2" eval '[ "$status" -eq 0 ] && cmp -s "$work/bdf2.csv" "$work/bdf2n.csv"'
run --headless "$presets/strong_acid_1d" --set solver.method=rk4 --csv "$work/rk4.csv"
check "unknown method: one line with the methods" \
    one_line_matching "^gelview: --set solver.method=rk4: solver.method: 'rk4' is not one of esdirk32, bdf1, bdf2, cn, imex, strang, euler"
run --headless "$presets/strong_acid_1d" --set solver.method=cn --csv "$work/cn.csv"
check "a fixed-step method without fixed_dt: named in the line" one_line_matching "solver.method = cn is a fixed-step method"
run --headless "$presets/strong_acid" --set render.speed_min=1 --set render.speed_max=0.5 --csv "$work/speed.csv"
check "render settings checked by the render layer: one line" \
    one_line_matching "^gelview: --set render.speed_max=0.5: render.speed_min = 1 is not below render.speed_max = 0.5"

# auto on the column: the column (nothing chosen, nothing said); on the film, the CSV's flux
# column needs the full film; an explicit reduced film is honoured with one warning per kind.
run --headless "$presets/strong_acid_1d" --until 0.1 --set model.lateral_mechanics=auto --csv "$work/c.csv"
check "auto on the column: exit 0" status_is 0
check "auto on the column: no model line" eval '! grep -q "model:" "$work/err"'
run --headless "$presets/strong_acid" --until 0.02 --set grid.nx=16 --csv "$work/f.csv"
check "film --csv: the full film" grep -q "^gelview: model: full Biot film, no advection (auto: --csv" "$work/err"
check "film --csv: recorded in the provenance" grep -q '"model": "full Biot film' "$work/f.csv.meta.json"
run --headless "$presets/strong_acid" --until 0.02 --set grid.nx=16 --quiet \
    --set model.lateral_mechanics=reduced --csv "$work/r.csv"
check "explicit reduced film: exit 0" status_is 0
check "explicit reduced film: one warning naming the output, the quantity and the error" \
    one_line_matching "^gelview: warning: --csv shows the flow .* reduced film, no advection holds only to 86 % of its peak and 0.07 tau"
run --headless "$presets/strong_acid" --until 0.02 --set grid.nx=16 --quiet --checkpoint "$work/ck"
check "film with no shown output: exit 0, silent" eval '[ "$status" -eq 0 ] && [ ! -s "$work/err" ]'

run --headless "$presets/strong_acid_1d" --frobnicate
check "unknown option: exit 2" status_is 2
check "unknown option: one line" one_line_matching "unknown option '--frobnicate'"

run --headless
check "no preset: exit 2" status_is 2
check "no preset: one line gelview:" one_line_matching "^gelview: no preset given"

run --headless "$presets/strong_acid_1d" --csv
check "missing value: exit 2 and one line" eval 'status_is 2 && one_line_matching "^gelview: --csv needs a value"'
run --headless "$presets/strong_acid_1d" --quiet=yes
check "a flag given a value: exit 2 and one line" eval 'status_is 2 && one_line_matching "^gelview: --quiet takes no value"'
run --headless "$presets/strong_acid_1d" -x
check "unknown short option: one line" eval 'status_is 2 && one_line_matching "^gelview: unknown option .-x."'

# ---- getopt_long: --opt=value, short forms, --, clustered flags ----
run --headless --until=0.02 --csv="$work/eq.csv" -q -- "$presets/strong_acid_1d"
check "--opt=value and --: exit 0" status_is 0
check "--opt=value and --: 3 rows" eval '[ "$(lines "$work/eq.csv")" -eq 4 ]'
run -q --headless -u 0.02 -c - -s model.gamma=1 "$presets/strong_acid_1d"
check "short forms: exit 0 and the CSV on stdout" eval '[ "$status" -eq 0 ] && [ "$(lines "$work/out")" -eq 4 ]'
run -h
check "-h: exit 0 and the usage" eval '[ "$status" -eq 0 ] && head -1 "$work/out" | grep -q "^Usage: gelview"'
run -V
check "-V: exit 0 and a version" eval '[ "$status" -eq 0 ] && grep -Eq "^gelview [0-9]" "$work/out"'

# ---- help and version ----
run --help
check "--help: exit 0" status_is 0
for word in --headless --csv --set --until --quiet --version --frames --movie --vtk --checkpoint \
    --help-keys --man --list-presets bound_cu c_interface; do
    check "--help mentions $word" has "$word" "$work/out"
done
check "--help: within 80 columns" awk 'length > 80 { print "  " length ": " $0; bad = 1 } END { exit bad }' "$work/out"
check "--help: the usage names --frames, --movie, --vtk, --checkpoint" eval \
    'sed -n "/^Usage/,/^\$/p" "$work/out" | grep -q -- "--frames" &&
     sed -n "/^Usage/,/^\$/p" "$work/out" | grep -q -- "--movie" &&
     sed -n "/^Usage/,/^\$/p" "$work/out" | grep -q -- "--vtk" &&
     sed -n "/^Usage/,/^\$/p" "$work/out" | grep -q -- "--checkpoint"'
run --help-keys
check "--help-keys: exit 0" status_is 0
for word in model.gamma run.output_dt event.time; do
    check "--help-keys mentions $word" has "$word" "$work/out"
done
check "--help-keys lists units and ranges" grep -Eq '^model\.xi_a +D +\(0, 1e\+06\]' "$work/out"
check "--help-keys: the method's default and names" eval 'grep -Eq "^solver\.method +- +integer 0\.\.6 +esdirk32\$" "$work/out" &&
    grep -q "one of b, c, a, speed, pressure" "$work/out" && grep -q "esdirk32, bdf1, bdf2, cn, imex, strang, euler" "$work/out"'

# ---- the manual page: every option, preset key, CSV column and panel key, valid roff ----
run --man
man_page=$work/out
check "--man: exit 0 and a .TH header" eval '[ "$status" -eq 0 ] && head -1 "$man_page" | grep -q "^\.TH GELVIEW 1"'
check "--man: every option" eval '"$gelview" --help | grep -Eo -- "--[a-z-]+" | sort -u | sed "s/-/\\\\-/g" |
    while read -r o; do grep -qF -- "$o" "$man_page" || { echo "  missing $o"; exit 1; }; done'
check "--man: the preset keys, CSV columns and panel keys" eval 'grep -q "^\.B model\.xi_a\$" "$man_page" &&
    grep -q "^\.B c_interface\$" "$man_page" && grep -q "^\.B space\$" "$man_page"'
check "--man: enumerated keys with their names and named defaults" eval \
    'grep -q "one of esdirk32, bdf1, bdf2, cn, imex, strang, euler\. Unit: .*default esdirk32\." "$man_page" &&
     grep -q "one of b, c, a, speed, pressure\. Unit: .*default speed\." "$man_page"'
if command -v groff >/dev/null; then
    check "--man: groff reads it without a warning" eval '[ -z "$(groff -man -ww -z -Tutf8 "$man_page" 2>&1)" ]'
fi
run --version
check "--version: exit 0 and a version" eval '[ "$status" -eq 0 ] && grep -Eq "^gelview [0-9]" "$work/out"'
# Built from git (vcs_tag): a second line with the commit (git describe: the hash's first 12
# digits, "-dirty" for uncommitted changes), and the same in the provenance record.
commit=$(sed -n 's/^commit //p' "$work/out")
if head=$(git -C "$presets/.." rev-parse HEAD 2>/dev/null); then
    check "--version: the commit it was built from" eval '[ "${commit:0:12}" = "${head:0:12}" ]'
else
    check "--version: no commit line outside git" [ -z "$commit" ]
fi

# ---- shipped presets by name (here the source tree's, this being the uninstalled build) ----
run --list-presets
check "--list-presets: names with descriptions" eval '[ "$status" -eq 0 ] && grep -q "^strong_acid_1d  *strong acid, 1D" "$work/out"'
cd "$work" || exit 1
run --headless strong_acid_1d --until 0.02 --quiet --csv "$work/byname.csv"
check "a preset by name from another directory" eval '[ -f "$work/byname.csv" ] && [ "$(lines "$work/byname.csv")" -eq 4 ]'
printf '[run]\nt_end = 0.01\n' >"$work/strong_acid_1d"
run --headless strong_acid_1d --quiet --csv "$work/local.csv"
check "a file in the working directory wins over the shipped preset" eval '[ "$(lines "$work/local.csv")" -eq 3 ]'
run --headless no_such_preset
check "an unknown name: exit 2, one line" eval 'status_is 2 && one_line_matching "^no_such_preset:0: .*--list-presets"'
cd - >/dev/null || exit 1

# ---- without --headless and without a terminal: a hint, exit 2, nothing written ----
run "$presets/strong_acid_1d" --csv "$work/tty.csv"
check "no terminal: exit 2" status_is 2
check "no terminal: one line hinting at --headless" one_line_matching "--headless"
check "no terminal: no CSV created" absent "$work/tty.csv"

# ---- a short run: the CSV ----
run --headless "$presets/strong_acid_1d" --until 0.1 --csv "$work/a.csv"
csv=$work/a.csv
check "run: exit 0" status_is 0
check "run: header" grep -q '^t,h,bound_cu,cu_total,acid_total,p_avg,' <(head -1 "$csv")
check "run: 11 rows for t = 0..0.1" eval '[ "$(lines "$csv")" -eq 12 ]'
check "run: first row at t = 0" eval '[ "$(sed -n 2p "$csv" | cut -d, -f1)" = 0 ]'
check "run: rows every 0.01 without drift" awk -F, 'NR > 1 { k = NR - 2; d = $1 - k * 0.01;
    if (d > 1e-12 || d < -1e-12) { print "  row " NR ": t = " $1; bad = 1 } } END { exit bad }' "$csv"
check "run: 13 columns in every row" awk -F, 'NF != 13 { bad = 1 } END { exit bad }' "$csv"
check "run: h(0) = 1 - gamma phi*/2" awk -F, 'NR == 2 { d = $2 - 0.9057; exit !(d < 1e-3 && d > -1e-3) }' "$csv"
check "run: summary with peak h on stderr, nothing on stdout" eval 'has "peak h" "$work/err" && [ ! -s "$work/out" ]'
check "run: every line on stderr starts with gelview:" eval '! grep -v "^gelview: " "$work/err"'

run --headless "$presets/strong_acid_1d" --until 0.105 --quiet --csv "$work/b.csv"
check "odd end time: exit 0" status_is 0
check "odd end time: last row at t = 0.105" eval '[ "$(tail -1 "$work/b.csv" | cut -d, -f1)" = 0.105 ]'
check "odd end time: 12 rows" eval '[ "$(lines "$work/b.csv")" -eq 13 ]'
check "--quiet: nothing on stdout or stderr" eval '[ ! -s "$work/out" ] && [ ! -s "$work/err" ]'

run --headless "$presets/strong_acid_1d" --until 0.02 --quiet --csv -
check "--csv -: header and 3 rows on stdout" eval '[ "$status" -eq 0 ] && [ "$(lines "$work/out")" -eq 4 ] && head -1 "$work/out" | grep -q "^t,h,"'

# ---- provenance: the record beside the CSV, and --replay from it ----
run --headless "$presets/strong_acid_1d" --until 0.05 --set model.xi_a=500 --quiet --csv "$work/p.csv"
meta=$work/p.csv.meta.json
check "provenance: a record beside the CSV" [ -f "$meta" ]
for field in '"format": "gelview provenance 1"' '"gelview_version": "' '"date": "' '"model.xi_a=500"' \
    '"solver.rtol": ' '"name": "bound_cu"' '"unit": "volume fraction x H"' 'xi_a = 500 ' 't_end = 0.05 ' \
    ${commit:+"\"commit\": \"$commit\""}; do
    check "provenance: the record has $field" grep -qF -- "$field" "$meta"
done
run --headless --replay "$meta" --quiet --csv "$work/replay.csv"
check "--replay: exit 0 and the same CSV byte for byte" eval 'status_is 0 && cmp "$work/p.csv" "$work/replay.csv"'
run --headless --replay "$meta" --quiet --csv "$work/p.csv"
check "--replay over its own record's CSV: refused" eval 'status_is 2 && one_line_matching "^gelview: --csv .*p\.csv\.meta\.json"'
printf '{"format": "something else"}\n' >"$work/other.json"
run --headless --replay "$work/other.json" --csv "$work/other.csv"
check "--replay of another JSON: exit 2, one line, no CSV" eval 'status_is 2 &&
    one_line_matching "^$work/other.json:0: not a gelview record" && [ ! -e "$work/other.csv" ]'
run --headless --replay "$meta" "$presets/strong_acid_1d"
check "--replay and a preset: exit 2" status_is 2
run --headless "$presets/strong_acid_1d" --until 0.05 --quiet --profiles "$work/p.prof"
check "provenance: a record beside --profiles, with the profile columns and units" eval \
    'grep -q "\"name\": \"beta\"" "$work/p.prof.meta.json" && grep -q "\"unit\": \"pbar\"" "$work/p.prof.meta.json"'
run --headless "$presets/strong_acid_1d" --until 0.02 --quiet --csv -
check "--csv -: no record written" eval '[ ! -e "$work/-.meta.json" ] && [ ! -e "./-.meta.json" ]'

# ---- a failing run: exit 1, when and why on stderr, the rows before the failure kept ----
# The step floor is raised above what the integrator needs; which values make it collapse
# depends on the solver, so each case first checks that it did fail.
fail_case() {  # fail_case NAME MIN_ROWS PRESET ARGS...
    local name=$1 min_rows=$2 preset=$3
    shift 3
    run --headless "$presets/$preset" --csv "$work/$name.csv" --quiet "$@"
    local f=$work/$name.csv
    check "$name: exit 1" status_is 1
    check "$name: one line saying when and why" one_line_matching '^gelview: run failed at t = [0-9.e+-]+: .*step'
    local t_fail
    t_fail=$(sed -n 's/^gelview: run failed at t = \([0-9.e+-]*\):.*/\1/p' "$work/err")
    check "$name: CSV header kept" grep -q '^t,h,bound_cu,' <(head -1 "$f")
    check "$name: at least $min_rows rows kept" eval '[ "$(($(lines "$f") - 1))" -ge '"$min_rows"' ]'
    check "$name: failure time on stderr" [ -n "$t_fail" ]
    check "$name: rows up to the failure time ${t_fail:-?}" awk -F, -v tf="${t_fail:-0}" \
        'NR > 1 { last = $1; if ($1 > tf + 1e-9) bad = 1 } END { exit bad || last < tf - 0.01 - 1e-9 }' "$f"
}
fail_case collapse_at_start 1 strong_acid_1d --set solver.dt_min=0.5 --set solver.rtol=1e-9
fail_case collapse_at_event 800 weak_acid_1d --set solver.dt_min=1e-3

echo "$failures of $checks checks failed"
[ "$failures" -eq 0 ]
