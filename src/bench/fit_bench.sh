#!/bin/bash
# Speed of gelview fit and optimize (docs/fit.md "Speed"); prints its figures, passes or
# fails nothing.
#   1. presets/fits/recover.fit (3 parameters, 300 points of h and bound_cu) on one thread:
#      wall and CPU time of REPEAT runs.
#   2. presets/optimize/rate.opt (2 parameters, one constraint) against a 32 x 32 sweep of
#      the same box: the sweep's best feasible point, the search's, and their evaluations.
# Usage: fit_bench.sh GELVIEW PRESETS_DIR [REPEAT]
set -eu
gelview=$(realpath "$1") presets=$(realpath "$2") repeat=${3:-5}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
for i in $(seq "$repeat"); do
    /usr/bin/time -f "fit run $i: %e s wall, %U s user" "$gelview" fit -q --threads 1 \
        "$presets/fits/recover.fit" -o fit.json
done 2>&1
python3 -c 'import json; r = json.load(open("fit.json")); print("fit: %d runs, %d Jacobians" % (r["evaluations"], r["jacobians"]))'

# the same box, [set] and constraint as rate.opt, on a 32 x 32 grid
printf '[sweep]\npreset = %s/strong_acid_1d\nquantities = strain_rate_max, strain_peak\n[set]\nrun.t_end = 4\n[axes]\nmodel.nu = 50:600:32\nacid.phi_i = 5e-4:6e-3:32\n' \
    "$presets" >map.ini
/usr/bin/time -f "sweep 32 x 32: %e s wall" "$gelview" sweep -q -o map.csv map.ini 2>&1
/usr/bin/time -f "optimize: %e s wall" "$gelview" optimize -q "$presets/optimize/rate.opt" -o opt.json 2>&1
python3 - <<'PY'
import csv, json
rows = [r for r in csv.DictReader(open("map.csv")) if r["status"] == "ok" and float(r["strain_peak"]) <= 0.06]
best = max(rows, key=lambda r: float(r["strain_rate_max"]))
o = json.load(open("opt.json"))
print("sweep: 1024 runs, best feasible strain_rate_max = %.6g at nu = %s, phi_i = %s (strain_peak %s)"
      % (float(best["strain_rate_max"]), best["model.nu"], best["acid.phi_i"], best["strain_peak"]))
print("optimize: %d runs, strain.rate_max_per_s = %.6g at %s (constraint %s), %.3f %% of the sweep's best"
      % (o["evaluations"], o["objective"], o["best"], o["constraints"][0]["value"],
         100 * o["objective"] / float(best["strain_rate_max"])))
PY
