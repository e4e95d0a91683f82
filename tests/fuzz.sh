#!/bin/bash
# Runs the preset fuzzer for SECONDS from a seed corpus of the shipped presets, copied to a
# temporary directory so that the corpus libFuzzer grows never lands in the source tree.
# Usage: fuzz.sh FUZZER PRESETS_DIR SECONDS
set -euo pipefail
fuzzer=$(realpath "$1") presets=$2 seconds=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/corpus"
cp "$presets"/*_1d "$work/corpus/"
cd "$work"  # crash-* files, if any, go here; libFuzzer prints the input that failed
"$fuzzer" -max_total_time="$seconds" -max_len=4096 -timeout=10 -print_final_stats=1 corpus
