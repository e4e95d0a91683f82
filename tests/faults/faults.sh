#!/bin/bash
# Fault injection and hostile input (docs/guarantees.md "Guarantees under faults"): one CASE per run.
# Usage: faults.sh GELVIEW PRESETS_DIR PYTHON3 CASE. Exits 0 (all checks pass), 1 (a check
# failed) or 77 (skipped: the case needs root, mknod or mount, and cannot have them).
set -u
gelview=$(realpath "$1") presets=$2 python=$3 case=$4
here=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
mnt=
cleanup() { [ -n "$mnt" ] && umount "$mnt" 2>/dev/null; rm -rf "$work"; }
trap cleanup EXIT
export OMP_NUM_THREADS=1
. "$here/checks.sh"
cd "$work"

run() { timeout 120 "$gelview" --headless --quiet "$@" </dev/null >"$work/out" 2>"$work/err"; status=$?; }
one_d=$presets/strong_acid_1d
two_d=("$presets/strong_acid" --set grid.nx=8)
skip() { echo "faults $case: skipped: $*"; exit 77; }
same_rows() {  # same_rows A B TOL: same header, times and row count; values within TOL
    "$python" - "$@" <<'PY'
import csv, sys
a, b = (list(csv.reader(open(f))) for f in sys.argv[1:3])
tol = float(sys.argv[3])
ok = len(a) == len(b) > 1 and a[0] == b[0] and all(x[0] == y[0] for x, y in zip(a[1:], b[1:]))
ok = ok and all(abs(float(u) - float(v)) <= tol * max(1.0, abs(float(u)))
                for x, y in zip(a[1:], b[1:]) for u, v in zip(x[1:-2], y[1:-2]))
sys.exit(0 if ok else 1)
PY
}
need_root() { [ "$(id -u)" = 0 ] || skip "needs root"; }
mount_tmpfs() {  # mount_tmpfs DIR OPTIONS: a small file system of our own, unmounted on exit
    mkdir -p "$1"
    mount -t tmpfs -o "$2" gelview-faults "$1" 2>/dev/null || skip "cannot mount a tmpfs"
    mnt=$1
}
whole_rows() {  # every line of the CSV complete: as many fields as the header, a final newline
    [ "$(tail -c 1 "$1" | od -An -c | tr -d ' ')" = '\n' ] &&
        awk -F, 'NR == 1 { n = NF } NF != n { bad = 1 } END { exit bad }' "$1"
}
sweep() { timeout 60 "$gelview" sweep --quiet "$@" </dev/null >"$work/out" 2>"$work/err"; status=$?; }
sweep_file() {  # sweep_file NAME BASE [AXIS LINE]: the header H and one axis (default nu = 1, 2)
    printf '[sweep]\npreset = %s\n[set]\nrun.t_end = 0.05\n[axes]\n%s\n' "$2" \
        "${3:-model.nu = 1, 2}" >"$1"
}
nothing_new() { [ -z "$(ls -A "$work/new" 2>/dev/null)" ]; }

case $case in
paths)  # 1: never write over what is not ours; outputs distinct by identity
    cp "$one_d" p
    ck_sum=$(md5sum p)
    mkfifo fifo
    run p --checkpoint fifo
    check "FIFO as --checkpoint: exit 2, one line" eval 'status_is 2 && one_line_matching "^gelview: --checkpoint fifo: is not a regular file"'
    check "FIFO as --checkpoint: still a FIFO" test -p fifo
    run p --csv fifo
    check "FIFO as --csv: exit 2" status_is 2
    if [ "$(id -u)" = 0 ] && mknod null c 1 3 2>/dev/null; then
        run p --checkpoint null
        check "device as --checkpoint: exit 2" status_is 2
        check "device as --checkpoint: still a device" test -c null
        run p --checkpoint /dev/full
        check "/dev/full as --checkpoint: exit 2" status_is 2
        check "/dev/full: still a device" test -c /dev/full
    fi
    touch out.csv
    ln -s out.csv link.csv
    ln out.csv hard.csv
    for spelling in ./out.csv out.csv "$work/out.csv" link.csv hard.csv sub/../out.csv; do
        mkdir -p sub
        run p --csv out.csv --checkpoint "$spelling"
        check "--checkpoint $spelling with --csv out.csv: exit 2, one line" eval \
            'status_is 2 && one_line_matching "the same file as --csv out.csv|symbolic link"'
    done
    run p --csv new.csv --checkpoint ./new.csv
    check "not yet existing, two spellings: exit 2" status_is 2
    check "not yet existing: nothing written" test ! -e new.csv
    run p --csv p
    check "--csv the preset: exit 2" status_is 2
    run p --checkpoint ./p
    check "--checkpoint the preset: exit 2" status_is 2
    run p --movie p
    check "--movie the preset: exit 2" status_is 2
    check "the preset unchanged" eval '[ "$(md5sum p)" = "$ck_sum" ]'
    check "out.csv untouched (empty)" test ! -s out.csv
    run p --csv a.csv --checkpoint c.ck --until 0.2
    cp c.ck resume.ck
    run p --csv resume.ck --resume resume.ck --until 0.3
    check "--csv the --resume file: exit 2" status_is 2
    ln -s gone dangling
    run p --csv dangling
    check "--csv a dangling link: exit 2" status_is 2
    check "dangling link: target not created" test ! -e gone
    ;;
temp_names)  # 1: two runs sharing one checkpoint path never share a temporary
    run "$one_d" --until 0.05 --checkpoint c.ck --checkpoint-every 1 &
    run "$one_d" --until 0.05 --checkpoint c.ck --checkpoint-every 1
    wait
    check "two writers of one checkpoint: it is whole" eval \
        'run "$one_d" --until 0.06 --resume c.ck && status_is 0'
    check "no temporary left" eval '[ -z "$(ls | grep tmp)" ]'
    ;;
