# Shared by the command-line test scripts (cli.sh, vtk.sh, checkpoint.sh): sourced after
# they set $work (a temporary directory whose err file holds the last run's stderr) and
# before their checks. Each check prints FAIL with what it saw; the caller counts failures.
failures=0 checks=0

check() {  # check DESCRIPTION COMMAND...: the command must succeed
    local what=$1
    shift
    checks=$((checks + 1))
    if ! "$@"; then
        echo "FAIL: $what"
        failures=$((failures + 1))
    fi
}

status_is() { [ "$status" -eq "$1" ] || { echo "  exit status $status, want $1; stderr:"; cat "$work/err"; false; }; }

one_line_matching() {  # stderr is exactly one line and matches the extended regex $1
    [ "$(wc -l <"$work/err")" -eq 1 ] && grep -Eq -- "$1" "$work/err" ||
        { echo "  stderr, want one line matching $1:"; cat "$work/err"; false; }
}
