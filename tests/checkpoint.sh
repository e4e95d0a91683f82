#!/bin/bash
# gelview --checkpoint / --resume. Usage: checkpoint.sh GELVIEW PRESETS_DIR PYTHON3
# A run stopped (at --until T/2, or by SIGTERM) and resumed must write the same CSV, byte for
# byte, as a run that went through, for the 1D column and the 2D film (a small grid); corrupt
# and mismatched checkpoints are refused with one line, exit 2, and nothing written.
set -u
gelview=$1 presets=$2 python=$3
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=1  # I/O tests: no spinning threads on a loaded machine
. "$here/checks.sh"

run() {
    "$gelview" --headless --quiet "$@" </dev/null >"$work/out" 2>"$work/err"
    status=$?
}
same() { cmp "$1" "$2" || { diff "$1" "$2" | head -4; false; }; }  # files, not pipes
field() { sed -n "s/^$2 //p" "$1" | head -1; }  # field CHECKPOINT NAME: a header value

one_d=$presets/strong_acid_1d
two_d=("$presets/strong_acid" --set grid.nx=8)

# ---- 1D: to T = 0.4 straight, and to 0.2 then resumed to 0.4 ----
run "$one_d" --until 0.4 --csv "$work/ref.csv" --checkpoint "$work/ref.ck" --checkpoint-every 10
check "1D reference: exit 0" status_is 0
check "1D reference: checkpoint at the last row" eval '[ "$(field "$work/ref.ck" row)" = 40 ]'
check "1D reference: magic line" eval '[ "$(head -1 "$work/ref.ck")" = "gelview-checkpoint 2" ]'
check "1D reference: the snapshot's integrator" eval '[ "$(field "$work/ref.ck" snapshot_method)" = esdirk32 ]'
check "1D reference: no temporary file left" eval '[ -z "$(ls "$work" | grep "^ref.ck.tmp")" ]'
run "$one_d" --until 0.2 --csv "$work/a.csv" --checkpoint "$work/a.ck" --checkpoint-every 10 \
    --vtk "$work/a_vtk" --vtk-every 1
check "1D to T/2: exit 0" status_is 0
check "1D to T/2: checkpoint at row 20, 21 CSV rows" eval \
    '[ "$(field "$work/a.ck" row)" = 20 ] && [ "$(field "$work/a.ck" csv_rows)" = 21 ]'
cp "$work/a.ck" "$work/a_first.ck"
echo "0.3,garbage" >>"$work/a.csv"  # a row after the checkpoint: the resume cuts it off
run "$one_d" --until 0.4 --csv "$work/a.csv" --resume "$work/a.ck" --checkpoint-every 10 \
    --vtk "$work/a_vtk" --vtk-every 1
check "1D resumed: exit 0" status_is 0
check "1D resumed: the CSV equals the uninterrupted run's, byte for byte" same "$work/ref.csv" "$work/a.csv"
check "1D resumed: checkpoints went on into the --resume file" eval '[ "$(field "$work/a.ck" row)" = 40 ]'
pvd_times() {  # pvd_times DIR CSV: DIR/gel.pvd lists the CSV's times, each once, in order
    "$python" - "$@" <<'PY'
import csv, os, sys, xml.etree.ElementTree as ET
sets = ET.parse(os.path.join(sys.argv[1], "gel.pvd")).getroot().iter("DataSet")
listed = [(float(s.get("timestep")), s.get("file")) for s in sets]
rows = [float(r[0]) for r in list(csv.reader(open(sys.argv[2])))[1:]]
ok = len(listed) == len(rows) and all(abs(t - r) <= 1e-12 for (t, _), r in zip(listed, rows))
ok = ok and len({f for _, f in listed}) == len(listed)
sys.exit(0 if ok and all(os.path.exists(os.path.join(sys.argv[1], f)) for _, f in listed) else 1)
PY
}
check "1D resumed: gel.pvd lists every row's time once" pvd_times "$work/a_vtk" "$work/ref.csv"

# to a new CSV: the rows after the checkpoint, under a header. (The same --checkpoint-every:
# saving makes the solver rebuild its Jacobian, so equal rows need equal checkpoint rows.)
run "$one_d" --until 0.4 --csv "$work/new.csv" --resume "$work/a_first.ck" --checkpoint "$work/n.ck" \
    --checkpoint-every 10
check "1D resumed to a new CSV: exit 0" status_is 0
sed -n '1p;23,$p' "$work/ref.csv" >"$work/ref_tail.csv"
check "1D resumed to a new CSV: header + rows 21..40" same "$work/ref_tail.csv" "$work/new.csv"

