#!/bin/bash
# gelview --vtk and --profiles: the files ParaView and plotting tools read.
# Usage: vtk.sh GELVIEW PRESETS_DIR PYTHON3 (a python3 with VTK's bindings, python3-vtk9)
# vtk_check.py (beside this script) reads the series with VTK's own readers and checks the
# blocks, arrays, ranges, the seam, the .pvd's times against the CSV, and the gel's deformed
# top surface against --profiles. Exits 1 if any check failed.
set -u
gelview=$1 presets=$2 python=$3
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=1  # I/O tests: no spinning threads on a loaded machine
. "$here/checks.sh"

run() {
    "$gelview" "$@" </dev/null >"$work/out" 2>"$work/err"
    status=$?
}
absent() { [ ! -e "$1" ] || { echo "  $1 exists"; false; }; }
# The grids: 32 gel + 76 supernatant cells in the 1D preset, 36 + 90 in the 2D one.
structure() {  # structure NAME NX EVERY GEL SUP: DIR, CSV and profiles of one run, named NAME
    "$python" "$here/vtk_check.py" "$work/$1" "$work/$1.csv" "$work/$1.prof" "$2" "$4" "$5" "$3"
}
field() {  # field FILE NAME: the column NAME of FILE's second line (its first row)
    awk -F, -v name="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) k = i }
        NR == 2 { print $k; exit }' "$1"
}

# ---- 1D: the column one point wide (x = 0 and 1) ----
run --headless "$presets/strong_acid_1d" --until 0.05 --quiet --csv "$work/1d.csv" \
    --profiles "$work/1d.prof" --vtk "$work/1d" --vtk-every 1
check "1D: exit 0" status_is 0
check "1D: 6 outputs of 3 files and gel.pvd" eval '[ "$(ls "$work/1d" | wc -l)" -eq 19 ]'
check "1D: no temporary files left" eval '! ls -a "$work/1d" | grep -q tmp'
check "1D: VTK's reader" structure 1d 1 1 32 76
check "1D profiles: the header" eval '[ "$(head -1 "$work/1d.prof")" = "t,z,b,beta,c,a,u_z,p" ]'
check "1D profiles: 6 outputs of 108 lines" eval '[ "$(wc -l <"$work/1d.prof")" -eq $((1 + 6 * 108)) ]'
check "1D profiles: b, beta, u_z, p empty above the gel (line 33 of an output)" eval \
    '[ "$(sed -n 34p "$work/1d.prof" | cut -d, -f3,4,7,8)" = ",,," ]'
check "1D CSV: h_max = h, x_h_max = 0" eval \
    '[ "$(field "$work/1d.csv" h_max)" = "$(field "$work/1d.csv" h)" ] && [ "$(field "$work/1d.csv" x_h_max)" = 0 ]'
check "1D: field data provenance, the run's record" "$python" -c '
import json, re, struct, sys, zlib
d = open(sys.argv[1], "rb").read()
off = int(re.search(rb"Name=\"provenance\"[^>]*offset=\"([0-9]+)\"", d).group(1))
raw = d[d.index(b"<AppendedData encoding=\"raw\">"):]
raw = raw[raw.index(b"_") + 1 + off:]
n = struct.unpack("<4I", raw[:16])[3]
r = json.loads(zlib.decompress(raw[16:16 + n]).rstrip(b"\0"))
sys.exit(r["format"] != "gelview provenance 1" or r["outputs"]["vtk"] != sys.argv[2])' \
    "$work/1d/gel_00002_gel.vts" "$work/1d"

# ---- 2D: the film at t = 0.3, its bump over the centre ----
run --headless "$presets/strong_acid" --set grid.nx=16 --until 0.3 --set run.output_dt=0.1 --quiet \
    --csv "$work/2d.csv" --profiles "$work/2d.prof" --vtk "$work/2d"
check "2D: exit 0" status_is 0
check "2D: VTK's reader" structure 2d 16 1 36 90
check "2D profiles: the header" eval \
    '[ "$(head -1 "$work/2d.prof")" = "t,x,h,bound_cu,bound_acid,vx_interface,vz_interface" ]'