probe)  # 2: every output probed before the first step: exit 2, one line, nothing written
    need_root
    mount_tmpfs ro "size=64k,ro"
    mkdir new
    for opt in "--frames ro/f" "--vtk ro/v" "--checkpoint ro/c.ck" "--csv ro/c.csv" "--movie ro/m.mp4"; do
        run "$one_d" --csv new/a.csv $opt --until 0.2
        check "$opt on a read-only file system: exit 2, one line" eval \
            'status_is 2 && one_line_matching "^(gelview: )?--[a-z]+ ro/"'
        check "$opt: nothing written" eval 'nothing_new && [ -z "$(ls -A ro)" ]'
    done
    touch file
    run "$one_d" --csv new/a.csv --frames file
    check "--frames a file: exit 2" status_is 2
    run "$one_d" --csv new/a.csv --vtk nodir/sub
    check "--vtk in a missing directory: exit 2" status_is 2
    check "nothing written" nothing_new
    mkdir bin
    printf '#!/bin/sh\nexit 0\n' >bin/ffmpeg
    chmod +x bin/ffmpeg
    PATH="$work/bin:$PATH" run "$one_d" --csv new/a.csv --movie new/m.mp4
    check "ffmpeg without libx264: exit 2, one line" eval \
        'status_is 2 && one_line_matching "has no libx264 encoder"'
    check "nothing written" nothing_new
    ;;
