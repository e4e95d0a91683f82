#!/bin/bash
# paraview/movie_s1.py on a real series: its data path with VTK's Python bindings
# (paraview_check.py data), and where pvbatch and xvfb-run are installed (paraview,
# python3-paraview, xvfb, xauth: .ci/setup) Movie S1's frame rendered by ParaView itself
# (paraview_check.py png). Usage: paraview.sh GELVIEW PRESETS_DIR PYTHON3 SCRIPT
set -u
gelview=$1 presets=$2 python=$3 script=$4
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=1
. "$here/checks.sh"

"$gelview" --headless "$presets/strong_acid" --until 0.3 --set render.frame_every=0.1 \
    --vtk "$work/v" --quiet </dev/null
check "strong_acid to t = 0.3: 4 outputs" eval '[ "$(ls "$work/v" | grep -c "\.vtm$")" -eq 4 ]'
check "movie_s1.py's data path" "$python" "$here/paraview_check.py" data "$(dirname "$script")" "$work/v/gel.pvd"
if command -v pvbatch >/dev/null && command -v xvfb-run >/dev/null; then
    # A loaded machine's Xvfb sometimes is not there yet when pvbatch connects ("bad X server
    # connection"): that is the display's start, not the script; it gets three tries.
    render_s1() {
        for try in 1 2 3; do
            xvfb-run -a pvbatch "$script" "$work/v/gel.pvd" "$work/s1.png" --time 0.3 \
                --size 640x256 2>"$work/pv.err" && return 0
            grep -q "bad X server connection" "$work/pv.err" || break
            sleep "$try"
        done
        cat "$work/pv.err" >&2
        return 1
    }
    check "pvbatch movie_s1.py: exit 0" render_s1
    check "pvbatch movie_s1.py: Movie S1's frame" "$python" "$here/paraview_check.py" png "$work/s1.png" 640 256
else
    echo "no pvbatch or xvfb-run (apt-get install paraview python3-paraview xvfb xauth): the ParaView render is left out"
fi
echo "$failures of $checks checks failed"
[ "$failures" -eq 0 ]