check "2D: the highest point at t = 0.3 is over the centre (x = 1250)" eval \
    '[ "$(tail -1 "$work/2d.csv" | cut -d, -f10)" = 1250 ]'
centre_matches() {  # the profiles' line at x = Lambda/2 against the CSV's centre band, every row
    awk -F, 'FNR == 1 { for (i = 1; i <= NF; i++) col[FILENAME, $i] = i; next }
        FILENAME ~ /csv$/ { h[$1] = $col[FILENAME, "h"]; b[$1] = $col[FILENAME, "bound_cu"]; next }
        $col[FILENAME, "x"] == 1250 { n++; t = $1
            if ((h[t] - $col[FILENAME, "h"]) ^ 2 > 1e-12 || (b[t] - $col[FILENAME, "bound_cu"]) ^ 2 > 1e-12) {
                print "  t = " t ": h " h[t] " / " $col[FILENAME, "h"]; bad = 1 } }
        END { exit bad || n != 4 }' "$work/2d.csv" "$work/2d.prof"
}
check "2D profiles: at x = Lambda/2, h and bound_cu of the CSV's centre band (1e-6)" centre_matches
check "2D: velocity declared as the vectors" grep -q 'Vectors="velocity"' "$work/2d/gel_00003_gel.vts"

# ---- the default cadence: the frame times (render.frame_every = 0.05: every 5th row) ----
run --headless "$presets/strong_acid_1d" --until 0.105 --quiet --csv "$work/ev.csv" \
    --profiles "$work/ev.prof" --vtk "$work/ev"
check "default cadence: exit 0" status_is 0
check "default cadence: rows 0, 5, 10 and the last (0.105)" structure ev 1 5 32 76
run --headless "$presets/strong_acid_1d" --until 0.105 --quiet --csv "$work/ev4.csv" \
    --profiles "$work/ev4.prof" --vtk "$work/ev4" --vtk-every 4
check "--vtk-every 4: rows 0, 4, 8 and the last (0.105)" structure ev4 1 4 32 76

# ---- bad input: one line, exit 2, nothing written ----
: >"$work/a_file"
run --headless "$presets/strong_acid_1d" --until 0.05 --csv "$work/bad.csv" --vtk "$work/a_file"
check "--vtk FILE: exit 2" status_is 2
check "--vtk FILE: one line" one_line_matching "^gelview: --vtk $work/a_file: .*not a directory"
check "--vtk FILE: no CSV" absent "$work/bad.csv"
run --headless "$presets/strong_acid_1d" --until 0.05 --csv "$work/bad.csv" --vtk "$work/v" --vtk-every 0
check "--vtk-every 0: exit 2" status_is 2
check "--vtk-every 0: one line" one_line_matching "^gelview: --vtk-every 0: "
check "--vtk-every 0: no CSV, no directory" eval 'absent "$work/bad.csv" && absent "$work/v"'
run --headless "$presets/strong_acid_1d" --until 0.05 --vtk-every 2
check "--vtk-every without --vtk: exit 2" status_is 2
run --headless "$presets/strong_acid_1d" --until 0.05 --csv "$work/bad.csv" --profiles -
check "--profiles -: exit 2, one line" eval 'status_is 2 && one_line_matching "^gelview: --profiles -: "'
check "--profiles -: no CSV" absent "$work/bad.csv"

# ---- --help names the options of vtk.sh and checkpoint.sh, and every profile column ----
run --help
for word in "--vtk DIR" "--vtk-every N" "--profiles FILE" "--checkpoint FILE" "--checkpoint-every N" \
    "--resume FILE" 130/143 "x/Lambda = 0.5 +- 1e-4" vx_interface vz_interface bound_acid h_max x_h_max; do
    check "--help mentions $word" grep -q -- "$word" "$work/out"
done

echo "$failures of $checks checks failed"
[ "$failures" -eq 0 ]