full_disk)  # 3: whole rows or none on a full disk, and exit 1 saying so
    need_root
    mount_tmpfs small "size=64k"
    run "$one_d" --csv small/a.csv
    check "full disk: exit 1" status_is 1
    check "full disk: says so, one line" one_line_matching "cannot write small/a.csv: No space left on device \(cut back to its last whole row\)"
    check "full disk: whole rows only" whole_rows small/a.csv
    rm -f small/*
    head -c 40000 /dev/zero >small/fill
    run "$one_d" --csv a.csv --checkpoint small/c.ck --checkpoint-every 1 --until 0.5
    check "full disk under the checkpoint: exit 1" status_is 1
    check "full disk under the checkpoint: no temporary left" eval '[ -z "$(ls small | grep tmp)" ]'
    check "its CSV: whole rows" whole_rows a.csv
    ;;
numeric)  # 4: a failed numerical state is a failure, with the time and the reason
    run "$one_d" --set grid.sup_first=1e-16 --csv a.csv
    check "1D sup_first=1e-16: exit 1, non-finite at t = 0" eval \
        'status_is 1 && one_line_matching "at t = 0: non-finite state"'
    check "1D sup_first=1e-16: no NaN row" eval '! grep -qi nan a.csv 2>/dev/null'
    run "$one_d" --set model.gamma=1000 --set model.chi=1000 --csv b.csv
    check "1D gamma=chi=1000: exit 1, collapse named" eval \
        'status_is 1 && one_line_matching "gel collapsed: height h = -[0-9.]+ <= 0"'
    run "${two_d[@]}" --set grid.sup_first=1e-20 --until 0.1 --csv c.csv
    check "2D sup_first=1e-20: exit 1 with a reason" eval 'status_is 1 && one_line_matching "non-finite"'
    # Both halves of each mode. At 2.5e-16 GMRES gives up at t = 0 whichever halves it solves
    # and however the mode factors' solve rounds (residuals about 1.6e12); from about 5e-16
    # the run may instead creep on at tiny steps (at 1e-15 it did or not with the rounding of
    # the factors' solve), and at 1e-16 the state is non-finite first.
    run "$presets/strong_acid" --set grid.sup_first=2.5e-16 --set solver.mirror=0 --until 0.1 --csv d.csv
    check "2D sup_first=2.5e-16: exit 1, GMRES gives up with its residual" eval \
        'status_is 1 && one_line_matching "gmres: no convergence in [0-9]+ iterations"'
    check "2D sup_first=2.5e-16: row 0 kept" eval '[ "$(wc -l <d.csv)" -eq 2 ]'
    ;;
resume_row0)  # 5: resume exact from a checkpoint written at row 0 (killed before row 100)
    # A slow run (a fine grid at a tight tolerance, ~0.4 s here) checkpointed only at row 0
    # and the end, so that the kill always lands between the two.
    slow=(--until 3 --set solver.rtol=1e-9 --set solver.atol=1e-13 --set grid.gel_cells=144
          --checkpoint-every 1000000)
    run "$one_d" "${slow[@]}" --csv ref.csv --checkpoint ref.ck
    "$gelview" --headless --quiet "$one_d" "${slow[@]}" --csv a.csv --checkpoint a.ck </dev/null &
    pid=$!
    for _ in $(seq 2000); do [ -e a.ck ] && break; sleep 0.005; done
    kill -KILL $pid 2>/dev/null
    wait $pid
    check "killed run: checkpoint at row 0" eval '[ "$(sed -n "s/^row //p" a.ck)" = 0 ]'
    cp a.ck b.ck
    run "$one_d" "${slow[@]}" --csv a.csv --resume a.ck
    check "resumed from row 0: exit 0" status_is 0
    check "resumed from row 0: the CSV equals the uninterrupted run's" cmp ref.csv a.csv
    run "$one_d" "${slow[@]}" --csv new.csv --resume b.ck
    check "resumed from row 0 into a new CSV: header and rows 1.." eval \
        '[ "$(sed 2d ref.csv | md5sum)" = "$(md5sum <new.csv)" ]'
    ;;
crafted)  # 5: crafted checkpoints are refused (exit 2, one line), nothing written
    run "$one_d" --until 0.2 --csv a.csv --checkpoint a.ck --checkpoint-every 10
    cp a.csv a_saved.csv
    for bad in nan row_max row_time n_snap; do
        "$python" "$here/faults/craft.py" a.ck "$bad.ck" "$bad"
        run "$one_d" --until 0.4 --csv a.csv --resume "$bad.ck"
        check "checkpoint with $bad: exit 2, one line" eval \
            'status_is 2 && one_line_matching "^gelview: --resume $bad.ck: corrupt checkpoint: "'
        check "checkpoint with $bad: the CSV untouched" cmp a.csv a_saved.csv
    done
    ;;
kill_resume)  # 5: SIGKILL at seeded random points, mostly inside checkpoint writes, then resume
    args=("$one_d" --until 2 --set run.output_dt=0.02 --checkpoint-every 1)
    run "${args[@]}" --csv ref.csv --checkpoint ref.ck
    RANDOM=13
    for round in 1 2 3 4; do
        rm -f a.csv a.ck
        first=("${args[@]}" --csv a.csv --checkpoint a.ck)
        for attempt in 1 2 3 4 5 6 7 8; do
            [ -e a.ck ] && cmd=("${args[@]}" --csv a.csv --resume a.ck) || cmd=("${first[@]}")
            "$gelview" --headless --quiet "${cmd[@]}" </dev/null 2>err &
            pid=$!
            sleep "0.0$((RANDOM % 90 + 10))"
            kill -KILL $pid 2>/dev/null
            wait $pid
            [ $? -eq 0 ] && break
        done
        [ -e a.ck ] && run "${args[@]}" --csv a.csv --resume a.ck || run "${first[@]}"
        check "round $round: finished after kills" status_is 0
        check "round $round: the CSV equals the uninterrupted run's" cmp ref.csv a.csv
    done
    ;;
volume)  # 6: output estimated before the run, refused beyond --max-output
    run "$one_d" --set run.output_dt=1e-7 --csv a.csv
    check "1e8 rows: exit 2 naming the estimate" eval \
        'status_is 2 && one_line_matching "would write about [0-9.e+]+ GB \(1.2e\+08 CSV rows"'
    check "1e8 rows: nothing written" test ! -e a.csv
    run "$one_d" --set render.frame_every=1e-9 --frames f
    check "frame_every=1e-9: exit 2 naming the frames" eval 'status_is 2 && one_line_matching "1.2e\+10 frames"'
    run "$one_d" --set run.output_dt=1e-5 --vtk v --vtk-every 1
    check "VTK every 1e-5: exit 2" eval 'status_is 2 && one_line_matching "VTK files"'
    check "VTK: nothing written" test ! -e v
    run "$one_d" --csv b.csv --until 1 --max-output 10k
    check "--max-output 10k refuses 100 rows" status_is 2
    run "$one_d" --csv b.csv --until 1 --max-output 1M
    check "--max-output 1M allows them" status_is 0
    ;;
signals)  # 7: a second SIGINT stops at once; the checkpoint then resumes exactly
    args=("${two_d[@]}" --until 0.6 --set run.output_dt=0.02 --checkpoint-every 1)
    run "${args[@]}" --csv ref.csv --checkpoint ref.ck
    "$gelview" --headless --quiet "${args[@]}" --csv a.csv --checkpoint a.ck </dev/null 2>err &
    pid=$!
    for _ in $(seq 2000); do [ -e a.ck ] && break; sleep 0.005; done
    kill -INT $pid; kill -INT $pid
    wait $pid
    status=$?
    check "two SIGINTs: exit 130" status_is 130
    run "${args[@]}" --csv a.csv --resume a.ck
    check "resumed after two SIGINTs: exit 0" status_is 0
    # The first SIGINT stops between two steps and checkpoints there, unless the second one
    # ends the process first (then the checkpoint is the last row's): the resumed rows equal
    # the uninterrupted run's, to the tolerance a resumed solver's fresh Jacobian allows.
    check "resumed after two SIGINTs: the rows of the uninterrupted run" same_rows ref.csv a.csv 1e-7
    # 7: one SIGINT in a long row stops between steps (not at the row's end) and checkpoints
    # the state there under the last row written; resuming continues to the same rows.
    long=("$one_d" --until 3 --set run.output_dt=1.5 --set solver.rtol=1e-10
          --set solver.atol=1e-14 --set grid.gel_cells=288)
    run "${long[@]}" --csv lref.csv
    "$gelview" --headless --quiet "${long[@]}" --csv l.csv --checkpoint l.ck </dev/null 2>err &
    pid=$!
    for _ in $(seq 2000); do [ -e l.ck ] && break; sleep 0.005; done
    kill -INT $pid
    wait $pid
    status=$?
    check "SIGINT in a long row: exit 130" status_is 130
    check "SIGINT in a long row: checkpoint under row 0, between rows 0 and 1" eval \
        '[ "$(sed -n "s/^row //p" l.ck)" = 0 ] && awk "/^time /{exit !(\$2 > 0 && \$2 < 1.5)}" l.ck'
    run "${long[@]}" --csv l.csv --resume l.ck
    check "SIGINT in a long row: resumed, exit 0" status_is 0
    check "SIGINT in a long row: the rows of the uninterrupted run" same_rows lref.csv l.csv 1e-7
    ;;
input)  # 8: the preset reader and messages refuse what they would misread
    printf '[run]\rt_end = 1\r' >cr
    printf '[run] t_end = 1\n' >oneline
    printf '[run]\n  t_end = 1\n' >indented
    printf '[render]\nwidth = 0x100\n' >hex
    printf '[model]\ngamma = 0x1p-1074\n' >hexfloat
    for f in cr oneline indented hex hexfloat; do
        run "$f"
        check "preset $f: exit 2, FILE:LINE" eval 'status_is 2 && one_line_matching "^$f:[0-9]+: "'
    done
    printf '[run]\r\nt_end = 0.05\r\n' >crlf
    run crlf
    check "CRLF preset: accepted" status_is 0
    run "$one_d" $'--bo\ngus'
    check "option with a newline: one line, escaped" eval 'status_is 2 && one_line_matching "--bo\\\\ngus"'
    run "$one_d" --csv $'x\e[31m/a.csv'
    check "path with ESC: one line, escaped, no raw ESC" eval \
        'status_is 2 && one_line_matching "x\\\\x1b\[31m" && ! grep -q $'"'"'\e'"'"' err'
    ;;
profiles)  # 1, 3, 5: --profiles: paths refused like --csv's, whole outputs on failure, resumed
    cp "$one_d" p
    mkfifo fifo
    run p --csv a.csv --profiles fifo
    check "FIFO as --profiles: exit 2, one line" eval 'status_is 2 && one_line_matching "^gelview: --profiles fifo: is not a regular file"'
    check "FIFO as --profiles: still a FIFO, no CSV" eval 'test -p fifo && test ! -e a.csv'
    run p --csv a.csv --profiles ./a.csv
    check "--profiles the --csv file: exit 2, one line" eval \
        'status_is 2 && one_line_matching "^gelview: --profiles ./a.csv: the same file as --csv a.csv"'
    run p --profiles p
    check "--profiles the preset: exit 2, preset unchanged" eval 'status_is 2 && cmp -s p "$one_d"'
    run p --csv a.csv --profiles nodir/p.csv
    check "--profiles in a missing directory: exit 2, one line, nothing written" eval \
        'status_is 2 && one_line_matching "^gelview: --profiles nodir/p.csv: no such directory" && test ! -e a.csv'
    mkdir d
    run p --csv a.csv --profiles d
    check "--profiles a directory: exit 2" eval 'status_is 2 && one_line_matching "^gelview: --profiles d: is a directory"'
    # a run that fails (an explicit method beyond its limit) keeps whole outputs, one per CSV row
    run "$one_d" --set solver.method=4 --set solver.fixed_dt=0.008 --csv f.csv --profiles f.prof
    check "failed run: exit 1" status_is 1
    check "failed run: an output of 108 lines per CSV row" eval \
        '[ "$(wc -l <f.prof)" -eq $(( 1 + 108 * ($(wc -l <f.csv) - 1) )) ] && [ "$(wc -l <f.csv)" -gt 1 ]'
    check "failed run: the outputs' times are the CSV's" eval \
        '[ "$(cut -d, -f1 f.csv | sed 1d)" = "$(cut -d, -f1 f.prof | sed 1d | uniq)" ]'
    # resumed: cut back to the checkpoint's time (a later output left by a killed run goes)
    args=("$one_d" --checkpoint-every 10 --profiles)
    run "${args[@]}" ref.prof --checkpoint ref.ck --until 0.4
    run "${args[@]}" r.prof --checkpoint r.ck --until 0.2 --csv r.csv
    grep '^0.3,' ref.prof >>r.prof
    run "${args[@]}" r.prof --resume r.ck --until 0.4 --csv r.csv
    check "resumed: exit 0, the profiles equal the uninterrupted run's" eval 'status_is 0 && cmp ref.prof r.prof'
    printf 'x,y\n' >other.prof
    echo "0.5,garbage" >>r.csv  # a row the resume would cut off: it must not, on bad input
    cp r.csv r_saved.csv
    run "${args[@]}" other.prof --resume r.ck --until 0.5 --csv r.csv
    check "resumed into another file: exit 2, one line" eval \
        'status_is 2 && one_line_matching "other.prof is not a profiles file of this run"'
    check "resumed into another file: the CSV untouched" cmp r.csv r_saved.csv
    if [ "$(id -u)" = 0 ]; then
        mount_tmpfs small "size=64k"
        run "$one_d" --csv a.csv --profiles small/p.csv
        check "full disk: exit 1, one line" eval 'status_is 1 && one_line_matching \
            "^gelview: --profiles: cannot write small/p.csv: No space left on device \(cut back"'
        check "full disk: whole outputs only" eval \
            '[ "$(tail -c 1 small/p.csv | od -An -c | tr -d " ")" = "\\n" ] && [ $(( ($(wc -l <small/p.csv) - 1) % 108 )) -eq 0 ]'
    fi
    ;;
collide)  # 1: a file inside an output directory that its writer would write over
    mkdir d
    for pair in "--vtk d --csv d/gel.pvd" "--vtk d --checkpoint d/gel.pvd" \
                "--frames d --csv d/frame_00000.png" "--frames d --summary d/frame_00001.png" \
                "--vtk d --profiles ./d/gel_00003_gel.vts" "--frames d --csv d/.frame_00002.png.tmp"; do
        read -r dopt dir fopt file <<<"$pair"
        run "$one_d" --until 0.05 $pair
        check "$pair: exit 2 naming both options" eval \
            'status_is 2 && one_line_matching "^gelview: $fopt $file: a file that $dopt $dir writes"'
        check "$pair: nothing written" eval '[ -z "$(ls -A d)" ]'
    done
    ln -s d/gel.pvd link.csv
    run "$one_d" --until 0.05 --vtk d --csv link.csv
    check "a link into the --vtk directory: exit 2" status_is 2
    run "$one_d" --until 0.05 --frames d --csv d/rows.csv
    check "another name in the --frames directory: allowed" status_is 0
    ;;
sweep_paths)  # 2, 3: every path a sweep writes follows the headless rules
    cp "$one_d" base
    sweep_file sw.ini "$one_d"
    sweep_file sb.ini base
    sums=$(md5sum sw.ini sb.ini base)
    sweep --point --set model.nu=1 --result sw.ini sw.ini
    check "--result the sweep file: exit 2, one line" eval \
        'status_is 2 && one_line_matching "^gelview: sweep: --result sw.ini: the same file as sweep file"'
    sweep --point --set model.nu=1 --result ./base sb.ini
    check "--result the base preset: exit 2" eval 'status_is 2 && one_line_matching "base preset"'
    sweep -o base sb.ini
    check "-o the base preset: exit 2" eval 'status_is 2 && one_line_matching "^gelview: sweep: --output base: "'
    sweep -o sb.ini sb.ini
    check "-o the sweep file: exit 2" status_is 2
    sweep --collect -o base sb.ini
    check "--collect -o the base preset: exit 2" status_is 2
    check "inputs unchanged" eval '[ "$(md5sum sw.ini sb.ini base)" = "$sums" ]'
    mkfifo ff
    sweep -o ff sw.ini
    check "-o a FIFO: exit 2 at once, one line" eval \
        'status_is 2 && one_line_matching "^gelview: sweep: --output ff: is not a regular file"'
    mkdir dir
    sweep -o dir sw.ini
    check "-o a directory: exit 2, one line" eval 'status_is 2 && one_line_matching "--output dir: is a directory"'
    sweep -o /dev/null sw.ini
    check "-o a character device: exit 2" eval 'status_is 2 && test -c /dev/null'
    sweep --point --set model.nu=1 --result ff sw.ini
    check "--result a FIFO: exit 2" status_is 2
    check "nothing written" eval '[ -z "$(ls | grep -v "^\(base\|sw.ini\|sb.ini\|ff\|dir\|out\|err\)$")" ] && [ -z "$(ls -A dir)" ]'
    if [ "$(id -u)" = 0 ]; then
        mount_tmpfs ro "size=64k,ro"
        sweep -o ro/s.csv sw.ini
        check "-o on a read-only file system: exit 2, one line" eval \
            'status_is 2 && one_line_matching "^gelview: sweep: --output ro/s.csv: cannot write in ro"'
        sweep --point --set model.nu=1 --result ro/p.csv sw.ini
        check "--result on a read-only file system: exit 2" status_is 2
    fi
    ;;
locks)  # 4: a second writer of an output is refused, naming the holder
    hold() {  # hold FILE: another process holds FILE's flock (its pid: $holder) until killed
        # the pid python reports itself: $! may be a launcher's (a pyenv shim forks python)
        "$python" -c 'import fcntl, os, sys, time
fd = os.open(sys.argv[1], os.O_RDONLY); fcntl.flock(fd, fcntl.LOCK_EX)
open("held.tmp", "w").write(str(os.getpid())); os.rename("held.tmp", "held.ok"); time.sleep(30)' "$1" &
        # a loaded machine can take seconds to start python: wait up to a minute
        for _ in $(seq 6000); do [ -s held.ok ] && break; sleep 0.01; done
        holder=$(cat held.ok)
        rm -f held.ok
    }
    release() {  # until the holder is gone (with it, its lock)
        kill "$holder"
        for _ in $(seq 500); do kill -0 "$holder" 2>/dev/null || break; sleep 0.01; done
        wait 2>/dev/null
    }
    for opt in --csv --profiles --summary; do
        echo keep >held
        hold held
        run "$one_d" --until 0.05 $opt held
        check "$opt held by another process: exit 2 naming it" eval \
            'status_is 2 && one_line_matching "^gelview: $opt held: in use by process $holder \(python"'
        check "$opt held: untouched" eval '[ "$(cat held)" = keep ]'
        release
    done
    mkdir frames
    hold frames
    run "$one_d" --until 0.05 --frames frames --csv f.csv
    check "--frames held: exit 2, nothing written" eval 'status_is 2 && [ -z "$(ls -A frames)" ] && test ! -e f.csv'
    release
    run "$one_d" --until 0.05 --csv fresh.csv --profiles fresh.prof --vtk v --vtk-every x
    check "bad input found after the locks: no file made to lock it" eval \
        'status_is 2 && one_line_matching "^gelview: --vtk-every x" && test ! -e fresh.csv -a ! -e fresh.prof'
    # two headless runs on one CSV at once: the second is refused, the first's rows whole
    slow=("$one_d" --until 3 --set solver.rtol=1e-10 --set solver.atol=1e-14 --set grid.gel_cells=288)
    "$gelview" --headless --quiet "${slow[@]}" --csv two.csv </dev/null 2>err1 &
    first=$!
    for _ in $(seq 500); do [ -s two.csv ] && break; sleep 0.005; done
    run "$one_d" --until 0.5 --csv two.csv
    check "a second run on the CSV: exit 2 naming the first" eval \
        'status_is 2 && one_line_matching "^gelview: --csv two.csv: in use by process $first "'
    wait $first
    check "the first run: exit 0, its rows whole and alone" eval \
        '[ $? -eq 0 ] && whole_rows two.csv && [ "$(tail -1 two.csv | cut -d, -f1)" = 3 ]'
    # a checkpoint stays locked through the renames that replace it
    "$gelview" --headless --quiet "${slow[@]}" --checkpoint x.ck --checkpoint-every 1 </dev/null 2>err1 &
    first=$!
    for _ in $(seq 500); do [ -e x.ck ] && break; sleep 0.005; done
    sleep 0.05  # a few checkpoints later
    run "$one_d" --until 0.05 --checkpoint x.ck
    check "--checkpoint of a running run, after its renames: exit 2 naming it" eval \
        'status_is 2 && one_line_matching "^gelview: --checkpoint x.ck: in use by process $first \(gelview\)"'
    wait $first
    check "the first run: exit 0, its checkpoint resumes" eval \
        '[ $? -eq 0 ] && run "${slow[@]}" --until 3.01 --resume x.ck && status_is 0'
    # a sweep and --collect on one CSV at once: no row lost
    sweep_file c.ini "$one_d" 'model.nu = 1:1024:1024'
    sweep_file s.ini "$one_d"
    : >c.csv
    hold c.csv
    sweep --collect c.ini
    check "--collect on a CSV held: exit 2 naming the holder" eval \
        'status_is 2 && one_line_matching "^gelview: sweep: --output c.csv: in use by process $holder "'
    sweep c.ini
    check "sweep on a CSV held: exit 2" status_is 2
    release
    for round in 1 2 3; do
        rm -f c.csv
        "$gelview" sweep --quiet c.ini </dev/null 2>err1 & first=$!
        sleep 0.0$round
        "$gelview" sweep --quiet --collect c.ini </dev/null 2>err2; second=$?
        wait $first; status=$?
        check "round $round: --collect beside a sweep: refused or done" eval '[ $second -le 2 ]'
        check "round $round: the sweep's 1024 rows, whole" eval \
            'status_is 0 && [ "$(wc -l <c.csv)" -eq 1025 ] && whole_rows c.csv'
    done
    ;;
sweep_full_disk)  # 5: the sweep's CSV on a full disk ends in a whole row, and says so
    need_root
    mount_tmpfs small "size=64k"
    sweep_file c.ini "$one_d" 'model.nu = 1:1024:1024'
    sweep -o small/c.csv --threads 1 c.ini
    check "full disk: exit 1, one line saying the CSV was cut back" eval 'status_is 1 && one_line_matching \
        "^gelview: sweep: cannot write small/c.csv: No space left on device \(cut back to its last whole row\)"'
    check "full disk: whole rows only" whole_rows small/c.csv
    check "full disk: some rows" eval '[ "$(wc -l <small/c.csv)" -gt 10 ]'
    ;;
dev_full)  # 6: what the queries print must reach standard output
    [ -c /dev/full ] || skip "no /dev/full"
    for q in --help --help-keys --man --list-presets --version "sweep --help"; do
        "$gelview" $q >/dev/full 2>err </dev/null; status=$?
        check "$q to /dev/full: exit 1, one line" eval \
            'status_is 1 && one_line_matching "^gelview: .*No space left on device"'
        "$gelview" $q >/dev/null 2>err </dev/null; status=$?
        check "$q to /dev/null: exit 0" status_is 0
    done
    ;;
resume_render)  # 7: a resumed run continues the frames' numbering; --movie is refused
    small=(--size 64x32 --set render.supersample=1)
    run "$one_d" --until 0.2 --frames f --checkpoint c.ck "${small[@]}"
    cp f/frame_00000.png first.png
    run "$one_d" --until 0.4 --frames f --resume c.ck "${small[@]}"
    check "resumed with --frames: exit 0" status_is 0
    check "resumed: frame k is at t = 0.05 k, frames 0 to 8" "$python" - f <<'PY'
import os, struct, sys
names = sorted(os.listdir(sys.argv[1]))
def t_of(path):
    d = open(path, "rb").read()[8:]
    while d:
        n, = struct.unpack(">I", d[:4])
        if d[4:8] == b"tEXt" and d[8:8 + n].split(b"\0", 1)[0] == b"t":
            return float(d[8:8 + n].split(b"\0", 1)[1])
        d = d[12 + n:]
ok = names == ["frame_%05d.png" % k for k in range(9)]
ok = ok and all(abs(t_of(os.path.join(sys.argv[1], f)) - 0.05 * k) < 1e-9 for k, f in enumerate(names))
sys.exit(0 if ok else 1)
PY
    check "resumed: the first part's frames kept" cmp first.png f/frame_00000.png
    cp c.ck d.ck
    run "$one_d" --until 0.4 --movie m.mp4 --resume d.ck
    check "--movie with --resume: exit 2, one line, nothing written" eval \
        'status_is 2 && one_line_matching "^gelview: --movie cannot be used with --resume" && test ! -e m.mp4 && cmp c.ck d.ck'
    ;;
sweep_changed)  # 8: a sweep resumed or collected after its base preset or [set] changed
    cp "$one_d" base
    sweep_file c.ini base
    sweep c.ini
    sed -i '$d' c.csv  # the last point unfinished, and a torn row after the others
    printf '2,ok,0.9' >>c.csv
    cp c.csv c_saved.csv; cp c.csv.meta.json meta_saved
    sed -i 's/^run.t_end = 0.05/run.t_end = 2/' c.ini
    sweep c.ini
    check "[set] changed, resumed: exit 2, one line" eval \
        'status_is 2 && one_line_matching "^c.csv: rows of another sweep: their base preset or \[set\] differ"'
    check "[set] changed: the CSV and its record untouched" eval 'cmp c.csv c_saved.csv && cmp c.csv.meta.json meta_saved'
    sweep --collect c.ini
    check "[set] changed, --collect: exit 2" status_is 2
    sed -i 's/^run.t_end = 2/run.t_end = 0.05/' c.ini
    sed -i 's/^chi = .*/chi = 0.4/' base
    sweep c.ini
    check "base preset changed, resumed: exit 2" eval 'status_is 2 && one_line_matching "rows of another sweep"'
    cp "$one_d" base
    sweep c.ini
    check "the same configuration again: resumed, exit 0" eval 'status_is 0 && [ "$(wc -l <c.csv)" -eq 3 ] && whole_rows c.csv'
    sweep --point --set model.nu=1 --result part.csv c.ini
    mkdir -p c.csv.parts && mv part.csv c.csv.parts/point_0000000.csv
    rm c.csv
    sed -i 's/^run.t_end = 0.05/run.t_end = 0.1/' c.ini
    sweep --collect c.ini
    check "a result of the old [set], --collect: exit 2 with the part's FILE:LINE" eval \
        'status_is 2 && one_line_matching "^c.csv.parts/point_0000000.csv:1: a result of another sweep" && test ! -e c.csv'
    ;;
