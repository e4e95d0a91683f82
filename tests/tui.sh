#!/bin/bash
# The control panel, end to end, in a detached tmux session of 100x30 with a shell in it:
# start gelview, send keys, read the screen with capture-pane, check what it shows.
# Usage: tui.sh GELVIEW PRESETS_DIR PRESET CASE [PYTHON3]
# Cases: advance, pause, nudge, live, invalid, restart, write, resize, quit, ctrl_c, p,
# failed, fail_start, sigterm, mouse_params; the film and the comparison of runs: film_bump,
# film_fronts (need PYTHON3 for tui_screen.py), cursor, mouse, fit80, small, colours, profiles,
# event, compare, csv; method, minimum (issue 23.17).
# Each run has its own tmux server and directory (tests run in parallel) and removes both.
# Every wait polls the screen and is bounded; the run fails with the screen it last saw.
set -u
gelview=$(realpath "$1") presets=$(realpath "$2") preset_name=$3 case=$4 python3=${5:-python3}
here=$(dirname "$(realpath "$0")")
preset=$presets/$preset_name
work=$(mktemp -d)
sock=$work/tmux.sock  # a tmux server of its own, whose socket goes with the directory
export TERM=${TERM:-xterm}
[ "$TERM" = dumb ] && export TERM=xterm
tmx() { tmux -S "$sock" -f /dev/null "$@"; }
trap 'tmx kill-server 2>/dev/null; rm -rf "$work"' EXIT
failures=0
PROMPT='tui-test$ '

screen() { tmx capture-pane -p; }
fail() {
    echo "FAIL ($preset_name $case): $*"
    echo "---- screen ----"
    screen
    echo "----------------"
    failures=$((failures + 1))
}

# wait_for REGEX [SECONDS]: until the screen matches (extended regex); 1 on time-out.
wait_for() {
    local deadline=$((SECONDS + ${2:-10}))
    while [ $SECONDS -le "$deadline" ]; do
        screen | grep -Eq -- "$1" && return 0
        sleep 0.05
    done
    return 1
}
expect() { wait_for "$1" "${2:-10}" || fail "no '$1' on the screen"; }

# The simulated time of the status line ("t = 1.23 τ").
sim_time() { screen | head -1 | grep -Eo 't = [0-9.]+' | head -1 | cut -d' ' -f3; }
# wait_time_above T [SECONDS]: until the status line's time exceeds T.
wait_time_above() {
    local deadline=$((SECONDS + ${2:-10})) t
    while [ $SECONDS -le "$deadline" ]; do
        t=$(sim_time)
        [ -n "$t" ] && awk -v a="$t" -v b="$1" 'BEGIN { exit !(a > b) }' && return 0
        sleep 0.05
    done
    return 1
}
# The parameter panel's value of NAME (the first matching row).
param_value() { screen | grep -E "^│..$1 " | head -1 | awk '{ print $3 }'; }
# The peak of h in the plot title ("peak 0.98505 at t = 0.82").
peak_h() { screen | grep -Eo 'peak [0-9.]+' | head -1 | cut -d' ' -f2; }
keys() { tmx send-keys "$@"; }

# The 2D film takes seconds per tau: its runs stop early (no case needs the end of one).
is_2d() { grep -Eq '^(geometry = film|dimension = 2)' "$preset"; }

# start [ARGS...]: a shell in the session, gelview PRESET ARGS in it, until the panel shows;
# with the environment variables of $run_env (e.g. NO_COLOR=1).
run_env=
start() {
    is_2d && set -- --until 1 "$@"
    tmx new-session -d -x 100 -y 30 -c "$work" \
        "env PS1='$PROMPT' LANG=C.UTF-8 LC_ALL=C.UTF-8 bash --norc --noprofile -i" || {
        echo "FAIL: cannot start tmux"
        exit 1
    }
    wait_for "tui-test" 10 || fail "no shell prompt"
    # A short command line: a long one wraps, and after a resize (fit80, small) the restored
    # screen puts EXIT= in the middle of the wrapped line.
    printf '%s\n' "exec env $run_env '$gelview' '$preset' $*" > "$work/run"
    keys "bash ./run; echo \"EXIT=\$?\"" Enter
    wait_for 'ESDIRK3\(2\)|BDF2|^EXIT=' 15 && ! screen | grep -q '^EXIT=' ||
        { fail "the panel did not open"; exit 1; }
}

