#!/bin/bash
# meson install into a temporary DESTDIR, then the staged copy alone, from an unrelated working
# directory: its presets by name, its renderer module and shaders (frames), its manual page,
# LICENSE and README; moved elsewhere it still finds its own files, and it never falls back on
# the build or source tree. Usage: install.sh BUILD_DIR PREFIX. Prints FAIL lines; exits 1 if any failed.
set -u
build=$(cd "$1" && pwd) prefix=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(cd "$(dirname "$0")" && pwd)/checks.sh"

meson install -C "$build" --no-rebuild --quiet --destdir "$work/stage" >"$work/install.log" 2>&1 ||
    { echo "FAIL: meson install"; cat "$work/install.log"; exit 1; }
root=$work/stage$prefix
gelview=$root/bin/gelview
mkdir "$work/elsewhere"
cd "$work/elsewhere" || exit 1
run() { "$gelview" "$@" </dev/null >"$work/out" 2>"$work/err"; status=$?; }

for f in bin/gelview share/gelview/presets/strong_acid share/gelview/presets/weak_acid_1d \
    share/gelview/shaders/field.frag share/man/man1/gelview.1 share/doc/gelview/LICENSE \
    share/doc/gelview/README.md; do
    check "installed: $f" [ -f "$root/$f" ]
done
check "installed: the renderer module" eval '[ -n "$(find "$root" -name libgelview-render.so)" ]'
check "installed: no build-tree marker" eval '[ -z "$(find "$work/stage" -name gelview-uninstalled)" ]'
check "LICENSE: MIT" grep -q "MIT License" "$root/share/doc/gelview/LICENSE"

run --list-presets
check "--list-presets: the six shipped presets" eval '[ "$status" -eq 0 ] &&
    [ "$(cut -d" " -f1 "$work/out" | tr "\n" " ")" = "strong_acid strong_acid_1d strong_acid_finite_1d strong_burst_finite_1d weak_acid weak_acid_1d " ]'

# The Python module: installed under the prefix, and (with pandas) run from elsewhere it runs
# the staged gelview beside it (python_with LABEL ROOT).
python=/usr/bin/python3
[ -x "$python" ] || python=$(command -v python3)
module=$(find "$root" -path "*-packages/gelview/__init__.py" | head -1)
check "installed: the Python module" [ -n "$module" ]
check "installed: the Python module's _install.py" eval '[ -f "$(dirname "$module")/_install.py" ]'
python_with() {
    local site
    want="$2/bin/gelview 6 H"
    site=$(dirname "$(dirname "$(find "$2" -path "*-packages/gelview/__init__.py" | head -1)")")
    PYTHONPATH=$site "$python" -c '
import sys, gelview
df = gelview.run("strong_acid_1d", until=0.05)
print(df.attrs["command"][0], len(df), df.attrs["units"]["h"])' </dev/null >"$work/out" 2>"$work/err"
    status=$?
    check "$1: python run: exit 0" status_is 0
    check "$1: python run: its own gelview, 6 rows, h in H" \
        eval '[ "$(cat "$work/out")" = "$want" ] || { cat "$work/out"; false; }'
}
have_pandas=0
[ -n "$python" ] && "$python" -c "import pandas" 2>/dev/null && have_pandas=1
[ "$have_pandas" = 1 ] || echo "install.sh: no pandas for $python: the Python module's run is not checked"
[ "$have_pandas" = 1 ] && python_with "staged copy" "$root"

# frames_with LABEL GELVIEW: a short 1D run by preset name, rendering two frames
frames_with() {
    rm -rf "$work/elsewhere/f"
    "$2" --headless strong_acid_1d --until 0.05 --size 320x128 --frames f --quiet \
        </dev/null >"$work/out" 2>"$work/err"
    status=$?
    check "$1: exit 0" status_is 0
    check "$1: 2 PNG frames" eval '[ "$(ls f 2>/dev/null | grep -c "^frame_.*\.png$")" -eq 2 ]'
}
frames_with "staged copy" "$gelview"

# Moved elsewhere (what DESTDIR staging amounts to): its files are found beside it.
mv "$work/stage" "$work/moved"
frames_with "moved copy" "$work/moved$prefix/bin/gelview"
[ "$have_pandas" = 1 ] && python_with "moved copy" "$work/moved$prefix"

# Without its shaders it fails, naming only its own and the configured directories: neither the
# build nor the source tree is tried by an installed copy.
rm -r "$work/moved$prefix/share/gelview/shaders"
if [ -e "$prefix/share/gelview/shaders" ]; then
    echo "install.sh: $prefix/share/gelview/shaders exists on this machine: the no-fallback check is skipped"
else
    "$work/moved$prefix/bin/gelview" --headless strong_acid_1d --until 0.05 --frames f2 \
        </dev/null >"$work/out" 2>"$work/err"
    status=$?
    check "no shaders: exit 2" status_is 2
    check "no shaders: tried its own directory" grep -q "$work/moved$prefix/bin/../share/gelview/shaders" "$work/err"
    src=$(cat "$build/gelview-uninstalled")
    check "no shaders: the source tree not tried" eval '! grep -q "$src/shaders" "$work/err"'
fi

echo "$failures of $checks checks failed"
[ "$failures" -eq 0 ]
