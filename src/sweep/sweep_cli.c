#include "sweep_cli.h"

#include <errno.h>
#include <getopt.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "out_lock.h"
#include "out_paths.h"
#include "provenance.h"
#include "sweep_internal.h"
#include "../shipped_presets.h"

/* ---- signals ---- */

/* Set by the handler, read by the queue and every solver between two steps. */
static volatile sig_atomic_t stop_signal;
static struct sigaction old_int, old_term;

static void on_signal(int sig)
{
    if (stop_signal)
        _exit(128 + sig);  /* a second Ctrl-C: at once (the rows on disk are whole) */
    stop_signal = sig;
}

const volatile sig_atomic_t *sweep_signals_install(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    stop_signal = 0;
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
    return &stop_signal;
}

void sweep_signals_restore(void)
{
    sigaction(SIGINT, &old_int, NULL);
    sigaction(SIGTERM, &old_term, NULL);
}

io_status sweep_signal_status(io_error *err)
{
    int sig = stop_signal;
    return io_fail(err, sig == SIGTERM ? IO_ESIGTERM : IO_ESIGINT, "gelview: sweep: stopped by "
                   "%s; the rows written are kept: run the same command again to go on",
                   sig == SIGTERM ? "SIGTERM" : "SIGINT");
}

/* ---- the command line ---- */

/* 0, or 1 when the help did not reach f (a full disk, a closed pipe). */
static int print_help(FILE *f)
{
    fputs("Usage: gelview sweep [--output FILE] [--threads N] [--quiet] SWEEPFILE\n"
          "       gelview sweep --jobs | --sbatch | --collect [--output FILE] SWEEPFILE\n"
          "       gelview sweep --point --set KEY=VALUE... --result FILE SWEEPFILE\n"
          "\n"
          "Runs every point of a sweep file (a base preset and axes over preset keys; README\n"
          "\"Sweeps\") and writes one CSV row per point: the point's values, its derived\n"
          "quantities (those of --summary) and, for a failed run, the reason. Points that\n"
          "have a row already are skipped, so the same command resumes a stopped sweep.\n"
          "\n"
          "Options:\n"
          "  -o, --output FILE  the CSV (default: the sweep file's name with .csv, here)\n"
          "  -j, --threads N    points run at once, one solver each (default: every core)\n"
          "  -q, --quiet        no progress line and no timing\n"
          "      --jobs         print one self-contained command line per point without a\n"
          "                     result; each writes FILE.parts/point_N.csv (for GNU parallel)\n"
          "      --sbatch       print a Slurm array job script running those lines\n"
          "      --collect      merge FILE.parts/ into the CSV (exit 1 while points miss)\n"
          "      --point        run the one point that --set gives, write it to --result\n"
          "  -h, --help         print this help and exit\n", f);
    if (fflush(f) == 0 && !ferror(f))
        return 0;
    fprintf(stderr, "gelview: sweep: cannot write the help: %s\n", strerror(errno));
    return 1;
}

/* msg may hold the user's text (an unknown option): io_fail escapes its control characters. */
static int usage(const char *msg)
{
    io_error e;
    io_fail(&e, IO_EINPUT, "gelview: sweep: %s (see gelview sweep --help)", msg);
    fprintf(stderr, "%s\n", e.msg);
    return 2;
}

/* getopt_long's '?' or ':' for the argument arg as a usage error, in gelview's words. */
static int bad_option(int c, const char *arg)
{
    char msg[IO_MSG_MAX / 2];
    if (c == ':')
        snprintf(msg, sizeof msg, "%s needs a value", arg);
    else if (optopt && optopt < 256 && strncmp(arg, "--", 2) != 0)
        snprintf(msg, sizeof msg, "unknown option '-%c'", optopt);
    else
        snprintf(msg, sizeof msg, "unknown option '%s'", arg);
    return usage(msg);
}

static const struct option LONG_OPTIONS[] = {
    { "output", required_argument, NULL, 'o' },  { "threads", required_argument, NULL, 'j' },
    { "quiet", no_argument, NULL, 'q' },         { "help", no_argument, NULL, 'h' },
    { "jobs", no_argument, NULL, 'J' },          { "sbatch", no_argument, NULL, 'S' },
    { "collect", no_argument, NULL, 'C' },       { "point", no_argument, NULL, 'P' },
    { "set", required_argument, NULL, 's' },     { "result", required_argument, NULL, 'r' },
    { NULL, 0, NULL, 0 }
};

/* The default CSV: the sweep file's name, its extension replaced by .csv, here. */
static void default_csv(sweep_opts *o)
{
    const char *base = strrchr(o->file, '/') ? strrchr(o->file, '/') + 1 : o->file;
    const char *dot = strrchr(base, '.');
    int n = dot && dot != base ? (int)(dot - base) : (int)strlen(base);
    snprintf(o->csv, sizeof o->csv, "%.*s.csv", n, base);
}

static int set_mode(sweep_opts *o, sweep_mode m)
{
    if (o->mode != MODE_RUN && o->mode != m)
        return usage("--jobs, --sbatch, --collect and --point exclude each other");
    o->mode = m;
    return 0;
}

static int parse_threads(sweep_opts *o, const char *text)
{
    char *end;
    errno = 0;
    long n = strtol(text, &end, 10);
    if (errno || end == text || *end || n < 1 || n > 1024)
        return usage("--threads needs a whole number from 1 to 1024");
    o->threads = (int)n;
    return 0;
}