# Quits with q and checks that the shell is back: exit status 0, prompt, no panel left.
quit_clean() {
    keys "${1:-q}"
    wait_for '^EXIT=[0-9]+' 10 || { fail "gelview did not exit"; return; }
    screen | grep -q '^EXIT=0$' || fail "exit status not 0"
    wait_for "^tui-test\\$ *\$" 5 || fail "no shell prompt after the exit"
    ! screen | grep -Eq 'ESDIRK|parameters|⠀' || fail "panel left on the screen"
}

pace_max() {  # ']' until the status line says max
    for _ in $(seq 20); do
        screen | head -1 | grep -q ' max ' && return 0
        keys ']'
        sleep 0.05
    done
    fail "pace never reached max"
}

check_advance() {
    start
    wait_time_above 0.05 10 || fail "t does not advance"
    local t1; t1=$(sim_time)
    wait_time_above "$t1" 5 || fail "t stays at $t1"
    screen | head -1 | grep -q 'running' || fail "state is not running"
    screen | head -1 | grep -q '0.25 τ/s' || fail "pace 0.25 τ/s not shown"
    quit_clean
}

check_pause() {
    start
    wait_time_above 0.02 10 || fail "t does not advance"
    # The key is answered at once, even while a (2D) step is computed: within a frame or two,
    # plus the polling here.
    local t0=$(date +%s%N) ms
    keys Space
    expect 'paused|pausing'
    ms=$((($(date +%s%N) - t0) / 1000000))
    echo "space answered in $ms ms"
    [ "$ms" -lt 1000 ] || fail "space took $ms ms to show"
    # the status line's state, not the message line's "paused (space resumes...)", which
    # shows at once while a 2D step under way may still end
    expect '(⏸|[|][|]) paused'
    local t1 t2; t1=$(sim_time)
    sleep 0.5
    t2=$(sim_time)
    [ "$t1" = "$t2" ] || fail "t went on while paused: $t1 then $t2"
    keys n  # one output step, still paused
    wait_time_above "$t2" 5 || fail "n did not step"
    screen | head -1 | grep -q 'paused' || fail "n did not stay paused"
    keys Space
    expect 'running'
    wait_time_above "$(sim_time)" 5 || fail "t does not advance after resuming"
    quit_clean
}

# A nudge of nu (the diffusio-phoretic mobility: transport only, so the initial state is the
# same) at t = 0 shows its new value, is applied live and changes the burst: the peak of h
# differs from the untouched run's and matches a headless run with the new value.
check_nudge() {
    start
    keys Space
    expect 'paused'
    keys r
    expect 'restarted from t = 0'
    keys j j
    expect '▸ nu '
    local before; before=$(param_value nu)
    keys +
    expect 'model.nu = [0-9.]+ .* applied from t = 0 '
    local after; after=$(param_value nu)
    [ -n "$after" ] && [ "$after" != "$before" ] || fail "nu shows $after, was $before"
    pace_max
    keys Space
    expect 'done' 20
    local peak ref_same ref_new
    peak=$(peak_h)
    ref_same=$("$gelview" --headless "$preset" --quiet --csv - |
        awk -F, 'NR > 1 && $2 > m { m = $2 } END { printf "%.5g", m }')
    ref_new=$("$gelview" --headless "$preset" --quiet --csv - --set model.nu="$after" |
        awk -F, 'NR > 1 && $2 > m { m = $2 } END { printf "%.5g", m }')
    echo "nu $before -> $after: peak h $peak; untouched $ref_same; headless with it $ref_new"
    [ -n "$peak" ] || fail "no peak shown"
    awk -v p="$peak" -v r="$ref_same" 'BEGIN { exit !(p != r) }' ||
        fail "peak $peak is the untouched run's $ref_same: the nudge had no effect"
    awk -v p="$peak" -v r="$ref_new" 'BEGIN { d = p - r; exit !(d < 2e-4 && d > -2e-4) }' ||
        fail "peak $peak, but a headless run with nu = $after peaks at $ref_new"
    quit_clean
}

