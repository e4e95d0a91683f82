#!/bin/bash
# A short run's process stays lean (issue 25 item 3): the 1D column's CSV is written in blocks
# of whole rows, not a write(2) and a stat per row, and the process does not restart itself
# for OpenMP's wait policy, which only the film's threads need; the libraries the build linked
# as archives (ARCHIVES, names such as klu fftw3) are not also loaded as shared objects.
# Usage: lean.sh GELVIEW PRESETS [ARCHIVES]
set -u
gelview=$(realpath "$1") presets=$(realpath "$2") archives=${3:-}
command -v strace >/dev/null || { echo "no strace: skipped"; exit 77; }
strace -f -o /dev/null true 2>/dev/null || { echo "strace cannot trace here: skipped"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(cd "$(dirname "$0")" && pwd)/checks.sh"
cd "$work" || exit 1
unset OMP_WAIT_POLICY GOMP_SPINCOUNT

# calls SYSCALL: how many times the last traced run made it
calls() { grep -c "^[0-9]* *$1(" trace; }
traced() {  # LeakSanitizer cannot run under ptrace: off for the traced runs of sanitizer builds
    ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
        strace -f -o trace -e trace=write,newfstatat,fstat,stat,execve,openat "$gelview" "$@" 2>err
    status=$?
}
# loaded NAME: the last traced run opened libNAME.so (successfully)
loaded() { grep -q "openat(.*/lib$1\.so[.0-9]*\", .*= [0-9]" trace; }

traced --headless "$presets/strong_acid_1d" --csv a.csv
rows=$(($(wc -l <a.csv) - 1))
check "1D: exit 0, 1201 rows" eval '[ "$status" -eq 0 ] && [ "$rows" -eq 1201 ]'
check "1D: the rows in a few writes, not one each ($(calls write) in all)" \
    eval '[ "$(calls write)" -lt 30 ]'
check "1D: the CSV looked at once, not per row ($(($(calls newfstatat) + $(calls fstat))) stats)" \
    eval '[ "$(($(calls newfstatat) + $(calls fstat)))" -lt 200 ]'
check "1D: no restart ($(calls execve) execve)" eval '[ "$(calls execve)" -eq 1 ]'
for name in $archives; do
    check "1D: lib$name linked in, not loaded" eval '! loaded "$name"'
done
check "1D: the check sees a loaded library (libc)" loaded c

traced --headless "$presets/strong_acid" --until 0.01 --csv b.csv
check "2D: restarts once for the wait policy" eval \
    '[ "$status" -eq 0 ] && [ "$(calls execve)" -eq 2 ]'

# A stop by SIGTERM without a checkpoint still leaves the rows gathered so far, whole.
"$gelview" --headless "$presets/strong_acid_1d" --until 5000 --csv c.csv 2>err &
pid=$!
sleep 0.3
kill -TERM "$pid"
wait "$pid"
status=$?
check "SIGTERM: exit 143" eval '[ "$status" -eq 143 ]'
check "SIGTERM: the CSV ends in a whole row" eval \
    '[ "$(tail -c 1 c.csv | od -An -c | tr -d " ")" = "\n" ] &&
     awk -F, "NR == 1 { n = NF } NF != n { bad = 1 } END { exit bad }" c.csv'
check "SIGTERM: rows up to the stop" eval '[ "$(wc -l <c.csv)" -gt 1000 ]'

echo "$checks checks, $failures failures"
[ "$failures" -eq 0 ]
