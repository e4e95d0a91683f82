#!/bin/bash
# gelview fit and optimize: the shipped recovery (gelview's own noisy curve: the truth in the
# 95 % intervals, gamma and chi within 2 %), its outputs (the fitted preset runs), a flagged
# parameter, a small constrained optimization, and bad input (FILE:LINE, exit 2, nothing
# written). Usage: fit.sh GELVIEW PRESETS_DIR
set -u
gelview=$(cd "$(dirname "$1")" && pwd)/$(basename "$1") presets=$(cd "$2" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(cd "$(dirname "$0")" && pwd)/checks.sh"
cd "$work" || exit 1
: >null
run() {
    "$gelview" "$@" <null >out 2>err
    status=$?
}
json() {  # json FILE EXPR: prints the python expression over the JSON r
    python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print($2)" "$1"
}

# ---- the recovery: presets/fits/recover.fit
run fit "$presets/fits/recover.fit" -o rec.json --threads 2
check "recover: exit 0" status_is 0
for f in rec.json rec.preset rec.residuals.csv rec.gp; do
    check "recover: $f written" test -s "$f"
done
check "recover: converged" [ "$(json rec.json 'r["converged"]')" = True ]
for kv in model.gamma=6 model.chi=3.2 model.r=20000; do
    k=${kv%=*} v=${kv#*=}
    check "recover: $k = $v inside its 95 % interval" \
        [ "$(json rec.json "r['parameters']['$k']['ci95'][0] <= $v <= r['parameters']['$k']['ci95'][1]")" = True ]
done
for kv in model.gamma=6 model.chi=3.2; do
    k=${kv%=*} v=${kv#*=}
    check "recover: $k within 2 % of $v" \
        [ "$(json rec.json "abs(r['parameters']['$k']['value'] / $v - 1) < 0.02")" = True ]
done
check "recover: dof = 600 - 3" [ "$(json rec.json 'r["dof"]')" = 597 ]
check "recover: correlation 3 x 3 with unit diagonal" \
    [ "$(json rec.json 'all(abs(r["correlation"]["matrix"][i][i] - 1) < 1e-12 for i in range(3))')" = True ]
check "recover: provenance" [ "$(json rec.json '"gelview_version" in r["provenance"]')" = True ]
check "recover: residuals CSV has 300 rows" [ "$(grep -c '^[0-9]' rec.residuals.csv)" = 300 ]
"$gelview" --headless rec.preset --quiet --until 1 --csv fitted.csv <null 2>err
check "recover: the fitted preset runs" eval "[ \$? = 0 ] && [ -s fitted.csv ]"

# ---- identifiability: h alone over the slow tail cannot pin r
{ echo 't,h'; awk -F, '/^[0-9]/ && $1 >= 3 { print $1 "," $2 }' "$presets/fits/recover_noisy.csv"; } >tail.csv
printf '[fit]\npreset = %s/strong_acid_1d\ndata = tail.csv\n[set]\nrun.t_end = 6\n[free]\nmodel.chi = 0.5:10\nmodel.r = 1000:100000\n' "$presets" >tail.fit
run fit tail.fit -q
check "tail: exit 0" status_is 0
check "tail: r flagged" [ "$(json tail.json 'r["parameters"]["model.r"]["identifiable"]')" = False ]
check "tail: chi pinned" [ "$(json tail.json 'r["parameters"]["model.chi"]["identifiable"]')" = True ]
run fit tail.fit
check "tail: the flag on stderr" grep -q "warning: the data cannot pin model.r" err

# ---- optimize: a small budget, a constraint that binds
printf '[optimize]\npreset = strong_acid_1d\nobjective = max strain.rate_max_per_s\nevaluations = 40\n[set]\nrun.t_end = 4\n[free]\nmodel.nu = 50:600\n[constraints]\nstrain.peak <= 0.06\n' >opt.ini
run optimize opt.ini -q
check "optimize: exit 0" status_is 0
for f in opt.json opt.preset opt.history.csv; do check "optimize: $f written" test -s "$f"; done
check "optimize: the constraint holds" [ "$(json opt.json 'r["constraints"][0]["holds"] and r["constraints"][0]["value"] <= 0.06 * (1 + 1e-6)')" = True ]
check "optimize: within the budget" [ "$(json opt.json 'r["evaluations"] <= 40')" = True ]
check "optimize: history has every evaluation" \
    [ "$(($(wc -l <opt.history.csv) - 1))" = "$(json opt.json 'r["evaluations"]')" ]

# ---- failed runs (imex beyond its stability limit) are infeasible points; the search goes on
printf '[optimize]\npreset = strong_acid_1d\nobjective = max strain.peak\nevaluations = 20\n[set]\nrun.t_end = 2\nsolver.method = imex\n[free]\nsolver.fixed_dt = 0.0002:0.02:0.001\n' >unstable.ini
run optimize unstable.ini -q
check "unstable: exit 0" status_is 0
check "unstable: some runs failed, a best point found" \
    [ "$(json unstable.json 'r["failed_evaluations"] > 0 and r["found"]')" = True ]
check "unstable: failures in the history with their reason" grep -q ',failed,"run failed at t = ' unstable.history.csv

# ---- bad input: FILE:LINE, exit 2, nothing written
bad() {  # bad FILE LINE_ORIGIN REGEX [optimize]
    run "${4:-fit}" "$1" -o badout.json
    check "$1: exit 2" status_is 2
    check "$1: one line $2: ..." one_line_matching "^$2: $3"
    check "$1: nothing written" eval "! ls badout* >/dev/null 2>&1"
}
fitfile() {  # fitfile NAME DATA FREE_LINES...
    local name=$1 data=$2
    shift 2
    { printf '[fit]\npreset = %s/strong_acid_1d\ndata = %s\n[set]\nrun.t_end = 6\n[free]\n' "$presets" "$data"
      printf '%s\n' "$@"; } >"$name"
}
printf 't,h\n0.1,0.9\n0.2,abc\n' >cell.csv
fitfile cell.fit cell.csv 'model.gamma = 1:20'
bad cell.fit cell.csv:3 "h: "
printf 't,h\n0.1,0.9\n0.1,0.91\n' >order.csv
fitfile order.fit order.csv 'model.gamma = 1:20'
bad order.fit order.csv:3 "t = 0.1 does not increase"
printf '# comment\nt,h,sigma_h\n0.1,0.9,0.01\n0.2,0.9,0\n' >sigma.csv
fitfile sigma.fit sigma.csv 'model.gamma = 1:20'
bad sigma.fit sigma.csv:4 "a sigma must be > 0"
printf 't,h\n0.1,0.9\n7,0.91\n' >late.csv
fitfile late.fit late.csv 'model.gamma = 1:20'
bad late.fit late.csv:3 "t = 7 is after run.t_end = 6"
printf 't,h,sigma_h\n0.1,0.9,-0.01\n' >neg.csv
fitfile neg.fit neg.csv 'model.gamma = 1:20'
bad neg.fit neg.csv:2 "a sigma must be > 0"
printf 't,h\n0.1,0.9\n0.2,0.91\n0.3,0.92\n' >ok.csv
fitfile key.fit ok.csv 'model.gama = 1:20'
bad key.fit key.fit:7 "unknown preset key 'model.gama'"
fitfile lohi.fit ok.csv 'model.gamma = 20:1'
bad lohi.fit lohi.fit:7 "model.gamma: lo = 20 must be below hi = 1"
fitfile start.fit ok.csv 'model.gamma = 1:20:30'
bad start.fit start.fit:7 "model.gamma: the start 30 is outside 1:20"
fitfile start2.fit ok.csv 'model.gamma = 6:20'
bad start2.fit start2.fit:7 "model.gamma: the start 5.2389 is outside 6:20"
printf '[optimize]\npreset = strong_acid_1d\nobjective = max strain.rate_max\n[free]\nmodel.nu = 50:600\n' >obj.ini
bad obj.ini obj.ini:3 "'strain.rate_max' is no number of --summary" optimize
printf '[optimize]\npreset = strong_acid_1d\nobjective = max strain.peak\n[free]\nmodel.nu = 50:600\n[constraints]\nfilm.range_max <= 1\n' >con.ini
bad con.ini con.ini:7 "'film.range_max' is no number of --summary" optimize

echo "$checks checks, $failures failures"
[ "$failures" -eq 0 ]