# A live change mid-run is applied from the current time (the solver rebuilds its operators
# and restarts its integrator there) and the run goes on with the new value.
check_live() {
    start
    wait_time_above 0.02 20 || fail "t does not advance"
    keys j j +
    expect 'model.nu = [0-9.]+ .* applied from t = [0-9.]+' 20
    screen | grep -Eq '^│▸ nu +247.5 ' || fail "nu does not show 247.5"
    local t1; t1=$(sim_time)
    wait_time_above "$t1" 20 || fail "t stays at $t1 after the change"
    quit_clean
}

check_invalid() {
    start
    local before; before=$(param_value gamma)
    keys Enter
    expect 'model.gamma = .*Enter applies'
    keys -l -- '-5'
    keys Enter
    expect 'refused: model.gamma = -5 is out of range'
    [ "$(param_value gamma)" = "$before" ] || fail "the refused value was applied"
    keys Enter
    keys -l 'abc'
    keys Enter
    expect "refused: model.gamma = 'abc'.*not a number"
    keys Enter
    keys -l '1e9'
    keys Escape
    expect 'edit cancelled'
    [ "$(param_value gamma)" = "$before" ] || fail "gamma changed to $(param_value gamma)"
    quit_clean
}

# A restart-class parameter is marked pending, not applied, until r restarts with it.
check_restart() {
    start
    keys k  # from the first row up to the last: acid.phi_i
    expect '▸ phi_i'
    keys +
    expect 'acid.phi_i = [0-9.e-]+ φ needs a restart'
    screen | grep -q 'phi_i .* pending' || fail "phi_i not marked pending"
    wait_time_above 0.05 10 || fail "t does not advance"
    keys r
    expect 'restarted from t = 0 with acid.phi_i = '
    ! screen | grep -q 'phi_i .* pending' || fail "phi_i still pending after the restart"
    quit_clean
}

# model.mechanics is a restart row: finite, pending until r, then the column starts at the
# finite-strain law's h(0) = 0.912739.
check_mechanics() {
    start
    local i
    for i in $(seq 14); do keys j; done
    expect '▸ mechanic'  # the panel's name column is 8 wide
    keys +
    expect 'model.mechanics = finite.*needs a restart'
    screen | grep -q 'mechanic .* pending' || fail "mechanics not marked pending"
    keys r
    expect 'restarted from t = 0 with model.mechanics = finite'
    keys Space
    expect 'paused'
    screen | grep -q 'h(0) 0.9127\|h0 0.9127\|0\.9127' || fail "no h(0) = 0.9127 on the screen"
    quit_clean
}

# w writes a new preset under a fresh name that the headless run reads back.
check_write() {
    start
    keys +
    expect 'applied from t'
    local gamma; gamma=$(param_value gamma)
    keys w
    expect "wrote the panel's values to ${preset_name}-1 "
    [ -f "$work/${preset_name}-1" ] || fail "no file ${preset_name}-1"
    grep -q "^gamma = $gamma " "$work/${preset_name}-1" || fail "gamma = $gamma not in the file"
    "$gelview" --headless "$work/${preset_name}-1" --quiet ||
        fail "gelview --headless does not run the written preset"
    ! ls -a "$work" | grep -q '\.tmp$' || fail "a temporary file was left"
    keys w
    expect "to ${preset_name}-2 "
    quit_clean
}