# ---- 2D (nx = 8): to 0.2 straight, and to 0.1 then resumed ----
run "${two_d[@]}" --until 0.2 --csv "$work/ref2.csv" --checkpoint "$work/ref2.ck" --checkpoint-every 5
check "2D reference: exit 0" status_is 0
run "${two_d[@]}" --until 0.1 --csv "$work/b.csv" --checkpoint "$work/b.ck" --checkpoint-every 5
check "2D to T/2: exit 0" status_is 0
run "${two_d[@]}" --until 0.2 --csv "$work/b.csv" --resume "$work/b.ck" --checkpoint-every 5
check "2D resumed: exit 0" status_is 0
check "2D resumed: the CSV equals the uninterrupted run's, byte for byte" same "$work/ref2.csv" "$work/b.csv"

# ---- across the acid-replacement event (weak acid, event.time = 8.4): stopped at the event's
# output row (the state just after the replacement, the frozen 2D flow from before it) ----
for scene in weak_acid_1d weak_acid; do
    args=("$presets/$scene" --set grid.nx=8)
    run "${args[@]}" --until 9 --csv "$work/w_ref.csv" --checkpoint "$work/w_ref.ck" --checkpoint-every 20
    check "$scene reference: exit 0" status_is 0
    run "${args[@]}" --until 8.4 --csv "$work/w.csv" --checkpoint "$work/w.ck" --checkpoint-every 20
    run "${args[@]}" --until 9 --csv "$work/w.csv" --resume "$work/w.ck" --checkpoint-every 20
    check "$scene stopped at the event, resumed: exit 0" status_is 0
    check "$scene stopped at the event, resumed: the same CSV" same "$work/w_ref.csv" "$work/w.csv"
done

# ---- 2D stopped by SIGTERM, resumed. Both runs checkpoint every row, so the row the signal
# lands on is one the reference saved at too; the stopped run is headed for t = 500, so that
# it is surely still running when the signal comes, and resumed only to the reference's end.
run "${two_d[@]}" --until 0.5 --csv "$work/ref3.csv" --checkpoint "$work/ref3.ck" --checkpoint-every 1
check "2D every-row reference: exit 0" status_is 0
"$gelview" --headless --quiet "${two_d[@]}" --until 500 --csv "$work/c.csv" \
    --checkpoint "$work/c.ck" --checkpoint-every 1 </dev/null >"$work/out" 2>"$work/err" &
pid=$!
for _ in $(seq 500); do  # until 5 rows are out (or 10 s)
    [ -f "$work/c.csv" ] && [ "$(wc -l <"$work/c.csv")" -ge 6 ] && break
    sleep 0.02
done
kill -TERM "$pid"
wait "$pid"
status=$?
check "SIGTERM: exit 143" status_is 143
check "SIGTERM: one line saying where it stopped" one_line_matching \
    "^gelview: stopped by SIGTERM at t = [0-9.]+: checkpoint $work/c.ck written \(row [0-9]+\)"
rows=$(($(wc -l <"$work/c.csv") - 1))
check "SIGTERM: the CSV ends at the checkpoint's row ($rows rows, before t = 0.5)" eval \
    '[ "$(field "$work/c.ck" csv_rows)" = "$rows" ] && [ "$rows" -lt 51 ]'
run "${two_d[@]}" --until 0.5 --csv "$work/c.csv" --resume "$work/c.ck" --checkpoint-every 1
check "SIGTERM resumed: exit 0" status_is 0
check "SIGTERM resumed: the CSV equals the uninterrupted run's" same "$work/ref3.csv" "$work/c.csv"

# SIGINT: the same, status 130
"$gelview" --headless --quiet "${two_d[@]}" --until 500 --csv "$work/i.csv" --checkpoint "$work/i.ck" \
    </dev/null >"$work/out" 2>"$work/err" &
pid=$!
for _ in $(seq 500); do  # the handlers are in place before the CSV is opened
    [ -f "$work/i.csv" ] && [ "$(wc -l <"$work/i.csv")" -ge 3 ] && break
    sleep 0.02
done
kill -INT "$pid"
wait "$pid"
status=$?
check "SIGINT: exit 130" status_is 130
check "SIGINT: one line" one_line_matching "^gelview: stopped by SIGINT at t = [0-9.e+]+: checkpoint"
check "SIGINT: the checkpoint at the CSV's last row" eval \
    '[ "$(field "$work/i.ck" csv_rows)" = "$(($(wc -l <"$work/i.csv") - 1))" ]'