collect_garbage)  # 9: --collect reads every field of every part
    sweep_file c.ini "$one_d"
    mkdir -p c.csv.parts
    for n in 1 2; do sweep --point --set model.nu=$n --result c.csv.parts/point_000000$((n - 1)).csv c.ini; done
    good=$(cat c.csv.parts/point_0000001.csv)
    for bad in 's/,ok,/,ok,GARBAGE/' 's/,ok,\([^,]*\),/,ok,\1,1,/' 's/,ok,[^,]*,/,ok,/' 's/,ok,/,done,/' \
               's/,ok,\([^,]*\),/,ok,\1x,/' 's/,$/,"why"/' 's/^2,/2x,/' 's/,ok,[^,]*,/,ok,nan,/'; do
        printf '%s\n' "$good" | sed "3$bad" >c.csv.parts/point_0000001.csv
        sweep --collect c.ini
        check "a part's row edited by $bad: exit 2, the part's FILE:LINE" eval \
            'status_is 2 && one_line_matching "^c.csv.parts/point_0000001.csv:3: not a row of a point"'
        check "$bad: no CSV written" test ! -e c.csv
    done
    printf '%s\n' "$good" >c.csv.parts/point_0000001.csv
    sweep --collect c.ini
    check "the parts as written: collected, exit 0" eval 'status_is 0 && [ "$(wc -l <c.csv)" -eq 3 ]'
    ;;
