#!/bin/bash
# Behaviour before and after a refactoring: runs two gelview binaries on every shipped preset
# with every integrator and every output that a run can write (CSV, profiles, summary,
# checkpoint, VTK, frames, a sweep), and compares what they wrote byte for byte (PNG frames
# by their image data, provenance records and the VTK files' field data without the date and
# command line). Configurations written as preset text (in checkpoints and records) are
# compared by meaning: key and value, a named value as its number, comments dropped, file
# names without their directories; a
# checkpoint by its header fields and snapshot, without its version, length, checksum and
# snapshot_method lines (version 1 had none: the method is the configuration's). Prints one
# line per difference and exits 1 if there was any.
#
# usage: compare_outputs.sh OLD_GELVIEW NEW_GELVIEW PRESETS_DIR[:NEW_PRESETS_DIR] [--quick]
#   NEW_PRESETS_DIR: the new binary reads these (the same scenes, written anew: an old binary
#   may not read what a new one writes, e.g. names of values)
#   --quick: the adaptive integrator and the frames only (about a minute of CPU)
set -u
old=$(realpath "$1") new=$(realpath "$2") quick=${4:-}
old_presets=$(realpath "${3%%:*}") new_presets=$(realpath "${3#*:}")
presets=@presets@  # replaced by each side's directory in run()
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
differences=0 runs=0

# A preset's meaning, as Python: "section.key=value" lines with named values as numbers.
preset_meaning='
NAMES = {"esdirk32": 0, "bdf1": 1, "bdf2": 2, "cn": 3, "imex": 4, "strang": 5, "euler": 6}
FIELDS = {"b": 0, "c": 1, "a": 2, "speed": 3, "pressure": 4}
def meaning(text):
    out, sec = [], ""
    for line in text.splitlines():
        line = line.split(";", 1)[0].strip()
        if line.startswith("["):
            sec = line.strip("[]")
        elif "=" in line:
            k, v = (x.strip() for x in line.split("=", 1))
            key = sec + "." + k
            if key == "solver.method":
                v = str(NAMES.get(v, v))
            elif key in ("render.gel_field", "render.sup_field"):
                v = str(FIELDS.get(v, v))
            out.append(key + "=" + v)
    return "\n".join(out) + "\n"
'

# A provenance record without what names the run's moment, its preset by meaning.
record_meaning='
import json, os
def no_dirs(v):  # the sides read their presets from their own directories
    if isinstance(v, dict):
        return {k: no_dirs(x) for k, x in v.items()}
    if isinstance(v, list):
        return [no_dirs(x) for x in v]
    return os.path.basename(v) if isinstance(v, str) and v.startswith("/") else v
def moment_free(d):  # a summary holds a record: what names the moment of the run, at any depth
    if isinstance(d, list):
        return [moment_free(x) for x in d]
    if not isinstance(d, dict):
        return d
    d = {k: moment_free(x) for k, x in d.items()
         if k not in ("date", "command", "outputs", "gelview_version", "commit")}
    if isinstance(d.get("preset"), str) and "\n" in d["preset"]:
        d["preset"] = meaning(d["preset"])
    return d
def record(text):
    return json.dumps(moment_free(no_dirs(json.loads(text))), sort_keys=True)
'

# The data of a PNG (its IDAT chunks), a JSON record without what names the run's moment, or
# a checkpoint's meaning.
canonical() {
    if [ "$(head -c 19 "$1" | tr -d '\0')" = "gelview-checkpoint " ]; then
        python3 -c "$preset_meaning"'
import sys
d = open(sys.argv[1], "rb").read()
end = d.index(b"end-of-header\n") + len(b"end-of-header\n")
head = [l for l in d[:end].decode().split("\n")
        if l.split(" ")[0] not in ("gelview-checkpoint", "length", "snapshot_method")]
n = int([l for l in head if l.startswith("config_bytes ")][0].split(" ")[1])
head = [l for l in head if not l.startswith("config_bytes ")]
sys.stdout.buffer.write("\n".join(head).encode() + meaning(d[end:end + n].decode()).encode()
                        + d[end + n:-15])' "$1"
        return
    fi
    case "$1" in
    *.png) python3 -c 'import struct, sys
d = open(sys.argv[1], "rb").read()[8:]
while d:
    n, kind = struct.unpack(">I4s", d[:8])
    if kind == b"IDAT":
        sys.stdout.buffer.write(d[8:8 + n])
    d = d[12 + n:]' "$1" ;;
    *.json) python3 -c "$preset_meaning$record_meaning"'
import sys
print(record(open(sys.argv[1]).read()))' "$1" ;;
    *.vts|*.vtr) python3 -c "$preset_meaning$record_meaning"'
import re, struct, sys, zlib
d = open(sys.argv[1], "rb").read()
start = d.index(b"<AppendedData")
data = d[d.index(b"_", start) + 1:]
for m in re.finditer(rb"<DataArray[^>]*Name=\"([^\"]*)\"[^>]*offset=\"([0-9]+)\"", d[:start]):
    off = int(m.group(2))
    n = struct.unpack("<4I", data[off:off + 16])[3]
    raw = zlib.decompress(data[off + 16:off + 16 + n])
    if m.group(1) == b"provenance":
        raw = record(raw.rstrip(b"\0").decode()).encode()
    sys.stdout.buffer.write(m.group(1) + b"\n" + raw + b"\n")
sys.stdout.buffer.write(re.sub(rb" offset=\"[0-9]+\"", b"", d[:start]))' "$1" ;;
    *.vtm|*.vtu|*.vtp|*.pvd) sed -e 's/"date[^"]*"[^<]*//g' "$1" | grep -av 'provenance' ;;
    *) cat "$1" ;;
    esac
}

# run NAME ARGS...: both binaries in their own directories, then every file compared.
run() {
    local name=$1
    shift
    runs=$((runs + 1))
    for side in old new; do
        local dir=${side}_presets
        mkdir -p "$work/$side/$name"
        local args=("${@//@presets@/${!dir}}")
        (cd "$work/$side/$name" && OMP_NUM_THREADS=1 "${!side}" "${args[@]//@side@/$side}" \
             >stdout 2>stderr;
         echo "exit $?" >>stdout)
        sed -i -e 's/[0-9.]* s wall//; s/ETA [0-9]*s//; s/[0-9.]* s,\? *//g' "$work/$side/$name/stderr"
    done
    local f
    while IFS= read -r f; do
        if [ ! -e "$work/new/$name/$f" ]; then
            echo "DIFF $name: $f written before, not after"
            differences=$((differences + 1))
        elif ! cmp -s <(canonical "$work/old/$name/$f" 2>/dev/null) \
                      <(canonical "$work/new/$name/$f" 2>/dev/null); then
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
for side in old new; do
    dir=${side}_presets
    mkdir -p "$work/sweep_$side"
    ln -s "${!dir}" "$work/sweep_$side/presets"  # the same sweep text on both sides
    printf '[sweep]\npreset = %s\n[set]\nrun.t_end = 0.5\n[axes]\nmodel.nu = 100, 225\nacid.phi_i = 3e-3, 6e-3\n' \
        presets/strong_acid_1d >"$work/sweep_$side/sw.ini"  # relative to the sweep file
done
run sweep sweep -o sw.csv "$work/sweep_@side@/sw.ini"

echo "compare_outputs: $runs runs on each side, $differences differences"
[ "$differences" -eq 0 ]