check_resize() {
    start
    tmx resize-window -x 80 -y 24
    expect '^╰─+╯╰─+╯$'
    local width; width=$(screen | head -1 | wc -L)
    [ "$width" -le 80 ] || fail "status line $width wide in 80 columns"
    screen | head -1 | grep -q 'ESDIRK3(2)' || fail "status line lost the integrator"
    screen | grep -q '▸ gamma' || fail "parameter panel lost"
    tmx resize-window -x 100 -y 30
    wait_for 'peak [0-9.]+ at' 10 || fail "the wide layout did not come back"
    keys '?'
    expect 'control panel: keys' 2
    keys x
    expect 'ESDIRK3\(2\)' 2
    quit_clean
}

check_quit() {
    start
    wait_time_above 0.02 10 || fail "t does not advance"
    quit_clean q
}

check_ctrl_c() {
    start
    quit_clean C-c
}

# p renders the current frame (the renderer of src/render) to PRESET-1.png in the current
# directory, on the solver thread, and says so.
check_p() {
    start
    keys p
    expect "frame at t = [0-9.]+ τ written to ${preset_name}-1.png" 30
    [ -f "$work/${preset_name}-1.png" ] || fail "no file ${preset_name}-1.png"
    head -c 8 "$work/${preset_name}-1.png" | od -An -tx1 | grep -q '89 50 4e 47' ||
        fail "${preset_name}-1.png is not a PNG"
    quit_clean
}

# A run that fails (here the gel collapses at t = 0.21 with chi = 1000) shows as failed with
# the time and the reason on the message line; the view keeps the last good output: no NaN,
# no negative height shown as a value, and time stops.
check_failed() {
    start --set model.chi=1000
    expect '(✖|X) failed' 20
    expect 'run failed at t = [0-9.]+ τ: .*height h = -[0-9.e-]+ (<= 0|is not positive)'
    ! screen | grep -Eqi 'nan|running' || fail "NaN or 'running' on the screen"
    local h; h=$(screen | sed -n 2p | grep -Eo '[-0-9.e]+ H ╮' | cut -d' ' -f1)
    awk -v h="$h" 'BEGIN { exit !(h > 0) }' || fail "the plot shows h = '$h', not the last good h"
    local t1; t1=$(sim_time)
    sleep 0.5
    [ "$(sim_time)" = "$t1" ] || fail "t went on after the failure"
    quit_clean
}

# A run that fails at t = 0 (a NaN initial state) does not open the panel: the headless
# run's message and exit status 1, and the shell back.
check_fail_start() {
    tmx new-session -d -x 100 -y 30 -c "$work" \
        "env PS1='$PROMPT' LANG=C.UTF-8 LC_ALL=C.UTF-8 bash --norc --noprofile -i"
    wait_for "tui-test" 10 || fail "no shell prompt"
    keys "'$gelview' '$preset' --set grid.sup_first=1e-16; echo \"EXIT=\$?\"" Enter
    wait_for '^EXIT=[0-9]+' 15 || { fail "gelview did not exit"; return; }
    screen | grep -q '^EXIT=1$' || fail "exit status not 1"
    screen | grep -Eq '^gelview: run failed at t = 0: non-finite state: ' || fail "no reason given"
    ! screen | grep -Eq 'ESDIRK|parameters' || fail "panel left on the screen"
}

# SIGTERM to the panel: it gives the terminal back and exits 143, as the headless run does.
check_sigterm() {
    start
    wait_time_above 0.02 10 || fail "t does not advance"
    local shell pid
    shell=$(tmx display-message -p '#{pane_pid}')
    pid=$(pgrep -P "$shell" | head -1)
    [ -n "$pid" ] || { fail "no gelview process under the shell $shell"; return; }
    kill -TERM "$pid"
    wait_for '^EXIT=[0-9]+' 10 || { fail "gelview did not exit on SIGTERM"; return; }
    screen | grep -q '^EXIT=143$' || fail "exit status not 143"
    wait_for "^tui-test\\$ *\$" 5 || fail "no shell prompt after SIGTERM"
    ! screen | grep -Eq 'ESDIRK|parameters|⠀' || fail "panel left on the screen"
}