long_values)  # 10: a value longer than 127 characters is read whole (or refused), never cut
    tiny="0.$(printf '0%.0s' $(seq 130))15"  # 1.5e-131: cut at 127 characters it would be 0
    list="$(seq -s ', ' 1 35), 123.456789"   # 140 characters
    sweep_file l.ini "$one_d" "model.nu = $list"
    sweep --jobs l.ini
    check "a 140-character axis list: every value, the last one whole" eval \
        'status_is 0 && [ "$(wc -l <out)" -eq 36 ] && grep -q "model.nu=123.456789'"'"'" out'
    printf '[sweep]\npreset = %s\n[set]\nrun.t_end = %s\n[axes]\nmodel.nu = 1, 2\n' "$one_d" "$tiny" >t.ini
    sweep t.ini
    check "a 134-character [set] value: read whole, refused with its line" eval \
        'status_is 2 && one_line_matching "^t.ini:4: .*run.t_end = 1.5e-131"'
    printf '[run]\nt_end = %s\n' "$tiny" >p
    run p
    check "the same value in a preset: read whole" eval 'status_is 2 && one_line_matching "^p:2: .*1.5e-131"'
    run "$one_d" --set "run.t_end=$tiny"
    check "the same value in --set: read whole" eval 'status_is 2 && one_line_matching "1.5e-131"'
    printf '[sweep]\npreset = %s\n[axes]\nmodel.nu = 1, %s\n' "$one_d" "$(printf '0%.0s' $(seq 260))" >z.ini
    sweep z.ini
    check "a value beyond the line limit: refused with FILE:LINE" eval 'status_is 2 && one_line_matching "^z.ini:4: "'
    ;;
