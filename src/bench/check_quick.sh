#!/bin/bash
# gelview-bench --quick, then: every scene's CSV has the documented columns and at least one
# successful row, and every successful row has finite, non-negative errors; the stability and
# reference tables have a row per scene (the finite-strain column has no stability probes); every scene's CSV has its provenance record beside it;
# with gnuplot, every chart exists.
# usage: check_quick.sh GELVIEW_BENCH OUT_DIR
set -u
bench=$1 out=$2
rm -rf "$out"
"$bench" --quick --out "$out" > "$out.log" 2>&1 || { cat "$out.log"; echo "FAIL: gelview-bench exited $?"; exit 1; }
header='scene,method,sweep,setting,value,gel_cells,sup_cells,nx,unknowns,steps,rejected,newton,linear,factorizations,median_s,runs,err_h_max,err_bound_cu_max,status,err_h_time,median_cpu_s'
fail=0
for scene in strong_acid_1d strong_acid_1d_finite weak_acid_1d strong_acid weak_acid; do
  f=$out/$scene.csv
  [ "$(head -1 "$f")" = "$header" ] || { echo "FAIL: $f header: $(head -1 "$f")"; fail=1; continue; }
  awk -F, -v f="$f" 'NR > 1 && $19 == "ok" { ok++; if (!($17 >= 0 && $17 < 1 && $18 >= 0 && $18 < 1 && $15 > 0)) { print "FAIL: " f ": row " NR ": " $0; bad = 1 } }
    END { if (!ok) { print "FAIL: " f ": no successful row"; bad = 1 } exit bad }' "$f" || fail=1
  grep -q '"format": "gelview provenance 1"' "$f.meta.json" && grep -q '"name": "median_cpu_s"' "$f.meta.json" ||
    { echo "FAIL: $f.meta.json: no provenance record with the columns"; fail=1; }
  [ $scene = strong_acid_1d_finite ] || grep -q "^$scene," "$out/stability.csv" ||
    { echo "FAIL: no stability row for $scene"; fail=1; }
  grep -q "^$scene," "$out/reference.csv" || { echo "FAIL: no reference row for $scene"; fail=1; }
done
if command -v gnuplot > /dev/null; then
  for png in wp_strong_acid_1d wp_weak_acid_1d wp_strong_acid convergence stability; do
    [ -s "$out/$png.png" ] || { echo "FAIL: chart $png.png missing"; fail=1; }
  done
fi
[ $fail = 0 ] && echo "bench quick: CSVs and charts complete" || cat "$out.log"
exit $fail
