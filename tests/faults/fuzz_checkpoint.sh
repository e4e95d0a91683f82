#!/bin/bash
# Runs the checkpoint fuzzer for SECONDS from a seed corpus of real checkpoints (a 1D run's,
# written by gelview), in a temporary directory. Usage: fuzz_checkpoint.sh FUZZER GELVIEW
# PRESETS_DIR SECONDS
set -euo pipefail
fuzzer=$(realpath "$1") gelview=$(realpath "$2") presets=$3 seconds=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/corpus"
"$gelview" --headless "$presets/strong_acid_1d" --until 0.1 --set grid.gel_cells=8 --set grid.sup_cells=4 \
    --checkpoint "$work/a.ck" --quiet
# the seed once as it is (odd first byte) and once to be repaired (even)
{ printf '\001'; cat "$work/a.ck"; } >"$work/corpus/as_is"
{ printf '\002'; cat "$work/a.ck"; } >"$work/corpus/repaired"
cd "$work"
"$fuzzer" -max_total_time="$seconds" -max_len=65536 -timeout=10 -print_final_stats=1 corpus
