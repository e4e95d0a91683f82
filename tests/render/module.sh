#!/bin/bash
# The renderer module as gelview loads it. Usage:
# module.sh GELVIEW MODULE MISMATCH_MODULE PRESETS_DIR NM. MISMATCH_MODULE is module.c built
# with another layout stamp, standing for a module of another core. Prints FAIL lines; exits
# 1 if any check failed.
set -u
gelview=$1 module=$2 mismatch=$3 presets=$4 nm=$5
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
run() { "$@" </dev/null >"$work/out" 2>"$work/err"; status=$?; }
one_line() { [ "$(wc -l <"$work/err")" -eq 1 ] && grep -Eq -- "$1" "$work/err"; }
frames=(--headless "$presets/strong_acid_1d" --size 64x32 --until 0.05 --quiet)

# Only the entry point is exported: the core and renderer inside stay private.
exports=$("$nm" -D --defined-only "$module" | awk '{print $3}')
[ "$exports" = "gelview_render_api" ] || fail "exports: want only gelview_render_api, got:" $exports

# It holds no solver (render_api.h: snapshots cross, the simulation does not): none of the
# simulation's, the column's, the film's or the integrator's functions, no KLU, no FFTW; of
# the core only gel_error.c's helpers.
solver=$("$nm" "$module" | awk '$2 ~ /^[tTU]$/ {print $3}' |
         grep -E '^(gel_sim_|gel1d_|gel2d_|ode_|klu_|fftw_|gel_derived_|gel_fields_)' | head -5)
[ -z "$solver" ] || fail "the module holds solver code:" $solver
"$nm" "$module" | grep -q ' [tT] gel_fail$' || fail "the module lacks gel_fail (is nm reading it?)"

# The module named by GELVIEW_RENDER_MODULE is the one used.
run env GELVIEW_RENDER_MODULE="$module" "$gelview" "${frames[@]}" --frames "$work/f"
[ "$status" -eq 0 ] && [ -e "$work/f/frame_00001.png" ] ||
    fail "named module: exit $status, frames: $(ls "$work/f" 2>&1): $(cat "$work/err")"

# A module with another stamp is refused, with both stamps, and not replaced by another.
run env GELVIEW_RENDER_MODULE="$mismatch" "$gelview" "${frames[@]}" --frames "$work/g"
stamp='gelview [^ ]+, render API [0-9]+, layout [0-9a-f]{8} \([0-9]+ entries\)'
[ "$status" -eq 1 ] && one_line "^gelview: cannot render: no usable renderer module, tried: \
$mismatch \(built for $stamp; this is $stamp\)$" ||
    fail "mismatched stamp: exit $status, stderr: $(cat "$work/err")"

# No module at all (a copy outside the build tree looks relative to itself, then in the
# install directory): every path tried is named in full, with why it failed.
mkdir "$work/bin" && cp "$gelview" "$work/bin/gelview"
run env -u GELVIEW_RENDER_MODULE "$work/bin/gelview" "${frames[@]}" --frames "$work/h"
missing='cannot open shared object file: No such file or directory'
[ "$status" -eq 1 ] && one_line "^gelview: cannot render: no usable renderer module, tried: \
$work/bin/\.\./[^ ]+/gelview/libgelview-render.so \($missing\); /[^ ]+/libgelview-render.so \($missing\)$" ||
    fail "no module: exit $status, stderr: $(cat "$work/err")"

[ "$failures" -eq 0 ] && echo "module: all checks passed"
exit $((failures != 0))