# ---- refused: corrupt, mismatched, or not matching the CSV; nothing is written ----
refused() {  # refused NAME REGEX CHECKPOINT ARGS...: exit 2, one line, the CSV untouched
    local name=$1 regex=$2 ck=$3
    shift 3
    cp "$work/a_half.csv" "$work/r.csv"
    run "$@" --csv "$work/r.csv" --resume "$ck"
    check "$name: exit 2" status_is 2
    check "$name: one line" one_line_matching "^gelview: --resume $ck: $regex"
    check "$name: CSV untouched" cmp -s "$work/a_half.csv" "$work/r.csv"
}
run "$one_d" --until 0.2 --csv "$work/a_half.csv" --checkpoint "$work/h.ck" --checkpoint-every 10
size=$(stat -c %s "$work/h.ck")

cp "$work/h.ck" "$work/magic.ck" && printf 'X' | dd of="$work/magic.ck" bs=1 seek=0 conv=notrunc status=none
refused "bad magic" "not a gelview checkpoint" "$work/magic.ck" "$one_d" --until 0.4
head -c 3000 "$work/h.ck" >"$work/trunc.ck"
refused "truncated" "truncated checkpoint: 3000 of $size bytes" "$work/trunc.ck" "$one_d" --until 0.4
cp "$work/h.ck" "$work/flip.ck"
printf '\x55' | dd of="$work/flip.ck" bs=1 seek=$((size - 100)) conv=notrunc status=none
refused "a changed byte" "corrupt checkpoint: checksum mismatch" "$work/flip.ck" "$one_d" --until 0.4
sed 's/^gelview-checkpoint 2$/gelview-checkpoint 7/' "$work/h.ck" >"$work/ver.ck"
refused "another version" "checkpoint version 7" "$work/ver.ck" "$one_d" --until 0.4
refused "a missing file" "cannot open" "$work/none.ck" "$one_d" --until 0.4
"$python" "$here/faults/craft.py" "$work/h.ck" "$work/method.ck" method
refused "a snapshot of another integrator" \
    "corrupt checkpoint: the snapshot is of solver.method bdf2, its configuration says esdirk32" \
    "$work/method.ck" "$one_d" --until 0.4
"$python" "$here/faults/craft.py" "$work/h.ck" "$work/rk45.ck" unknown_method
refused "an integrator this gelview lacks" "the snapshot is of integrator 'rk45', which" \
    "$work/rk45.ck" "$one_d" --until 0.4
"$python" "$here/faults/craft.py" "$work/h.ck" "$work/v1.ck" untagged
cp "$work/a_half.csv" "$work/v1.csv" && cp "$work/a_half.csv" "$work/v2.csv" && cp "$work/h.ck" "$work/v2.ck"
run "$one_d" --until 0.4 --csv "$work/v1.csv" --resume "$work/v1.ck"
check "version 1 (untagged): resumed as the configured method" status_is 0
check "version 1: checkpoints on as version 2" eval '[ "$(head -1 "$work/v1.ck")" = "gelview-checkpoint 2" ]'
run "$one_d" --until 0.4 --csv "$work/v2.csv" --resume "$work/v2.ck"
check "version 1: the CSV equals the tagged checkpoint's resume" same "$work/v1.csv" "$work/v2.csv"
refused "another --set" "the checkpoint was made with model.gamma = 5.2389, but now model.gamma = 5 \(--set model.gamma=5\)" \
    "$work/h.ck" "$one_d" --until 0.4 --set model.gamma=5
refused "another preset" "the checkpoint was made with scene.geometry = column, but now scene.geometry = film" \
    "$work/h.ck" "${two_d[@]}" --until 0.4
refused "an end before the checkpoint" "the checkpoint is at t = 0.2, after the end of the run" \
    "$work/h.ck" "$one_d" --until 0.1
cp "$work/ref.ck" "$work/nocsv.ck"
run "$one_d" --until 0.45 --resume "$work/nocsv.ck"  # checkpoints on into nocsv.ck, with no CSV
refused "an existing CSV the checkpoint does not know" "the checkpoint was written without a CSV file" \
    "$work/nocsv.ck" "$one_d" --until 0.5
sed -i 's/^0.1,/0.1000,/' "$work/a_half.csv"  # the CSV is not the one the checkpoint knows
refused "a changed CSV" ".*r.csv does not start with the 21 rows" "$work/h.ck" "$one_d" --until 0.4

run "$one_d" --until 0.1 --csv "$work/z.csv" --checkpoint "$work/z.ck" --checkpoint-every 0
check "--checkpoint-every 0: exit 2, one line, nothing written" eval \
    'status_is 2 && one_line_matching "^gelview: --checkpoint-every 0: " && [ ! -e "$work/z.csv" ] && [ ! -e "$work/z.ck" ]'

echo "$failures of $checks checks failed"
[ "$failures" -eq 0 ]
