#!/bin/bash
# Behaviour before and after a refactoring: runs two gelview binaries on every shipped preset
# with every integrator and every output that a run can write (CSV, profiles, summary,
# checkpoint, VTK, frames, a sweep), and compares what they wrote byte for byte (PNG frames
# by their image data, provenance records and the VTK files' field data without the date and
# command line). Prints one line per difference and exits 1 if there was any.
#
# usage: compare_outputs.sh OLD_GELVIEW NEW_GELVIEW PRESETS_DIR [--quick]
#   --quick: the adaptive integrator and the frames only (about a minute of CPU)
set -u
old=$(realpath "$1") new=$(realpath "$2") presets=$(realpath "$3") quick=${4:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
differences=0 runs=0

# The data of a PNG (its IDAT chunks) or a JSON record without what names the run's moment.
canonical() {
    case "$1" in
    *.png) python3 -c 'import struct, sys
d = open(sys.argv[1], "rb").read()[8:]
while d:
    n, kind = struct.unpack(">I4s", d[:8])
    if kind == b"IDAT":
        sys.stdout.buffer.write(d[8:8 + n])
    d = d[12 + n:]' "$1" ;;
    *.json) python3 -c 'import json, sys
def strip(d):  # what names the moment of the run, at any depth (a summary holds a record)
    if isinstance(d, dict):
        return {k: strip(v) for k, v in d.items()
                if k not in ("date", "command", "outputs", "gelview_version")}
    return [strip(v) for v in d] if isinstance(d, list) else d
print(json.dumps(strip(json.load(open(sys.argv[1]))), sort_keys=True))' "$1" ;;
    *.vts|*.vtr) /usr/bin/python3 -c 'import sys
from vtkmodules.vtkIOXML import vtkXMLStructuredGridReader, vtkXMLRectilinearGridReader
import struct
r = (vtkXMLStructuredGridReader if sys.argv[1].endswith(".vts") else vtkXMLRectilinearGridReader)()
r.SetFileName(sys.argv[1])
r.Update()
g = r.GetOutput()
out = sys.stdout.buffer
def put(a):
    out.write(b"".join(struct.pack("<d", a.GetValue(i)) for i in range(a.GetNumberOfValues())))
if sys.argv[1].endswith(".vts"):
    put(g.GetPoints().GetData())
else:
    for coords in (g.GetXCoordinates(), g.GetYCoordinates(), g.GetZCoordinates()):
        put(coords)
for data in (g.GetPointData(), g.GetCellData()):  # the field data holds the record: left out
    for i in range(data.GetNumberOfArrays()):
        out.write(data.GetArray(i).GetName().encode())
        put(data.GetArray(i))' "$1" ;;
    *.vtm|*.pvd) grep -av 'provenance\|date' "$1" ;;
    *) cat "$1" ;;
    esac
}

# run NAME ARGS...: both binaries in their own directories, then every file compared.
run() {
    local name=$1
    shift
    runs=$((runs + 1))
    for side in old new; do
        mkdir -p "$work/$side/$name"
        (cd "$work/$side/$name" && OMP_NUM_THREADS=1 "${!side}" "$@" >stdout 2>stderr;
         echo "exit $?" >>stdout)
        sed -i -e 's/[0-9.]* s wall//; s/ETA [0-9]*s//; s/[0-9.]* s,\? *//g' "$work/$side/$name/stderr"
    done
    local f
    while IFS= read -r f; do
        if [ ! -e "$work/new/$name/$f" ]; then
            echo "DIFF $name: $f written before, not after"
            differences=$((differences + 1))
        elif ! cmp -s <(canonical "$work/old/$name/$f") <(canonical "$work/new/$name/$f"); then
            echo "DIFF $name: $f"
            differences=$((differences + 1))
        fi
    done < <(cd "$work/old/$name" && find . -type f ! -name stderr | sort)
}

methods="0"
[ "$quick" = --quick ] || methods="0 1 2 3 4 5 6"
for scene in strong_acid_1d weak_acid_1d strong_acid weak_acid; do
    case $scene in
    *_1d) until=3; grid=""; frames=1.0 ;;
    *) until=0.06; grid="--set grid.nx=32"; frames=0.03 ;;
    esac
    [ "$scene" = weak_acid_1d ] && until=9
    for m in $methods; do
        dt=""
        case $m in
        0) ;;
        6) [ "${scene%_1d}" = "$scene" ] && continue  # Euler: the column only
           dt="--set solver.fixed_dt=5e-7"; until=0.002 ;;
        *) dt="--set solver.fixed_dt=0.005" ;;
        esac
        summary=""
        [ "$m" = 0 ] && summary="--summary s.json"
        # shellcheck disable=SC2086
        run "$scene-m$m" --headless "$presets/$scene" --until $until $grid --set solver.method=$m \
            $dt --csv c.csv --profiles p.csv --checkpoint ck --checkpoint-every 3 $summary
    done
    # shellcheck disable=SC2086
    run "$scene-render" --headless "$presets/$scene" --until $until $grid --size 160x64 \
        --set render.frame_every=$frames --frames f --vtk v --quiet
    # shellcheck disable=SC2086
    run "$scene-resume" --headless "$presets/$scene" --until $until $grid --csv c.csv \
        --checkpoint ck --checkpoint-every 2 --quiet
done
printf '[sweep]\npreset = %s\n[set]\nrun.t_end = 0.5\n[axes]\nmodel.nu = 100, 225\nacid.phi_i = 3e-3, 6e-3\n' \
    "$presets/strong_acid_1d" >"$work/sw.ini"
run sweep sweep -o sw.csv "$work/sw.ini"

echo "compare_outputs: $runs runs on each side, $differences differences"
[ "$differences" -eq 0 ]
