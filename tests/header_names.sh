#!/bin/bash
# Every layer's directory is on the include path (-Isrc/core -Isrc/render ...), so a header
# name used in two layers would resolve to whichever comes first. Usage: header_names.sh SRC
set -u
dups=$(find "$1" -mindepth 2 -name '*.h' -printf '%f\n' | sort | uniq -d)
[ -n "$(find "$1" -mindepth 2 -name '*.h' -print -quit)" ] || { echo "FAIL: no headers under $1"; exit 1; }
if [ -n "$dups" ]; then
    for d in $dups; do
        echo "FAIL: header name $d in more than one layer:" $(find "$1" -name "$d")
    done
    exit 1
fi
echo "header_names: all header names are unique"