# ---- the film (2D) and the profiles (1D) ----

# The number of braille cells with dots on standard input.
dots() { "$python3" -c 'import sys; print(sum(0x2801 <= ord(c) <= 0x28ff for c in sys.stdin.read()))'; }
# Those of them drawn in magenta (SGR 35: the previous run), in a capture with escapes (-e).
magenta_dots() {
    "$python3" -c '
import re, sys
n, fg = 0, None
for m in re.finditer(r"\x1b\[([0-9;]*)m([^\x1b]*)", sys.stdin.read()):
    for code in m.group(1).split(";"):
        fg = None if code in ("", "0", "39") else code if code.startswith("3") else fg
    if fg == "35":
        n += sum(0x2801 <= ord(c) <= 0x28ff for c in m.group(2))
print(n)'
}

# The run ends at T (as fast as it goes) and shows 'done', and the film that time.
run_to() {
    start --until "$1"
    pace_max
    expect '(■|#) done' 40
    if is_2d; then expect "film h\\(x\\), .* at t = $(printf %.2f "$1") "; fi
}

# At t = 0.3 the film has one bump, over the centre (tui_screen.py reads the braille).
check_film_bump() {
    run_to 0.3
    screen | "$python3" "$here/tui_screen.py" bump || fail "no single bump over the centre at t = 0.3"
    quit_clean
}

# At t = 0.7 the bump has split into two fronts, either side of the centre.
check_film_fronts() {
    run_to 0.7
    screen | "$python3" "$here/tui_screen.py" fronts || fail "no two maxima either side of the centre at t = 0.7"
    quit_clean
}

# The value at the right end of the h(t) plot's top border.
h_plot_value() { screen | grep -Eo '─ [0-9.]+ H ╮$' | tail -1 | grep -Eo '[0-9.]+'; }
cursor_x() { screen | grep -Eo 'cursor x = [0-9.]+' | head -1 | cut -d' ' -f4; }

# The arrows move the cursor, and the time plots follow its column (their title names it,
# their value is the film's h there); c goes back to the centre band.
check_cursor() {
    run_to 0.3
    local centre_h x1 h1; centre_h=$(h_plot_value)
    [ "$(cursor_x)" = 0.500 ] || fail "the cursor does not start at the centre ($(cursor_x))"
    keys S-Left
    expect 'cursor x = 0\.3[0-9]+'
    x1=$(cursor_x)
    expect "gel height h\(t\) at x = $x1 Λ"
    h1=$(h_plot_value)
    screen | grep -q "cursor x = $x1 Λ: h = $h1 H" || fail "h(t) shows $h1, not the film's h at x = $x1"
    awk -v a="$h1" -v b="$centre_h" 'BEGIN { exit !(a < b - 0.01) }' ||
        fail "h(t) at x = $x1 is $h1, not below the bump's $centre_h"
    keys Right
    expect "cursor x = $(awk -v x="$x1" 'BEGIN { printf "%.3f", x + 1 / 160 }')"
    keys c
    expect 'time plots follow the centre band'
    [ "$(h_plot_value)" = "$centre_h" ] || fail "back at the centre, h(t) shows $(h_plot_value)"
    ! screen | grep -q 'h(t) at x =' || fail "h(t) still names a column"
    quit_clean
}

# A click on the film (an X10 mouse report, as a terminal sends it) moves the cursor there.
check_mouse() {
    run_to 0.3
    # column 32 of the 100-column screen is x = 0.25: the canvas starts at 10 and is 89 wide
    keys -l $'\e[M A$'
    keys -l $'\e[M#A$'
    expect 'cursor x = 0\.2[45][0-9]'
    expect 'gel height h\(t\) at x = 0\.2[45][0-9] Λ'
    quit_clean
}

