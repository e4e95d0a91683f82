#!/bin/bash
# Makes recover_noisy.csv: gelview's own strong_acid_1d column at gamma = 6, chi = 3.2,
# r = 20000 (the truth recover.fit must find), 300 points t = 0.02 .. 6, with seeded
# Gaussian noise: sigma_h = 2e-3 H, sigma_bound_cu = 2e-4 volume fraction x H.
# Usage: bash make_data.sh [GELVIEW [SEED [OUT]]] (from this folder; SEED 1, OUT recover_noisy.csv).
set -euo pipefail
gelview=${1:-../../build/gelview}
seed=${2:-1}
out=${3:-recover_noisy.csv}
clean=$(mktemp)
trap 'rm -f "$clean" "$clean.meta.json"' EXIT
"$gelview" --headless ../strong_acid_1d --quiet --set model.gamma=6 --set model.chi=3.2 \
    --set model.r=20000 --set run.t_end=6 --set run.output_dt=0.02 --csv "$clean"
python3 - "$clean" "$seed" > "$out" <<'PY'
import csv, random, sys
random.seed(int(sys.argv[2]))
rows = list(csv.DictReader(open(sys.argv[1])))
print("# gelview strong_acid_1d, gamma = 6, chi = 3.2, r = 20000, seeded noise (make_data.sh, seed " + sys.argv[2] + ")")
print("t,h,sigma_h,bound_cu,sigma_bound_cu")
for r in rows[1:]:
    h = float(r["h"]) + random.gauss(0, 2e-3)
    b = float(r["bound_cu"]) + random.gauss(0, 2e-4)
    print(f"{float(r['t']):.6g},{h:.7f},0.002,{b:.7f},0.0002")
PY