ranges)  # 11, 19: ranges without duplicates or extra fields; point counts without overflow
    for spec in '1e-3:1e-3:3' '1:1.0000000000001:3' '1e-3:1e-3:3 log'; do
        sweep_file r.ini "$one_d" "model.nu = $spec"
        sweep r.ini
        check "range $spec: exit 2, a value twice" eval 'status_is 2 && one_line_matching "^r.ini:6: model.nu: the range gives the value .* twice"'
    done
    sweep_file r.ini "$one_d" 'model.nu = 1:2:3:4'
    sweep r.ini
    check "range 1:2:3:4: exit 2" eval 'status_is 2 && one_line_matching "^r.ini:6: model.nu: expected start:stop:count"'
    sweep_file r.ini "$one_d" 'model.nu = 1:2:1000001'
    sweep r.ini
    check "a count of 1000001: exit 2 naming the maximum" eval \
        'status_is 2 && one_line_matching "^r.ini:6: model.nu: a count of 1000001 is more than a sweep.s 1000000 points"'
    printf '[sweep]\npreset = %s\n[axes]\nmodel.nu = 1:2:65536\nmodel.r = 1:2:65536\nmodel.chi = 1:2:65536\nmodel.gamma = 1:2:65536\n' "$one_d" >big.ini
    sweep --jobs big.ini
    check "four axes of 65536: exit 2, the count without overflow" eval \
        'status_is 2 && one_line_matching "^big.ini:0: 1.84467e\+19 points, more than 1000000"'
    ;;
