#!/bin/bash
# Are recover.fit's 95 % intervals right? The same fit over noise seeds 1 .. N (make_data.sh):
# how often each truth lies inside its interval, and the largest relative error.
# Usage: bash coverage.sh [GELVIEW [N]] (from this folder; N = 20). Results: docs/fit.md.
set -euo pipefail
gelview=$(realpath "${1:-../../build/gelview}") n=${2:-20}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for s in $(seq "$n"); do
    bash make_data.sh "$gelview" "$s" "$work/data.csv"
    sed "s|recover_noisy.csv|$work/data.csv|; s|^preset = .*|preset = $PWD/../strong_acid_1d|" \
        recover.fit >"$work/f.fit"
    "$gelview" fit -q "$work/f.fit" -o "$work/r$s.json"
done
python3 - "$work" "$n" <<'PY'
import json, sys
work, n = sys.argv[1], int(sys.argv[2])
truth = {"model.gamma": 6, "model.chi": 3.2, "model.r": 20000}
for k, v in truth.items():
    ps = [json.load(open(f"{work}/r{s}.json"))["parameters"][k] for s in range(1, n + 1)]
    inside = sum(p["ci95"][0] <= v <= p["ci95"][1] for p in ps)
    worst = max(abs(p["value"] / v - 1) for p in ps)
    print(f"{k}: truth inside the 95 % interval {inside} of {n}, largest error {100 * worst:.2f} %")
PY