static int parse_option(sweep_opts *o, int c)
{
    switch (c) {
    case 'o': snprintf(o->csv, sizeof o->csv, "%s", optarg); return 0;
    case 'j': return parse_threads(o, optarg);
    case 'q': o->quiet = 1; return 0;
    case 'J': return set_mode(o, MODE_JOBS);
    case 'S': return set_mode(o, MODE_SBATCH);
    case 'C': return set_mode(o, MODE_COLLECT);
    case 'P': return set_mode(o, MODE_POINT);
    case 's':
        if (o->n_sets == SWEEP_MAX_AXES)
            return usage("more --set than axes");
        o->sets[o->n_sets++] = optarg;
        return 0;
    case 'r': o->result = optarg; return 0;
    default: return usage("bad option");
    }
}

/* 0, 1 for --help, or the exit status of a usage error. */
static int parse_args(int argc, char **argv, sweep_opts *o)
{
    int c;
    optind = 1;
    opterr = 0;  /* getopt's own message would be unescaped and unprefixed */
    while ((c = getopt_long(argc, argv, "+:o:j:qh", LONG_OPTIONS, NULL)) != -1) {
        if (c == 'h')
            return 1;
        if (c == '?' || c == ':')
            return bad_option(c, argv[optind - 1]);
        int st = parse_option(o, c);
        if (st)
            return st;
    }
    if (optind != argc - 1)
        return usage(optind == argc ? "no sweep file given" : "more than one sweep file");
    o->file = argv[optind];
    if (!o->csv[0])
        default_csv(o);
    snprintf(o->parts, sizeof o->parts, "%s.parts", o->csv);
    if ((o->mode == MODE_POINT) != (o->result != NULL) || (o->mode != MODE_POINT && o->n_sets))
        return usage("--point goes with --set and --result, they with it only");
    return 0;
}

static int exit_code(io_status st)
{
    switch (st) {
    case IO_OK: return 0;
    case IO_EINPUT: return 2;
    case IO_ESIGINT: return 128 + SIGINT;
    case IO_ESIGTERM: return 128 + SIGTERM;
    default: return 1;
    }
}

/* Every path the mode reads or writes, by the headless run's rules (out_paths.h): outputs
 * regular files (or absent) in writable folders, distinct from each other and from the inputs
 * (the sweep file, its base preset), before anything is written. */
static io_status check_paths(const sweep_opts *o, const sweep_plan *pl, io_error *err)
{
    int point = o->mode == MODE_POINT, jobs = o->mode == MODE_JOBS || o->mode == MODE_SBATCH;
    char *meta = point || jobs ? NULL : provenance_path(o->csv);
    if (!point && !jobs && !meta)
        return io_fail(err, IO_EFAIL, "gelview: sweep: out of memory");
    const out_path paths[] = {
        { "sweep file", o->file, OUT_INPUT, 0, NULL },
        { "base preset", pl->preset_path, OUT_INPUT, 0, NULL },
        { "--output", point || jobs ? NULL : o->csv, OUT_REPLACED, 0, NULL },
        { "--output", meta, OUT_REPLACED, 0, NULL },
        { "--result", o->result, OUT_REPLACED, 0, NULL },
        { "--output", jobs ? o->parts : NULL, OUT_DIR, 0, "point_#.csv" },
    };
    io_error perr;
    io_status st = out_paths_check(paths, sizeof paths / sizeof paths[0], &perr);
    free(meta);
    return st == IO_OK ? IO_OK : io_fail(err, st, "gelview: sweep: %s", perr.msg);
}

/* The CSV that the sweep appends to, or --collect rewrites, locked until the end
 * (out_lock.h): a sweep and a --collect, or two sweeps, on one CSV would lose rows. */
static io_status lock_csv(const sweep_opts *o, out_locks *locks, io_error *err)
{
    io_error lerr;
    io_status st = out_lock(locks, "--output", o->csv, OUT_LOCK_CREATE, &lerr);
    return st == IO_OK ? IO_OK : io_fail(err, st, "gelview: sweep: %s", lerr.msg);
}

static io_status dispatch(const sweep_opts *o, const sweep_plan *pl, io_error *err)
{
    switch (o->mode) {
    case MODE_JOBS:
    case MODE_SBATCH: return sweep_jobs(o, pl, err);
    case MODE_COLLECT: return sweep_collect(o, pl, err);
    case MODE_POINT: return sweep_point_job(o, pl, err);
    default: return sweep_local(o, pl, err);
    }
}

/* A shipped preset's path (shipped_presets.h) for a sweep file's base preset. */
static void shipped(const char *name, char *path, size_t size)
{
    char found[PATH_MAX];
    io_error ignored;
    if (shipped_preset_path(name, found, &ignored) == IO_OK && strlen(found) < size)
        memcpy(path, found, strlen(found) + 1);
}

int sweep_main(int argc, char **argv)
{
    sweep_opts o = { .mode = MODE_RUN, .argc = argc, .argv = argv };
    int st = parse_args(argc, argv, &o);
    if (st == 1)
        return print_help(stdout);
    if (st)
        return st;
    sweep_plan *pl = malloc(sizeof *pl);
    io_error err = { "" };
    io_status ist = pl ? sweep_plan_load_shipped(pl, o.file, shipped, &err)
                       : io_fail(&err, IO_EFAIL, "gelview: sweep: out of memory");
    out_locks locks = { 0 };
    if (ist == IO_OK)
        ist = check_paths(&o, pl, &err);
    if (ist == IO_OK && (o.mode == MODE_RUN || o.mode == MODE_COLLECT))
        ist = lock_csv(&o, &locks, &err);
    if (ist == IO_OK)
        ist = dispatch(&o, pl, &err);
    if (ist == IO_EINPUT)  /* bad input writes nothing: not even the CSV made to lock it */
        out_locks_unlink_created(&locks);
    out_locks_release(&locks);
    if (ist != IO_OK)
        fprintf(stderr, "%s\n", err.msg);
    if (pl)
        sweep_plan_free(pl);
    free(pl);
    return exit_code(ist);
}