film_points)  # 12: every point of a 2D sweep checked before anything runs
    printf '[sweep]\npreset = %s\n[set]\nrun.t_end = 0.01\n[axes]\ngrid.nx = 8, 10\n' "$presets/strong_acid" >f.ini
    sweep f.ini
    check "grid.nx = 8, 10: exit 2 at the axis line, nothing written" eval \
        'status_is 2 && one_line_matching "^f.ini:6: grid.nx = 10 must be a multiple of 4" && test ! -e f.csv'
    printf '[sweep]\npreset = %s\n[set]\nrun.t_end = 0.01\ngrid.nx = 8\nsolver.fixed_dt = 1e-3\n[axes]\nsolver.method = 0, 6\n' \
        "$presets/strong_acid" >m.ini
    sweep m.ini
    check "solver.method = 0, 6 on the film: exit 2 at the axis line (euler needs M = I)" eval \
        'status_is 2 && one_line_matching "^m.ini:8: solver.method = euler needs M = I" && test ! -e m.csv'
    ;;
sweep_base)  # 13: the base preset's own FILE:LINE and key survive; shipped names are found
    printf '[model]\nchi = x\n' >base
    sweep_file sb.ini base
    sweep sb.ini
    check "a bad base preset: its FILE:LINE and key, the sweep line named once" eval \
        'status_is 2 && one_line_matching "^base:2: model.chi: .x. is not a number \(the base preset of sb.ini:2\)$"'
    sweep_file sm.ini missing
    sweep sm.ini
    check "a missing base preset: the sweep line, once" eval \
        'status_is 2 && one_line_matching "^sm.ini:2: base preset missing: cannot open: No such file or directory$"'
    sweep_file sn.ini strong_acid_1d
    sweep sn.ini
    check "a shipped preset's name as the base: exit 0, two rows" eval 'status_is 0 && [ "$(wc -l <sn.csv)" -eq 3 ]'
    ;;
endless)  # 14: the reader stops at its first error; the sweep's option errors are gelview's
    start=$(date +%s%N)
    timeout 10 "$gelview" --headless --quiet /dev/zero </dev/null >out 2>err; status=$?
    check "--headless /dev/zero: exit 2 at once, one line" eval \
        'status_is 2 && one_line_matching "^/dev/zero:1: line contains a NUL byte"'
    check "--headless /dev/zero: under a second" eval '[ $(( ($(date +%s%N) - start) / 1000000 )) -lt 1000 ]'
    sweep_file c.ini "$one_d"
    sweep --bogus$'\e[2J' c.ini
    check "sweep --bogus with ESC: one line, prefixed, escaped" eval \
        'status_is 2 && one_line_matching "^gelview: sweep: unknown option .--bogus\\\\x1b\[2J." && ! grep -q $'"'"'\e'"'"' err'
    sweep -o
    check "sweep -o without a value: one line, prefixed" eval 'status_is 2 && one_line_matching "^gelview: sweep: -o needs a value"'
    ;;
