#!/bin/bash
# gelview --vtk: the files ParaView reads. Usage: vtk.sh GELVIEW PRESETS_DIR PYTHON3
# vtk_check.py (beside this script) checks the XML structure, the dimensions, the arrays'
# value counts and the .pvd's times against the CSV. Exits 1 if any check failed.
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
# The grid: 36 gel + 90 supernatant cells in both presets.
structure() {  # structure DIR CSV NX [EVERY]
    "$python" "$here/vtk_check.py" "$1" "$2" "$3" 126 36 "${4:-1}"
}

# ---- 1D: the column as a 1-cell-wide grid, one file per output row ----
run --headless "$presets/strong_acid_1d" --until 0.05 --quiet --csv "$work/1d.csv" --vtk "$work/1d"
check "1D: exit 0" status_is 0
check "1D: 6 files and gel.pvd" eval '[ "$(ls "$work/1d" | wc -l)" -eq 7 ]'
check "1D: no temporary files left" eval '! ls -a "$work/1d" | grep -q tmp'
check "1D: structure" structure "$work/1d" "$work/1d.csv" 2
check "1D: field data provenance, the run's record" "$python" -c '
import base64, json, struct, sys, xml.etree.ElementTree as ET
a = ET.parse(sys.argv[1]).find("RectilinearGrid/FieldData/DataArray[@Name=\"provenance\"]")
raw = base64.b64decode("".join(a.text.split()))
n, = struct.unpack("<I", raw[:4])
r = json.loads(raw[4:4 + n].rstrip(b"\0"))
sys.exit(r["format"] != "gelview provenance 1" or r["outputs"]["vtk"] != sys.argv[2])' \
    "$work/1d/gel_00002.vtr" "$work/1d"

# ---- 2D: nx x 1 x n points, velocity as a vector ----
run --headless "$presets/strong_acid" --set grid.nx=8 --until 0.03 --quiet --csv "$work/2d.csv" \
    --vtk "$work/2d"
check "2D: exit 0" status_is 0
check "2D: structure" structure "$work/2d" "$work/2d.csv" 8
check "2D: velocity declared as the vectors" grep -q 'Vectors="velocity"' "$work/2d/gel_00003.vtr"

# ---- --vtk-every: every N rows and the last one ----
run --headless "$presets/strong_acid_1d" --until 0.105 --quiet --csv "$work/ev.csv" --vtk "$work/ev" \
    --vtk-every 4
check "--vtk-every 4: exit 0" status_is 0
check "--vtk-every 4: rows 0, 4, 8 and the last (0.105)" structure "$work/ev" "$work/ev.csv" 2 4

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

# ---- --help names the options of vtk.sh and checkpoint.sh ----
run --help
for word in "--vtk DIR" "--vtk-every N" "--checkpoint FILE" "--checkpoint-every N" "--resume FILE" 130/143; do
    check "--help mentions $word" grep -q -- "$word" "$work/out"
done

echo "$failures of $checks checks failed"
[ "$failures" -eq 0 ]