# x10 BUTTON X Y: an X10 mouse report of BUTTON (0 press, 3 release, 64 wheel up, 65 wheel
# down) at the screen's 0-based column X and row Y, each byte 32 + value (+1 for X and Y).
x10() {
    local b; b=$(printf '\\%o\\%o\\%o' $((32 + $1)) $((33 + $2)) $((33 + $3)))
    keys -l "$(printf "\e[M$b")"
}
# The 0-based screen row of the parameter NAME.
param_row() { screen | grep -nE "^│..$1 " | head -1 | cut -d: -f1 | awk '{ print $1 - 1 }'; }

# A click on the row of nu selects it (the ▸ moves there); the wheel over the parameters
# nudges it like + (up) and - (down), back to the value it had.
check_mouse_params() {
    start
    keys Space
    expect 'paused'
    screen | grep -q '▸ nu ' && fail "nu is selected before the click"
    local row before up down; row=$(param_row nu)
    [ -n "$row" ] || fail "no row of nu"
    x10 0 4 "$row"
    x10 3 4 "$row"
    expect '▸ nu '
    before=$(param_value nu)
    x10 64 4 "$row"
    expect 'model.nu = [0-9.]+ '
    up=$(param_value nu)
    [ -n "$up" ] && [ "$up" != "$before" ] || fail "nu shows $up after the wheel, was $before"
    awk -v u="$up" -v b="$before" 'BEGIN { r = u / b; exit !(r > 1.09 && r < 1.11) }' ||
        fail "wheel up took nu from $before to $up, not x 1.1"
    x10 65 4 $((row + 1))  # anywhere in the box: the selected parameter, not the row's
    wait_for "^│..nu +$before " 5 || fail "wheel down did not bring nu back to $before"
    down=$(param_value nu)
    echo "click on row $row selects nu; wheel: $before -> $up -> $down"
    screen | grep -q '▸ nu ' || fail "the wheel moved the selection"
    quit_clean
}

# The 2D panel at 80x24: the film, the parameters and both plots, nothing wider than 80.
check_fit80() {
    start
    tmx resize-window -x 80 -y 24
    expect 'film h\(x\)'
    local width; width=$(screen | wc -L)
    [ "$width" -le 80 ] || fail "a line $width wide in 80 columns"
    screen | grep -q 'flow┤' || fail "no flow row"
    screen | grep -q '▀' || fail "no colour map"
    screen | grep -q '▸ gamma' || fail "no parameters"
    screen | grep -q 'gel height h(t)' || fail "no h(t) plot"
    screen | grep -q 'bound copper' || fail "no copper plot"
    screen | grep -q 'b 0 .* 0.018 φ' || fail "no colour legend"
    screen | grep -q '^?Help' || fail "no hint line"
    quit_clean
}

# Too small for the film: one line says so, and the panel comes back when it fits again.
check_small() {
    start
    tmx resize-window -x 70 -y 20
    expect '^terminal 70x20 too small: gelview needs [0-9]+x[0-9]+ \(q quits\)$'
    [ "$(screen | grep -c .)" -eq 1 ] || fail "more than one line on the small screen"
    tmx resize-window -x 100 -y 30
    expect 'film h\(x\)'
    quit_clean
}

# The status line names the integrator the run uses (issue 23.17).
check_method() {
    start --set solver.method=2 --set solver.fixed_dt=0.01
    screen | head -1 | grep -q ' BDF2 ' || fail "the status line does not say BDF2"
    ! screen | head -1 | grep -q ESDIRK || fail "the status line says ESDIRK with BDF2"
    quit_clean
}

# At the README's smallest size (60x16 for 1D, 72x22 for 2D) both time plots are drawn: the
# line under the second plot's top border (the one beside the parameters, "│╭") has a y
# axis label, not an empty box (issue 23.17).
check_minimum() {
    start
    local size=60x16
    is_2d && size=72x22
    tmx resize-window -x "${size%x*}" -y "${size#*x}"
    sleep 0.5  # a redraw at the new size, with the samples so far
    screen | awk '/│╭/ && !seen { seen = 1; getline; drawn = /[0-9]┤/ } END { exit !drawn }' ||
        fail "at $size the second time plot is empty"
    tmx resize-window -x 100 -y 30
    quit_clean
}

# map_row_with ENV... REGEX: the colour map's top row, with gelview run under ENV, matches
# REGEX (extended; in the capture with escapes if REGEX has one). With NO_COLOR no colour
# code at all is on the screen.
map_row_with() {
    local regex=${*: -1} e=$'\e' row
    run_env="${*:1:$#-1}"
    start
    expect 'film h\(x\)|film h.x., flow'
    if [[ $regex == *$e* ]]; then
        row=$(tmx capture-pane -p -e | grep -a 'b  z=1')
    else
        row=$(screen | grep -a 'b  z=1')
    fi
    echo "$row" | grep -Eqa -- "$regex" ||
        fail "with $run_env the map's row does not match $regex: $(echo "$row" | cat -v | cut -c 1-200)"
    if [[ $run_env == *NO_COLOR=1* ]] &&
        tmx capture-pane -p -e | grep -Eqa "$e\[([0-9;]*;)?(3[0-7]|4[0-7]|38|48)[;m]"; then
        fail "colour codes on the screen with NO_COLOR set"
    fi
    quit_clean
    keys clear Enter
}

# The colour map in the best the terminal has: true colour (a terminfo entry with RGB, built
# with tic), 256 colours, 8 colours, shades without colours (NO_COLOR) and ASCII ones.
check_colours() {
    local e=$'\e'
    if command -v tic > /dev/null; then
        printf '%s\n' 'xterm-direct-test|xterm with direct colour,' \
            '  use=xterm-256color, RGB, colors#0x1000000, pairs#0x10000,' \
            '  setab=\E[%?%p1%{8}%<%t4%p1%d%e48\:2\:\:%p1%{65536}%/%d\:%p1%{256}%/%{255}%&%d\:%p1%{255}%&%d%;m,' \
            '  setaf=\E[%?%p1%{8}%<%t3%p1%d%e38\:2\:\:%p1%{65536}%/%d\:%p1%{256}%/%{255}%&%d\:%p1%{255}%&%d%;m,' \
            > "$work/direct.src"
        tic -x -o "$work/terminfo" "$work/direct.src" ||  fail "tic cannot build the test entry"
        map_row_with TERMINFO="$work/terminfo" TERM=xterm-direct-test "$e\\[38;2;[0-9;]+m$e\\[48;2;[0-9;]+m▀"
    fi
    map_row_with TERM=xterm-256color "$e\\[38;5;[0-9]+m$e\\[48;5;[0-9]+m▀"
    map_row_with TERM=xterm "$e\\[3[0-7]m$e\\[4[0-7]m▀"
    map_row_with TERM=xterm LANG=C LC_ALL=C "$e\\[4[0-7]m +"
    map_row_with NO_COLOR=1 '│  b  z=1│[█▓▒░· ]+│'
    map_row_with NO_COLOR=1 LANG=C LC_ALL=C '\|  b  z=1\|[ .:=+*#-]+\|'
}

# The 1D column: the z-profiles of b, beta, c and a, each with dots.
check_profiles() {
    start
    expect 'z-profiles in the gel'
    local heads; heads=$(screen | grep -E '│b [0-9.e-]+ +β [0-9.e-]+ +c [0-9.e-]+ +a [0-9.e-]+ *│')
    [ -n "$heads" ] || fail "no headings b, β, c, a"
    local row; row=$(screen | grep -A1 -E '│b [0-9.e-]+ +β' | tail -1)
    [ "$(echo "$row" | dots)" -ge 4 ] || fail "the profiles have no dots: $row"
    quit_clean
}

# The acid replacement (event.time) is marked on the time plots when the run passes it.
check_event() {
    start
    pace_max
    expect '(■|#) done' 30
    [ "$(screen | grep -c '┊◂ acid replaced')" -eq 2 ] || fail "the event is not marked on both plots"
    tmx resize-window -x 80 -y 24  # narrower: the short label, at the top or the bottom
    expect '◂ acid[^ ]'
    [ "$(screen | grep -c '◂ acid')" -eq 2 ] && [ "$(screen | grep -c '┊')" -ge 2 ] ||
        fail "the event is not marked on both plots at 80x24"
    quit_clean
}

# After r the previous run's curves stay on the plots, faint (in their own colour, magenta),
# where the new run with a changed value differs from them.
check_compare() {
    local until=2  # the 1D burst across the plot, not in its first columns
    is_2d && until=0.3  # the film's bump, on h(x) too
    start --until $until
    pace_max
    expect '(■|#) done' 30
    local peak1; peak1=$(peak_h)
    keys k
    expect '▸ phi_i'
    keys + + + + +  # 1.6 times the acid: a run that differs at a glance
    expect 'acid.phi_i = 0.0096.* needs a restart'
    [ "$(tmx capture-pane -p -e | magenta_dots)" -eq 0 ] || fail "faint curves before any restart"
    keys r
    # the new run is over when it shows its own peak (the restart may be missed: 1D is quick)
    local deadline=$((SECONDS + 40))
    until [ "$(peak_h)" != "$peak1" ] && screen | grep -Eq '(■|#) done'; do
        [ $SECONDS -le $deadline ] || { fail "no new run to the end with another peak than $peak1"; break; }
        sleep 0.1
    done
    local faint; faint=$(tmx capture-pane -p -e | magenta_dots)
    echo "previous run: $faint faint cells"
    [ "$faint" -ge 10 ] || fail "no faint previous run on the plots"
    quit_clean
}

# --csv and --profiles with the panel: the run it shows, a live change and the restart marked
# by comment lines; the second run's rows are the headless run's with the same values.
check_csv() {
    start --csv "$work/panel.csv" --profiles "$work/panel_prof.csv"
    keys Space
    keys j j +
    expect 'model.nu = [0-9.]+ .* applied from t = 0'
    keys r
    expect 'restarted from t = 0'
    pace_max
    keys Space
    expect '(■|#) done' 30
    quit_clean
    local csv=$work/panel.csv nu
    grep -Eq '^# t = [0-9.]+: model.nu = 247.5 pbar applied live$' "$csv" || fail "no live-change line"
    grep -q "^# run 2: restarted from t = 0 with the preset's values but model.nu=247.5$" "$csv" ||
        fail "no restart line"
    "$gelview" --headless "$preset" --quiet --csv "$work/ref.csv" --set model.nu=247.5
    sed -n '/^# run 2/,$p' "$csv" | tail -n +2 > "$work/run2.csv"
    tail -n +2 "$work/ref.csv" | cmp -s - "$work/run2.csv" ||
        fail "run 2's rows differ from the headless run with model.nu = 247.5"
    [ "$(head -1 "$csv")" = "$(head -1 "$work/ref.csv")" ] || fail "header differs from the headless one"
    local prof=$work/panel_prof.csv
    [ "$(grep -c '^# ' "$prof")" -eq 2 ] || fail "the profiles do not mark the live change and the restart"
    "$gelview" --headless "$preset" --quiet --profiles "$work/ref_prof.csv" --set model.nu=247.5
    sed -n '/^# run 2/,$p' "$prof" | tail -n +2 > "$work/run2_prof.csv"
    tail -n +2 "$work/ref_prof.csv" | cmp -s - "$work/run2_prof.csv" ||
        fail "run 2's profiles differ from the headless run's with model.nu = 247.5"
}

case $case in
advance | pause | nudge | live | invalid | restart | write | resize | quit | ctrl_c | p | failed | \
    fail_start | sigterm | film_bump | film_fronts | cursor | mouse | mouse_params | fit80 | small | colours | \
    profiles | event | compare | csv | method | minimum | mechanics)
    "check_$case" ;;
*) echo "unknown case $case"; exit 2 ;;
esac
[ "$failures" -eq 0 ] || exit 1
echo "ok: $preset_name $case"