overrides)  # 15: an override naming nothing is refused, exit 2, one line
    touch file
    mkdir folder
    for v in GELVIEW_SHADERS=/nonexistent GELVIEW_FONT=/nonexistent GELVIEW_RENDER_MODULE=/nonexistent \
             GELVIEW_SHADERS=file GELVIEW_FONT=folder GELVIEW_RENDER_MODULE=folder; do
        env "$v" timeout 60 "$gelview" --headless --quiet "$one_d" --until 0.05 --frames f \
            --size 64x32 </dev/null >out 2>err; status=$?
        check "$v with --frames: exit 2, one line naming it, nothing written" eval \
            'status_is 2 && one_line_matching "^gelview: ${v%%=*}=" && test ! -e f'
    done
    GELVIEW_FONT=/nonexistent run "$one_d" --until 0.05 --csv a.csv
    check "an override without rendering: not in the way" status_is 0
    ;;
panel_outputs)  # 17: the panel refuses the outputs it would not write
    command -v script >/dev/null || skip "needs script(1) for a terminal"
    for opt in "--frames f" "--movie m.mp4" "--frames f --fps 30"; do
        timeout 10 script -qec "'$gelview' '$one_d' $opt" /dev/null </dev/null >out 2>&1; status=$?
        tr -d '\r' <out >err
        check "the panel with $opt: exit 2, needs --headless, nothing written" eval \
            'status_is 2 && one_line_matching "^gelview: .*--frames, --movie.* need --headless" && test ! -e f -a ! -e m.mp4'
    done
    ;;
dt_init)  # 18: a first step too bold for the linear solver is retried smaller
    run "$presets/strong_acid" --set grid.nx=16 --set solver.dt_init=1 --until 0.05 --csv a.csv
    check "the film with solver.dt_init=1: exit 0, every row" eval \
        'status_is 0 && [ "$(tail -1 a.csv | cut -d, -f1)" = 0.05 ] && [ "$(wc -l <a.csv)" -eq 7 ]'
    run "$presets/strong_acid" --set grid.nx=16 --until 0.05 --csv b.csv
    check "the same rows as the automatic first step's, within the tolerances" same_rows a.csv b.csv 1e-3
    ;;
small_ones)  # 19: each a clear line
    sweep_file c.ini "$one_d"
    mkdir -p c.csv.parts && sweep --point --set model.nu=1 --result c.csv.parts/point_0000000.csv c.ini
    sweep --collect c.ini
    check "--collect with one point missing: '1 has'" eval 'status_is 1 && one_line_matching "1 has no result yet"'
    run "$one_d" --profiles p.csv --set run.output_dt=1e-7
    check "--max-output: profiles counted as such" eval \
        'status_is 2 && one_line_matching "0 CSV rows, 1.2e\+08 profile outputs"'
    run "$one_d" --movie m.mp4 --set render.frame_every=1e-6 --max-output 1M
    check "--max-output: the movie's frames counted" eval 'status_is 2 && one_line_matching "1.2e\+07 movie frames"'
    mkfifo ff
    run "$one_d" --resume ff
    check "--resume a FIFO: blamed on --resume" eval 'status_is 2 && one_line_matching "^gelview: --resume ff: is not a regular file"'
    mkdir bin
    printf '#!/bin/sh\ncase "$*" in *encoder=*) echo "Encoder libx264 [stand-in]:"; exit 0;; esac\nfor a; do out=$a; done\nhead -c 48 >"$out"\nexit 1\n' >bin/ffmpeg
    chmod +x bin/ffmpeg
    PATH="$work/bin:$PATH" run "$one_d" --until 0.2 --size 64x32 --movie bad.mp4 --keep-partial
    check "--keep-partial: a failed movie kept as FILE.partial, not as the movie" eval \
        'status_is 1 && [ "$(wc -l <err)" -eq 1 ] && test -s bad.mp4.partial -a ! -e bad.mp4'
    run "$one_d" --until 0.05 --set model.nu=100 --csv a.csv
    "$python" - <<'PY'
import json
m = json.load(open("a.csv.meta.json"))
json.dump(dict(m, solver=dict(m["solver"], **{"solver.rtol": 1e-6})), open("solver.json", "w"))
json.dump(dict(m, set=["model.nu=5"]), open("set.json", "w"))
json.dump(dict(m, preset=m["preset"].replace("\nchi = ", "\nchi = x ; ")), open("line.json", "w"))
PY
    run --replay solver.json --csv r.csv
    check "--replay with an edited \"solver\": exit 2, one line" eval 'status_is 2 && one_line_matching "^solver.json:0: \"solver\" has solver.rtol = 1e-06"'
    run --replay set.json --csv r.csv
    check "--replay with an edited \"set\": exit 2" eval 'status_is 2 && one_line_matching "^set.json:0: \"set\" has model.nu=5"'
    run --replay line.json --csv r.csv
    check "--replay: a preset line cited as a line of \"preset\"" eval 'status_is 2 && one_line_matching "^line.json\[preset\]:[0-9]+: model.chi"'
    sweep c.ini
    run --replay c.csv.meta.json --csv r.csv
    check "--replay of a sweep's record: exit 2" eval 'status_is 2 && one_line_matching "the record of a sweep"'
    check "--replay refused: nothing written" test ! -e r.csv
    if [ "$(id -u)" = 0 ]; then
        mount_tmpfs small "size=64k"
        run "$one_d" --until 0.5 --frames small/f --size 256x128
        check "frames on a full disk: exit 1, one line (no libpng line)" eval \
            'status_is 1 && one_line_matching "^gelview: run failed at t = .*No space left on device"'
    fi
    ;;
*)
    echo "faults.sh: unknown case $case"
    exit 1
    ;;
esac
echo "faults $case: $((checks - failures)) of $checks checks passed"
exit $((failures != 0))
