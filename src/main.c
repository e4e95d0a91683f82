/* The command line: reads a preset (or a provenance record, --replay), applies --set/--until,
 * runs the simulation and writes the CSV time series with its record (provenance.h), frames,
 * movies and VTK files. The only file that sees every layer; the only function that exits is
 * main.
 *
 * Every step returns an io_status with its one-line message in an io_error (io_error.h);
 * main prints the message and exit_code() turns the status into the exit status: 0 the run
 * finished; 1 the run failed (the CSV keeps every row produced); 2 bad usage or bad input
 * (nothing written, not even an empty CSV file); 130/143 stopped by SIGINT/SIGTERM. */
#include <errno.h>
#include <getopt.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <sys/stat.h>
#include <unistd.h>

#include "gel_clock.h"
#include "cli_help.h"
#include "csv.h"
#include "out_lock.h"
#include "out_paths.h"
#include "profiles.h"
#include "sim.h"
#include "suggest.h"
#include "summary.h"
#include "sweep_cli.h"
#include "fit_cli.h"
#include "preset.h"
#include "progress.h"
#include "provenance.h"
#include "render_load.h"
#include "gelview_commit.h"
#include "out_run.h"
#include "render_sink.h"
#include "run_hooks.h"
#include "run_model.h"
#include "shipped_presets.h"
#include "tui.h"

#ifndef GELVIEW_VERSION
#define GELVIEW_VERSION "unknown"
#endif
#ifndef GELVIEW_BUILD_DATE
#define GELVIEW_BUILD_DATE ""
#endif

/* The output a run may write unless --max-output raises it: far beyond any real run (the
 * 2D preset with --vtk at every row writes ~0.26 GB), well below what fills a disk by a
 * typo. */
static const double DEFAULT_MAX_OUTPUT = 4e9;

/* ---- the options ---- */

/* Every option, in --help order, one entry each (adding an option is one entry here; its
 * value is then o->FIELD): the field of options it sets, its long name, its short form (0:
 * none), the name of its value (NULL: a flag, whose field is then set to its long name) and
 * its help (wrapped by cli_help.c). The usage line, --help and getopt_long's tables are made
 * from it. */
#define GELVIEW_OPTIONS(X) \
    X(headless, "headless", 0, NULL, \
        "run without the control panel (required when not on a terminal)") \
    X(until, "until", 'u', "T", "end the run at time T (tau), overriding run.t_end") \
    X(csv, "csv", 'c', "FILE", \
        "write the time series to FILE ('-': standard output), one row per run.output_dt " \
        "from t = 0, flushed as it is produced; with the panel (a file): the runs it shows, " \
        "each restart and live change marked by a '# ...' line") \
    X(set, "set", 's', "KEY=VALUE", "override a preset key (repeatable, applied in order)") \
    X(frames, "frames", 'f', "DIR", \
        "render a frame every render.frame_every to DIR/frame_00000.png, ... (a 1D preset gives " \
        "its column view: profiles and h(t))") \
    X(size, "size", 0, "WxH", "frame size in pixels (render.width x render.height)") \
    X(movie, "movie", 'm', "FILE", \
        "pipe the frames to ffmpeg, which writes FILE: .mp4 (H.264), .webm (VP9) or .gif") \
    X(fps, "fps", 0, "N", "the movie's frame rate in frames per second (default 20)") \
    X(keep_partial, "keep-partial", 0, NULL, \
        "keep a movie whose encoding failed, as FILE.partial (normally removed)") \
    X(profiles, "profiles", 0, "FILE", \
        "write the spatial profiles to FILE at every output row, as long-form CSV (2D: a line " \
        "per x point; 1D: per cell centre z; the columns are listed below)") \
    X(vtk_dir, "vtk", 0, "DIR", \
        "write VTK files for ParaView: DIR/gel.pvd (open it), the series of " \
        "DIR/gel_00000.vtm, ... (the gel, deformed, and the supernatant as two blocks; " \
        "zlib-compressed Float32)") \
    X(vtk_every, "vtk-every", 0, "N", \
        "VTK output every N output rows (and at the end); default: every render.frame_every, " \
        "the frames' times (5 rows in the presets)") \
    X(checkpoint, "checkpoint", 0, "FILE", \
        "save the whole state to FILE every 100 output rows, at the end and on SIGINT/SIGTERM " \
        "(then exit 130/143)") \
    X(checkpoint_every, "checkpoint-every", 0, "N", "checkpoint every N output rows instead") \
    X(resume, "resume", 0, "FILE", \
        "continue the run saved in FILE (same preset and --set; --until may differ), appending " \
        "to the CSV it was writing") \
    X(replay, "replay", 0, "FILE", \
        "rerun the configuration recorded in FILE, the OUTPUT.meta.json beside an earlier " \
        "run's CSV (in place of PRESET; --set and --until apply over it)") \
    X(max_output, "max-output", 0, "SIZE", \
        "refuse a run whose CSV, profiles, frames and VTK files would exceed SIZE bytes " \
        "(estimated before " \
        "the run; default 4G; k, M, G, T suffixes)") \
    X(summary, "summary", 0, "FILE", \
        "write the derived quantities (peak, time scales, hysteresis work, strain rates; 2D: " \
        "flow reversal, fronts) to FILE as JSON with their units ('-': standard output)") \
    X(quiet, "quiet", 'q', NULL, "print no progress and no summary (errors are still printed)") \
    X(help, "help", 'h', NULL, "print this help and exit") \
    X(help_keys, "help-keys", 0, NULL, \
        "print every preset key with its unit, range, default and meaning, and exit") \
    X(json, "json", 0, NULL, \
        "with --help-keys: the keys as JSON (name, unit, type, range, default, meaning, " \
        "layer, live or restart, named values)") \
    X(man, "man", 0, NULL, "print the manual page gelview(1) as roff and exit (gelview --man | man -l -)") \
    X(list_presets, "list-presets", 0, NULL, "print the names of the shipped presets and exit") \
    X(version, "version", 'V', NULL, "print the version (and the commit built from) and exit")

typedef struct {
#define OPTION_FIELD(field, ...) const char *field;
    GELVIEW_OPTIONS(OPTION_FIELD)
#undef OPTION_FIELD
    const char *preset;
    const char **sets;      /* the --set arguments in order */
    int n_sets;
    int argc;               /* the command line, for the provenance record */
    char **argv;
} options;

static const cli_option OPTIONS[] = {
#define OPTION_ROW(field, name, short_name, arg, help) \
    { name, short_name, arg, help, offsetof(options, field) },
    GELVIEW_OPTIONS(OPTION_ROW)
#undef OPTION_ROW
};
enum { N_OPTIONS = sizeof OPTIONS / sizeof OPTIONS[0] };

/* ---- usage ---- */

/* The one place statuses become exit codes. */
static int exit_code(io_status st)
{
    switch (st) {
    case IO_OK: return 0;
    case IO_EFAIL: return 1;
    case IO_EINPUT: return 2;
    case IO_ESIGINT: return 128 + SIGINT;
    case IO_ESIGTERM: return 128 + SIGTERM;
    }
    return 1;
}

/* A library's error as gelview prints it: bad input as it is ("FILE:LINE: message"), any
 * other failure after "gelview: ". */
static io_status adopt(io_error *e, io_status st, const io_error *lib)
{
    return io_fail(e, st, "%s%s", st == IO_EINPUT ? "" : "gelview: ", lib->msg);
}

static io_status usage_error(io_error *e, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
static io_status usage_error(io_error *e, const char *fmt, ...)
{
    char what[IO_MSG_MAX / 2];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    return io_fail(e, IO_EINPUT, "gelview: %s (see gelview --help)", what);
}

/* ---- arguments ---- */

/* The long options for getopt_long and its option string (":" first: gelview words its own
 * errors); an option without a short form returns 256 + its index. */
static void getopt_tables(struct option *longs, char *shorts)
{
    *shorts++ = ':';
    for (int i = 0; i < N_OPTIONS; i++) {
        const cli_option *d = &OPTIONS[i];
        longs[i] = (struct option){ d->name, d->arg ? required_argument : no_argument, NULL,
                                    d->short_name ? d->short_name : 256 + i };
        if (d->short_name) {
            *shorts++ = d->short_name;
            if (d->arg)
                *shorts++ = ':';
        }
    }
    longs[N_OPTIONS] = (struct option){ 0 };
    *shorts = '\0';
}

/* The option getopt_long returned as c, or NULL. */
static const cli_option *option_of(int c)
{
    for (int i = 0; i < N_OPTIONS; i++)
        if (c == (OPTIONS[i].short_name ? OPTIONS[i].short_name : 256 + i))
            return &OPTIONS[i];
    return NULL;
}

/* Option i's long name, for "did you mean" (suggest.h). */
static const char *option_name(void *ctx, size_t i)
{
    (void)ctx;
    return i < N_OPTIONS ? OPTIONS[i].name : NULL;
}

/* getopt_long's '?' (arg: the argument it stopped at) as a usage error. */
static io_status bad_option(const char *arg, int optopt_value, io_error *e)
{
    const cli_option *d = optopt_value ? option_of(optopt_value) : NULL;
    if (d)  /* a known option: a flag given a value */
        return usage_error(e, "--%s takes no value", d->name);
    if (optopt_value)
        return usage_error(e, "unknown option '-%c'", optopt_value);
    size_t n = strcspn(arg + 2, "="), matches = 0;
    for (int i = 0; i < N_OPTIONS; i++)
        matches += strncmp(OPTIONS[i].name, arg + 2, n) == 0;
    if (matches > 1)
        return usage_error(e, "ambiguous option '%s'", arg);
    char word[64], best[64];
    snprintf(word, sizeof word, "%.*s", (int)n, arg + 2);
    if (suggest_nearest(word, option_name, NULL, best, sizeof best))
        return usage_error(e, "unknown option '%s'; did you mean '--%s'?", arg, best);
    return usage_error(e, "unknown option '%s'", arg);
}

static void set_option(const cli_option *d, const char *value, options *o)
{
    *(const char **)((char *)o + d->field) = d->arg ? value : d->name;
    if (d->field == offsetof(options, set))
        o->sets[o->n_sets++] = value;
}

/* Whether an option that prints something and exits was given. */
static int is_query(const options *o)
{
    return o->help || o->help_keys || o->json || o->man || o->list_presets || o->version;
}

static io_status parse_args(int argc, char **argv, options *o, io_error *e)
{
    struct option longs[N_OPTIONS + 1];
    char shorts[2 + 2 * N_OPTIONS];
    getopt_tables(longs, shorts);
    opterr = 0;
    for (int c; (c = getopt_long(argc, argv, shorts, longs, NULL)) != -1;) {
        if (c == '?')
            return bad_option(argv[optind - 1], optopt, e);
        const cli_option *d = option_of(c == ':' ? optopt : c);
        if (c == ':')
            return usage_error(e, "--%s needs a value", d->name);
        set_option(d, optarg, o);
    }
    for (int i = optind; i < argc; i++) {
        if (o->replay)
            return usage_error(e, "--replay %s takes the place of a preset ('%s')", o->replay,
                               argv[i]);
        if (o->preset)
            return usage_error(e, "more than one preset given ('%s' and '%s')", o->preset,
                               argv[i]);
        o->preset = argv[i];
    }
    if (is_query(o))
        return IO_OK;
    if (!o->preset && !o->replay)
        return usage_error(e, "no preset given");
    return IO_OK;
}

/* ---- the preset ---- */

/* --size WxH as render.width and render.height, blamed on "--size WxH". */
static int apply_size(const char *size, preset *p, preset_error *err)
{
    char origin[PRESET_ORIGIN_MAX], w[32];
    snprintf(origin, sizeof origin, "--size %s", size);
    size_t n = strcspn(size, "x");
    if (size[n] != 'x' || n == 0 || n >= sizeof w || size[n + 1] == '\0') {
        io_fail(err, IO_EINPUT, "%s: want WIDTHxHEIGHT in pixels, e.g. 1280x512", origin);
        return -1;
    }
    snprintf(w, sizeof w, "%.*s", (int)n, size);
    if (preset_set(p, "render.width", w, origin, err) ||
        preset_set(p, "render.height", size + n + 1, origin, err))
        return -1;
    return 0;
}

/* File, then --set in order, then --until and --size; then the cross-key checks. Returns
 * IO_OK, or the status of the first error (in err). */
static io_status load_preset(const options *o, preset *p, preset_error *err)
{
    io_status st = preset_init(p, err);
    if (st == IO_OK)
        st = o->replay ? provenance_load(p, o->replay, err) : preset_load(p, o->preset, err);
    for (int i = 0; st == IO_OK && i < o->n_sets; i++)
        st = preset_apply_override(p, o->sets[i], err);
    if (st == IO_OK && o->until) {
        char origin[PRESET_ORIGIN_MAX];
        snprintf(origin, sizeof origin, "--until %s", o->until);
        st = preset_set(p, "run.t_end", o->until, origin, err);
    }
    if (st == IO_OK && o->size && apply_size(o->size, p, err))
        st = IO_EINPUT;
    if (st == IO_OK && preset_check(p, err))
        st = IO_EINPUT;
    return st;
}

/* ---- the run ---- */

typedef struct {
    const options *o;
    gel_sim *s;
    FILE *csv;
    csv_out *csv_rows;    /* csv's rows, written in blocks (csv.h) */
    FILE *report;         /* where the summary goes: stderr (NULL: --quiet) */
    progress progress;    /* the progress line on stderr (progress.h) */
    render_job *render;   /* --frames / --movie (NULL: none) */
    const gv_render_api *rapi; /* the loaded renderer module, when rendering */
    render_sink rsink;    /* render as a sink of the run loop */
    out_sinks sinks;      /* every output the run loop hands snapshots to (out_sink.h) */
    run_hooks *hooks;     /* --vtk, --checkpoint, --resume */
    gel_derived *derived; /* the derived quantities, tracked unless resumed */
    char *record;         /* the provenance record of every output (provenance.h) */
    char *sets_line;      /* the --set values on one line, for the PNG text */
    char model[GEL_MODEL_TEXT_MAX + 64]; /* the model the run resolved to (run_model.h) */
    out_locks locks;      /* every output, locked for the run's life (out_lock.h) */
    long rows;
    double wall0;
} job;

/* Where the run is, for the progress line. */
static progress_state progress_now(const job *j)
{
    return (progress_state){ .t = gel_sim_time(j->s), .steps = gel_sim_stats(j->s)->steps,
                             .frames = j->render ? j->rapi->job_frames(j->render) : -1 };
}

static void show_progress(job *j)
{
    progress_state now = progress_now(j);
    progress_update(&j->progress, &now, gel_clock());
}

/* The progress line ended, before a message or the summary. */
static void end_progress(job *j)
{
    progress_state now = progress_now(j);
    progress_end(&j->progress, &now, gel_clock());
}

static void print_summary(const job *j)
{
    const gel_stats *st = gel_sim_stats(j->s);
    if (!j->report)
        return;
    char krylov[48] = "";
    if (st->krylov_iters > 0)
        snprintf(krylov, sizeof krylov, ", %ld Krylov", st->krylov_iters);
    fprintf(j->report, "gelview: %s: t = %g reached, %ld output rows, %ld steps (%ld rejected), "
            "%ld Newton%s iterations, %.2f s wall\n", j->o->preset, gel_sim_time(j->s), j->rows,
            st->steps, st->rejected, st->newton_iters, krylov, gel_clock() - j->wall0);
    if (!j->derived)
        return;
    derived_result r;
    gel_derived_result(j->derived, &r);
    summary_print(j->report, "gelview: ", &r); /* every line on stderr starts with gelview: */
}

/* The derived quantities from t = 0 (a resumed run has not seen its start). */
static io_status track(job *j, io_error *e)
{
    gel_error gerr;
    if (run_hooks_resumed(j->hooks))
        return IO_OK;
    if (gel_derived_create(gel_sim_config(j->s), &j->derived, &gerr) == GEL_OK &&
        gel_sim_track(j->s, j->derived, &gerr) == GEL_OK)
        return IO_OK;
    return io_from_gel(e, IO_EFAIL, &gerr);
}

static io_status write_summary(job *j, io_error *e)
{
    if (!j->o->summary || !j->derived)
        return IO_OK;
    derived_result r;
    gel_derived_result(j->derived, &r);
    int to_stdout = strcmp(j->o->summary, "-") == 0;
    FILE *f = to_stdout ? stdout : fopen(j->o->summary, "w");
    if (!f)
        return io_fail(e, IO_EFAIL, "cannot create %s: %s", j->o->summary, strerror(errno));
    const summary_info info = { .preset = j->o->preset, .model = j->model,
                                .provenance = j->record };
    io_status st = summary_write_json(f, to_stdout ? "standard output" : j->o->summary, &info,
                                      &r, e);
    if (!to_stdout && fclose(f) != 0 && st == IO_OK)
        return io_fail(e, IO_EFAIL, "cannot write %s: %s", j->o->summary, strerror(errno));
    return st;
}

/* ---- the summaries as sinks (out_sink.h): written when the run has reached its end, after
 * the CSV's last rows ---- */

/* The progress line ended, then the summary on stderr. */
static io_status report_finish(void *self, const out_snapshot *end, io_error *e)
{
    (void)end;
    (void)e;
    end_progress(self);
    print_summary(self);
    return IO_OK;
}

static io_status summary_finish(void *self, const out_snapshot *end, io_error *e)
{
    (void)end;
    return write_summary(self, e);
}

static const out_sink_ops REPORT_SINK = { .name = "the summary on stderr",
                                          .next = out_sink_at_the_end, .finish = report_finish };
static const out_sink_ops SUMMARY_SINK = { .name = "--summary", .next = out_sink_at_the_end,
                                           .finish = summary_finish };

/* Every output of the run as a sink, in the order each stop hands them its snapshot. */
static io_status add_sinks(job *j, io_error *e)
{
    io_error serr;
    io_status st = j->csv_rows ? out_sinks_add(&j->sinks, &CSV_SINK, j->csv_rows, &serr) : IO_OK;
    if (!st)
        st = run_hooks_add_sinks(j->hooks, &j->sinks, j->csv_rows, &serr);
    j->rsink = (render_sink){ .api = j->rapi, .job = j->render };
    if (!st && j->render)
        st = render_sink_add(&j->sinks, &j->rsink, &serr);
    if (!st)
        st = out_sinks_add(&j->sinks, &REPORT_SINK, j, &serr);
    if (!st && j->o->summary)
        st = out_sinks_add(&j->sinks, &SUMMARY_SINK, j, &serr);
    return st ? adopt(e, st, &serr) : IO_OK;
}

/* Why the run loop stopped before the end, as gelview says it. */
static io_status run_stopped(job *j, const out_run *run, out_run_result res, io_error *e)
{
    io_error herr;
    end_progress(j);
    if (res == OUT_RUN_SINK)
        return adopt(e, run->status, &run->err);
    if (run->gerr.code == GEL_EINTR)  /* a signal during a long row: checkpoint where it stopped */
        return adopt(e, run_hooks_interrupted(j->hooks, j->s, run->last_done, j->csv_rows,
                                              &herr), &herr);
    double when = isnan(run->gerr.t) ? gel_sim_time(j->s) : run->gerr.t;
    return io_fail(e, IO_EFAIL, "gelview: run failed at t = %.9g: %s", when,
                   run->gerr.msg[0] ? run->gerr.msg : gel_status_name(run->gerr.code));
}

/* The run loop (out_run.h) over every output, from row 0 or after the resumed row; on
 * failure e says what went wrong. */
static io_status run_loop(job *j, io_error *e)
{
    out_run run;
    io_status st = add_sinks(j, e);
    if (st != IO_OK)
        return st;
    long first = run_hooks_resumed(j->hooks) ? run_hooks_first_row(j->hooks) + 1 : 0;
    out_run_init(&run, j->s, &j->sinks, first);
    out_run_result res;
    while ((res = out_run_step(&run)) == OUT_RUN_STOP) {
        j->rows = run.rows;
        if (run.stop.row > 0)
            show_progress(j);
    }
    if (res != OUT_RUN_END)
        return run_stopped(j, &run, res, e);
    gel_outputs out;
    out_snapshot end = out_run_snapshot(&run, &out);
    io_error ferr;
    if ((st = out_sinks_finish(&j->sinks, &end, &ferr))) {
        end_progress(j);
        return adopt(e, st, &ferr);
    }
    return IO_OK;
}

/* Opens the CSV ("-": standard output) and writes its header; a failure is bad input (the
 * run has not started). */
static FILE *open_csv(const char *path, io_error *e)
{
    FILE *f = strcmp(path, "-") == 0 ? stdout : fopen(path, "w");
    io_error werr;
    if (!f) {
        io_fail(e, IO_EINPUT, "gelview: cannot create %s: %s", path, strerror(errno));
        return NULL;
    }
    if (csv_write_header(f, path, &werr)) {
        io_fail(e, IO_EINPUT, "gelview: %s", werr.msg);
        if (f != stdout)
            fclose(f);
        return NULL;
    }
    return f;
}

static io_status close_csv(const options *o, FILE *f, io_error *e)
{
    if (!f || f == stdout || fclose(f) == 0)
        return IO_OK;
    return io_fail(e, IO_EFAIL, "gelview: cannot write %s: %s", o->csv, strerror(errno));
}

/* --fps as a number of frames per second (0 if not given); 0 if it is not one. */
static int parse_fps(const options *o, double *fps)
{
    char *end;
    *fps = o->fps ? strtod(o->fps, &end) : 0;
    return !o->fps || (end != o->fps && *end == '\0' && *fps > 0 && *fps <= 1000);
}

/* --frames / --movie: the renderer, the frame directory and ffmpeg, before any CSV. */
static io_status open_render(const options *o, job *j, io_error *e)
{
    gel_error gerr;
    double fps;
    parse_fps(o, &fps);  /* checked before the run (check_paths) */
    render_job_opts ro = { .frames_dir = o->frames, .movie = o->movie, .preset = o->preset,
                           .version = GELVIEW_VERSION, .settings = j->sets_line,
                           .provenance = j->record, .fps = fps,
                           .keep_partial = o->keep_partial != NULL };
    if (!o->frames && !o->movie)
        return IO_OK;
    if (!(j->rapi = render_load(&gerr)))  /* an installation problem, not bad input */
        return io_fail(e, IO_EFAIL, "gelview: cannot render: %s", gerr.msg);
    if (j->rapi->job_open(&ro, gel_sim_config(j->s), gel_sim_time(j->s), &j->render, &gerr) ==
        GEL_OK)
        return IO_OK;
    /* before the first step, like every other output: nothing is written yet */
    return io_fail(e, IO_EINPUT, "gelview: cannot render: %s", gerr.msg);
}

static io_status close_render(job *j, io_error *e)
{
    gel_error gerr;
    if (!j->render)
        return IO_OK;
    long frames = j->rapi->job_frames(j->render);
    if (j->rapi->job_close(&j->render, &gerr) != GEL_OK)
        return io_fail(e, IO_EFAIL, "gelview: %s", gerr.msg);
    if (j->report)
        fprintf(j->report, "gelview: %ld frames%s%s%s%s\n", frames, j->o->frames ? " in " : "",
                j->o->frames ? j->o->frames : "", j->o->movie ? ", movie " : "",
                j->o->movie ? j->o->movie : "");
    return IO_OK;
}

/* ---- before the run: every output's paths, locks and bytes, one row each ---- */

/* What the outputs' sizes are estimated from. */
typedef struct {
    const gel_config *c;
    const gel_sim *s;
    double rows, rendered, pixels;
    long vtk_every;
} volume;

/* The points of one snapshot of the fields, its chemistry's species and its lines in the
 * profiles (2D: x points; 1D: z cells); 0 if it cannot be taken. */
static int snapshot_shape(const gel_sim *s, double *points, double *species, double *lines)
{
    gel_fields f;
    gel_error gerr;
    if (gel_sim_fields(s, &f, &gerr) != GEL_OK)
        return 0;
    *points = (f.nx + 1.0) * (f.z.n + 3);
    *species = f.chem->n;
    *lines = f.nx > 1 ? f.nx : f.z.n;
    gel_fields_free(&f);
    return 1;
}

static double rows_count(const volume *v) { return v->rows; }
static double rendered_count(const volume *v) { return v->rendered; }
static double vtk_count(const volume *v) { return v->rows / (double)v->vtk_every + 1; }

static double csv_bytes(const volume *v, double n)
{
    (void)v;
    return n * 150;
}

static double profiles_bytes(const volume *v, double n)  /* ~110 bytes a line */
{
    double points, species, lines;
    return snapshot_shape(v->s, &points, &species, &lines) ? n * 110 * lines : 0;
}

static double frames_bytes(const volume *v, double n)  /* PNG: ~1 byte a pixel */
{
    return n * v->pixels;
}

/* H.264/VP9 of these smooth fields: ~0.1 byte a pixel a frame, far smaller than PNG. */
static double movie_bytes(const volume *v, double n)
{
    return 0.1 * n * v->pixels;
}

/* Float32, compressed: counted uncompressed, an upper bound; and the gel.pvd rewritten
 * after each (~80 bytes an entry). */
static double vtk_bytes(const volume *v, double n)
{
    double points, species, lines;
    if (!snapshot_shape(v->s, &points, &species, &lines))
        return 0;
    return n * (points * (species + 10) * 4 + 4000) + 40 * n * n;
}

/* An output of the headless run before it runs: where it writes, how that is locked, what
 * it writes. The sinks that write them are registered in add_sinks. */
typedef struct {
    const char *option;   /* "--csv" */
    const char *record;   /* its name among the provenance record's outputs (NULL: none) */
    size_t field;         /* its option's value in options */
    out_kind kind;
    const char *owns;     /* OUT_DIR: the names its writer makes there */
    int group;            /* out_path's group: the checkpoint may be the --resume file */
    int made;             /* created empty to be locked (unless a resumed run makes it) */
    int dash;             /* "-" is standard output: no path */
    int sidecar;          /* its provenance record beside it, FILE.meta.json */
    const char *label;    /* in the output volume as "N label" (NULL: not counted) */
    double (*count)(const volume *v);
    double (*bytes)(const volume *v, double count);
    unsigned (*shows)(const gel_config *c);  /* what it shows (run_model.h; NULL: nothing) */
} output_row;

#define FIELD(f) offsetof(options, f)
static const output_row OUTPUTS[] = {
    { "--csv", "csv", FIELD(csv), OUT_FILE, NULL, 0, 1, 1, 1, "CSV rows", rows_count,
      csv_bytes, run_shows_csv },
    { "--profiles", "profiles", FIELD(profiles), OUT_FILE, NULL, 0, 1, 0, 1,
      "profile outputs", rows_count, profiles_bytes, run_shows_profiles },
    { "--frames", "frames", FIELD(frames), OUT_DIR, "frame_#.png", 0, 0, 0, 0, "frames",
      rendered_count, frames_bytes, run_shows_frames },
    { "--movie", "movie", FIELD(movie), OUT_FILE, NULL, 0, 0, 0, 0, "movie frames",
      rendered_count, movie_bytes, run_shows_frames },
    { "--vtk", "vtk", FIELD(vtk_dir), OUT_DIR,
      "gel.pvd gel_#.vtm gel_#_gel.vts gel_#_supernatant.vtr", 0, 0, 0, 0, "VTK files",
      vtk_count, vtk_bytes, run_shows_vtk },
    { "--checkpoint", "checkpoint", FIELD(checkpoint), OUT_REPLACED, NULL, 1, 0, 0, 0, NULL,
      NULL, NULL, NULL },
    { "--summary", NULL, FIELD(summary), OUT_FILE, NULL, 0, 0, 1, 0, NULL, NULL, NULL,
      run_shows_summary },
};
#undef FIELD
enum { N_OUTPUTS = sizeof OUTPUTS / sizeof OUTPUTS[0] };

/* The option's value as given (NULL: not given). */
static const char *row_value(const output_row *r, const options *o)
{
    return *(const char *const *)((const char *)o + r->field);
}

/* Where row r writes (NULL: nowhere, or standard output), under the option named: the
 * checkpoint is the --resume file unless --checkpoint names another. */
static const char *row_path(const output_row *r, const options *o, const char **option)
{
    const char *v = row_value(r, o);
    *option = r->option;
    if (!v && r->group) {
        v = o->resume;
        *option = "--resume";
    }
    return v && r->dash && strcmp(v, "-") == 0 ? NULL : v;
}

/* The usage checks of the outputs' options among themselves. */
static io_status check_combinations(const options *o, io_error *e)
{
    double fps;
    if ((o->fps || o->keep_partial) && !o->movie)
        return usage_error(e, "--fps and --keep-partial need --movie");
    if (o->movie && o->resume)  /* ffmpeg cannot append: the movie would lack the first part */
        return usage_error(e, "--movie cannot be used with --resume (the movie would start at "
                           "the checkpoint): resume with --frames DIR, then make the movie "
                           "from all its frames");
    if (!parse_fps(o, &fps))
        return usage_error(e, "--fps %s: want frames per second, e.g. 30 (at most 1000)", o->fps);
    if (o->profiles && strcmp(o->profiles, "-") == 0)
        return usage_error(e, "--profiles -: want a file name (standard output is --csv's)");
    if (o->summary && o->csv && strcmp(o->summary, "-") == 0 && strcmp(o->csv, "-") == 0)
        return usage_error(e, "--csv - and --summary - both want standard output");
    return IO_OK;
}

/* The inputs, then every output's paths (and sidecars, made in sidecars[]); returns the
 * count, or -1 out of memory. */
static int output_paths(const options *o, out_path *paths, char **sidecars)
{
    int n = 0;
    paths[n++] = (out_path){ "preset", o->preset, OUT_INPUT, 0, NULL };
    paths[n++] = (out_path){ "--resume", o->resume, OUT_INPUT, 1, NULL };
    for (int i = 0; i < N_OUTPUTS; i++) {
        const output_row *r = &OUTPUTS[i];
        const char *option, *path = row_path(r, o, &option);
        paths[n++] = (out_path){ option, path, r->kind, r->group, r->owns };
        sidecars[i] = r->sidecar && path ? provenance_path(path) : NULL;
        if (r->sidecar && path && !sidecars[i])
            return -1;
        if (sidecars[i])
            paths[n++] = (out_path){ option, sidecars[i], OUT_REPLACED, 0, NULL };
    }
    return n;
}

/* Every file the run reads or writes (the CSV's provenance record too), before anything is
 * created (out_paths.h), and ffmpeg with its encoder for --movie. */
static io_status check_paths(const options *o, io_error *e)
{
    io_status st = check_combinations(o, e);
    if (st != IO_OK)
        return st;
    out_path paths[2 + 2 * N_OUTPUTS];
    char *sidecars[N_OUTPUTS] = { NULL };
    int n = output_paths(o, paths, sidecars);
    io_error perr;
    gel_error gerr;
    st = n < 0 ? io_fail(&perr, IO_EFAIL, "gelview: out of memory")
               : out_paths_check(paths, (size_t)n, &perr);
    for (int i = 0; i < N_OUTPUTS; i++)
        free(sidecars[i]);
    if (st != IO_OK)  /* "--csv PATH: why", like a preset's "FILE:LINE: why" */
        return io_fail(e, st, "%s", perr.msg);
    const gv_render_api *api = o->movie ? render_load(&gerr) : NULL;
    if (o->movie && !api)
        return io_fail(e, IO_EFAIL, "gelview: cannot render: %s", gerr.msg);
    if (o->movie && api->movie_check(o->movie, &gerr) != GEL_OK)
        return io_fail(e, IO_EINPUT, "gelview: %s", gerr.msg);
    return IO_OK;
}

/* "4e9", "500M", "2G": bytes (k, M, G, T are powers of 1000). */
static int parse_bytes(const char *text, double *v)
{
    char *end;
    errno = 0;
    double x = strtod(text, &end);
    const char *units = "kMGT";
    const char *u = *end ? strchr(units, *end) : NULL;
    if (u && end[1] == '\0')
        x *= pow(1000.0, (double)(u - units + 1));
    else if (*end)
        return 0;
    *v = x;
    return errno == 0 && end != text && isfinite(x) && x > 0;
}

/* Bytes the run would write, output by output (OUTPUTS' sizes); what says how many of
 * each counted output ("0 CSV rows, ..."). */
static double output_bytes(const options *o, const run_hooks_opts *ho, const gel_sim *s,
                           char *what, size_t size)
{
    const gel_config *c = gel_sim_config(s);
    volume v = { .c = c, .s = s, .rows = floor(c->run.t_end / c->run.output_dt) + 2,
                 .rendered = floor(c->run.t_end / c->render.frame_every) + 2,
                 .pixels = (double)c->render.width * c->render.height,
                 .vtk_every = run_hooks_vtk_every(ho, c) };
    double bytes = 0;
    size_t len = 0;
    what[0] = '\0';
    for (int i = 0; i < N_OUTPUTS; i++) {
        const output_row *r = &OUTPUTS[i];
        if (!r->label)
            continue;
        double n = row_value(r, o) ? r->count(&v) : 0;
        bytes += n > 0 ? r->bytes(&v, n) : 0;
        if (len < size)
            len += (size_t)snprintf(what + len, size - len, "%s%.3g %s", len ? ", " : "", n,
                                    r->label);
    }
    return bytes;
}

static io_status check_volume(const options *o, const run_hooks_opts *ho, const gel_sim *s,
                              io_error *e)
{
    double limit = DEFAULT_MAX_OUTPUT;
    char what[160];
    if (o->max_output && !parse_bytes(o->max_output, &limit))
        return usage_error(e, "--max-output %s: want a size in bytes, e.g. 4e9 or 20G",
                           o->max_output);
    double bytes = output_bytes(o, ho, s, what, sizeof what);
    if (bytes <= limit)
        return IO_OK;
    return io_fail(e, IO_EINPUT, "gelview: the run would write about %.3g GB (%s), more than "
                   "--max-output %.3g GB: coarsen run.output_dt, render.frame_every or "
                   "--vtk-every, or raise --max-output", bytes / 1e9, what, limit / 1e9);
}

/* The provenance record of this run (provenance.h), for every output it writes. */
static io_status make_record(const options *o, const preset *p, job *j, io_error *e)
{
    const char *given[N_OUTPUTS][2];
    int n = 0;
    for (int k = 0; k < N_OUTPUTS; k++)
        if (OUTPUTS[k].record && row_value(&OUTPUTS[k], o)) {
            given[n][0] = OUTPUTS[k].record;
            given[n++][1] = row_value(&OUTPUTS[k], o);
        }
    prov_info info = { .version = GELVIEW_VERSION, .argc = o->argc, .argv = o->argv,
                       .preset_file = o->preset, .sets = o->sets, .n_sets = o->n_sets,
                       .outputs = given, .n_outputs = n, .model = j->model };
    io_error perr;
    if (!(j->record = provenance_record(&info, p, &perr)) ||
        !(j->sets_line = provenance_sets(&info)))
        return io_fail(e, IO_EFAIL, "gelview: out of memory");
    return IO_OK;
}

/* The record beside the CSV (not for standard output), before the CSV itself. */
static io_status write_sidecar(const options *o, const job *j, io_error *e)
{
    io_error perr;
    if (!o->csv || strcmp(o->csv, "-") == 0 || provenance_write(o->csv, j->record, &perr) == 0)
        return IO_OK;
    return io_fail(e, IO_EINPUT, "gelview: %s", perr.msg);
}

/* The record beside --profiles: the run's, with the profile columns of its dimension. */
static io_status write_profiles_sidecar(const options *o, const preset *p, io_error *e)
{
    size_t count;
    const profile_column *t = profiles_table(&count);
    prov_column cols[64];
    int n = 0;
    for (size_t i = 0; i < count && n < 64; i++)
        if (t[i].dimension == p->cfg.dimension)
            cols[n++] = (prov_column){ t[i].name, t[i].unit };
    const char *outs[][2] = { { "profiles", o->profiles } };
    prov_info info = { .version = GELVIEW_VERSION, .argc = o->argc, .argv = o->argv,
                       .preset_file = o->preset, .sets = o->sets, .n_sets = o->n_sets,
                       .outputs = outs, .n_outputs = 1, .columns = cols, .n_columns = n };
    io_error perr;
    char *record = provenance_record(&info, p, &perr);
    io_status st = record ? provenance_write(o->profiles, record, &perr) : IO_EFAIL;
    free(record);
    return st == IO_OK ? IO_OK : io_fail(e, IO_EINPUT, "gelview: %s", perr.msg);
}

/* Every output locked (out_lock.h) before it is written: the CSV and profiles are created
 * to be locked, unless a resumed run is to create them; what exists (a checkpoint, frame
 * and VTK folders) is locked as found. Called again once everything is open, for what
 * opening created. */
static io_status lock_outputs(const options *o, job *j, int opened, io_error *e)
{
    out_lock_mode made = o->resume || opened ? OUT_LOCK_EXISTING : OUT_LOCK_CREATE;
    io_status st = IO_OK;
    for (int k = 0; st == IO_OK && k < N_OUTPUTS; k++) {
        const char *named, *path = row_path(&OUTPUTS[k], o, &named);
        st = out_lock(&j->locks, OUTPUTS[k].option, path,  /* blamed on its own option */
                      OUTPUTS[k].made ? made : OUT_LOCK_EXISTING, e);
    }
    return st;
}

/* VTK, checkpoints, frames, the movie, the CSV and its record, before the first step. */
static io_status open_outputs(const options *o, run_hooks_opts ho, const preset *p, job *j,
                              io_error *e)
{
    io_error herr;
    io_status st = lock_outputs(o, j, 0, e);
    if (st == IO_OK)
        st = make_record(o, p, j, e);
    ho.provenance = j->record;
    if (st == IO_OK && (st = run_hooks_open(&ho, p, j->s, &j->hooks, &herr)))
        adopt(e, st, &herr);
    else if (st == IO_OK)
        gel_sim_set_stop_flag(j->s, run_hooks_stop_flag(j->hooks));
    if (st == IO_OK)
        st = open_render(o, j, e);
    if (st == IO_OK)
        st = write_sidecar(o, j, e);
    if (st == IO_OK && o->profiles)
        st = write_profiles_sidecar(o, p, e);
    j->csv = run_hooks_csv(j->hooks);  /* a resumed run's CSV, opened for appending */
    if (st == IO_OK && o->csv && !j->csv && !(j->csv = open_csv(o->csv, e)))
        st = IO_EINPUT;
    if (st == IO_OK && j->csv && (st = csv_out_open(j->csv, o->csv, &j->csv_rows, &herr)))
        adopt(e, st, &herr);
    if (st == IO_OK)
        st = lock_outputs(o, j, 1, e);
    if (st == IO_EINPUT)  /* bad input writes nothing: not even the files made to lock */
        out_locks_unlink_created(&j->locks);
    return st;
}

/* What this run shows, output by output (run_model.h): the model is chosen for it. */
static int shown_outputs(const options *o, const gel_config *c, gel_shown *out)
{
    int n = 0;
    for (int i = 0; i < N_OUTPUTS; i++)
        if (OUTPUTS[i].shows && row_value(&OUTPUTS[i], o))
            out[n++] = (gel_shown){ OUTPUTS[i].option, OUTPUTS[i].shows(c) };
    if (!o->quiet)
        out[n++] = (gel_shown){ "the summary on stderr", run_shows_summary(c) };
    return n;
}

/* The headless run; the first error is the one reported. */
static io_status run_job(const options *o, preset *p, io_error *e)
{
    job j = { .o = o, .wall0 = gel_clock() };
    gel_shown shown[8];
    gel_model_choice choice;
    run_choose_model(p, shown, shown_outputs(o, &p->cfg, shown), &choice, j.model,
                     sizeof j.model);
    if (o->summary && o->resume)  /* its quantities need the run from t = 0 */
        return usage_error(e, "--summary cannot be used with --resume");
    run_hooks_opts ho = { .vtk_dir = o->vtk_dir, .vtk_every = o->vtk_every,
                          .checkpoint = o->checkpoint, .checkpoint_every = o->checkpoint_every,
                          .resume = o->resume, .csv = o->csv, .profiles = o->profiles };
    io_status st = check_paths(o, e);
    if (st == IO_OK)
        st = run_sim_create(p, "gelview: ", &j.s, e); /* before any output file */
    if (st == IO_OK && (st = check_volume(o, &ho, j.s, e)))
        gel_sim_free(&j.s);
    if (st != IO_OK)
        return st;
    st = open_outputs(o, ho, p, &j, e);
    j.report = o->quiet ? NULL : stderr;
    if (st == IO_OK)
        run_model_print(&p->cfg, &choice, j.model, j.report, stderr, "gelview: ");
    progress_start(&j.progress, j.report, j.report && isatty(fileno(j.report)),
                   gel_sim_time(j.s), gel_sim_config(j.s)->run.t_end, j.wall0);
    if (st == IO_OK && (o->summary || j.report)) /* nobody reads them under --quiet alone */
        st = track(&j, e);
    if (st == IO_OK)
        st = run_loop(&j, e);
    io_error later[2], cerr;  /* closing errors count only after a run that went well */
    io_status cst = csv_out_close(&j.csv_rows, &cerr); /* the rows of a failed run too */
    if (cst)
        adopt(&later[0], cst, &cerr);
    io_status fst = close_csv(o, j.csv, cst ? &cerr : &later[0]);
    cst = cst ? cst : fst;
    io_status rst = close_render(&j, &later[1]);
    io_error ignored;  /* no sink of the headless run owns what it writes: closed above */
    out_sinks_close(&j.sinks, &ignored);
    run_hooks_close(&j.hooks);
    out_locks_release(&j.locks);
    gel_sim_free(&j.s);
    gel_derived_free(&j.derived);
    free(j.record);
    free(j.sets_line);
    if (st == IO_OK && (cst || rst)) {
        *e = later[cst ? 0 : 1];
        st = cst ? cst : rst;
    }
    return st;
}

/* The panel's 'p': the current frame to a PNG (called on the panel's solver thread). */
static int panel_render(void *ctx, const gel_sim *sim, const char *path, char *msg, size_t size)
{
    const options *o = ctx;
    gel_error err;
    const gv_render_api *api = render_load(&err);
    gel_outputs out;
    gel_fields f;
    gel_sim_outputs(sim, &out);
    if (!api || gel_sim_fields(sim, &f, &err) != GEL_OK) {
        snprintf(msg, size, "%s", err.msg);
        return -1;
    }
    render_snap snap = { .out = &out, .fields = &f };
    gel_status st = api->snapshot(gel_sim_config(sim), &snap, path, o->preset,
                                  "gelview " GELVIEW_VERSION, &err);
    gel_fields_free(&f);
    if (st == GEL_OK)
        return 0;
    snprintf(msg, size, "%s", err.msg);
    return -1;
}

/* On a terminal, without --headless: the control panel (src/tui); --csv and --profiles
 * record its runs. */
static io_status run_panel(const options *o, const preset *p, io_error *e)
{
    tui_opts t = { .render = panel_render, .render_ctx = (void *)o, .csv = o->csv,
                   .profiles = o->profiles };
    io_error terr;
    if (o->vtk_dir || o->checkpoint || o->resume || o->summary || o->frames || o->movie ||
        o->fps || o->keep_partial)  /* the panel writes none of them: said, not ignored */
        return usage_error(e, "--frames, --movie, --fps, --keep-partial, --vtk, --checkpoint, "
                           "--resume and --summary need --headless");
    io_status st = tui_run(p, &t, &terr);
    return st == IO_OK ? IO_OK : adopt(e, st, &terr);
}

/* Without --headless gelview wants a terminal, for the control panel. */
static io_status needs_headless(const options *o, io_error *e)
{
    if (o->headless || (isatty(STDIN_FILENO) && isatty(STDOUT_FILENO)))
        return IO_OK;
    return io_fail(e, IO_EINPUT, "gelview: not on a terminal: use gelview --headless %s "
                   "[--csv FILE]", o->preset);
}

/* $GELVIEW_SHADERS (a folder), $GELVIEW_FONT and $GELVIEW_RENDER_MODULE (files) name what
 * the renderer is to use instead of its own: one that names nothing is a mistake to report,
 * not a reason to fall back quietly. Checked when gelview renders (--frames, --movie, the
 * panel's 'p'). */
static io_status check_overrides(const options *o, io_error *e)
{
    static const struct {
        const char *name;
        int dir;
    } env[] = { { "GELVIEW_SHADERS", 1 }, { "GELVIEW_FONT", 0 }, { "GELVIEW_RENDER_MODULE", 0 } };
    if (o->headless && !o->frames && !o->movie)
        return IO_OK;
    for (size_t k = 0; k < sizeof env / sizeof env[0]; k++) {
        const char *v = getenv(env[k].name);
        struct stat st;
        if (!v || !*v)
            continue;
        if (stat(v, &st) != 0 || access(v, R_OK) != 0)
            return io_fail(e, IO_EINPUT, "gelview: %s=%s: %s (unset it to use gelview's own)",
                           env[k].name, v, strerror(errno));
        if (env[k].dir ? !S_ISDIR(st.st_mode) : !S_ISREG(st.st_mode))
            return io_fail(e, IO_EINPUT, "gelview: %s=%s: not a %s", env[k].name, v,
                           env[k].dir ? "folder" : "regular file");
    }
    return IO_OK;
}

/* The checks and the preset (a file, or a shipped preset's name) of a run, before it
 * starts; o->preset becomes the file read (in path). */
static io_status prepare(options *o, preset *p, char path[PATH_MAX], io_error *e)
{
    io_error perr;
    io_status st = needs_headless(o, e);
    if (st == IO_OK)
        st = check_overrides(o, e);
    if (st != IO_OK)
        return st;
    if (o->replay)
        o->preset = o->replay;  /* the record is the input */
    else if ((st = shipped_preset_path(o->preset, path, &perr)) == IO_OK)
        o->preset = path;
    if (st == IO_OK)
        st = load_preset(o, p, &perr);
    return st == IO_OK ? IO_OK : adopt(e, st, &perr);
}

/* What went to standard output reached it: a full disk or a closed pipe is a failure, not
 * a help text that seemed printed. */
static io_status printed(io_error *e)
{
    if (fflush(stdout) == 0 && !ferror(stdout))
        return IO_OK;
    return io_fail(e, IO_EFAIL, "gelview: cannot write to standard output: %s",
                   strerror(errno));
}

/* --help, --help-keys, --man, --list-presets and --version; IO_OK for none of them. */
static io_status query(const options *o, io_error *e)
{
    const cli_doc doc = { .options = OPTIONS, .n_options = N_OPTIONS, .version = GELVIEW_VERSION,
                          .data_dir = GELVIEW_DATA_DIR, .module_dir = GELVIEW_MODULE_DIR,
                          .doc_dir = GELVIEW_DOC_DIR, .date = GELVIEW_BUILD_DATE };
    if (o->json && !o->help_keys)
        return usage_error(e, "--json goes with --help-keys");
    if (o->help)
        cli_print_help(stdout, &doc);
    else if (o->help_keys && o->json)
        cli_print_keys_json(stdout);
    else if (o->help_keys)
        cli_print_keys(stdout);
    else if (o->man)
        cli_print_man(stdout, &doc);
    else if (o->list_presets && shipped_presets_list(stdout, e) != IO_OK)
        return IO_EFAIL;
    else if (o->version)
        printf("gelview %s\n%s%s%s", GELVIEW_VERSION, GELVIEW_COMMIT[0] ? "commit " : "",
               GELVIEW_COMMIT, GELVIEW_COMMIT[0] ? "\n" : "");
    return printed(e);
}

/* Whether msg starts with "gelview: " or a preset file's "FILE:LINE: "; every other message
 * (an option's blame, "--set KEY=VALUE: why") gets "gelview: " when printed. */
static int has_prefix(const char *msg)
{
    const char *colon = strchr(msg, ':');
    size_t digits = colon ? strspn(colon + 1, "0123456789") : 0;
    return strncmp(msg, "gelview: ", 9) == 0 ||
           (digits > 0 && strncmp(colon + 1 + digits, ": ", 2) == 0);
}

/* Whether the prepared run may start OpenMP threads: the headless column never does (its
 * solver is serial); the panel may be switched to the film. */
static int may_use_threads(const options *o, const preset *p)
{
    return !o->headless || p->cfg.dimension != 1;
}

/* libgomp reads its wait policy once, as it loads. Its default idle threads spin long
 * (300 000 rounds): with another process on the cores a spinning thread takes the core the
 * solver needs, and the film's threads ran slower than one thread. Passive waits avoid that
 * but pay a futex wake at every parallel loop, which the film's many short loops feel. A
 * short spin (GOMP_SPINCOUNT=10000) keeps the wake-up cheap between loops and yields the
 * core soon after (docs/benchmarks.md "Timings of the defaults"). So gelview restarts itself
 * once with that spin count, unless the user chose a policy or a spin count; if the restart
 * fails it runs on. A run without threads (and a query) is spared the restart: it would
 * double the process's start-up for nothing. */
static void prefer_short_spins(char **argv)
{
    if (getenv("OMP_WAIT_POLICY") || getenv("GOMP_SPINCOUNT") ||
        setenv("GOMP_SPINCOUNT", "10000", 1) != 0)
        return;
    execv("/proc/self/exe", argv);
}

int main(int argc, char **argv)
{
    int sub = argc > 1 && (strcmp(argv[1], "sweep") == 0 || strcmp(argv[1], "fit") == 0 ||
                           strcmp(argv[1], "optimize") == 0);
    if (sub)
        prefer_short_spins(argv);
    if (argc > 1 && strcmp(argv[1], "sweep") == 0)
        return sweep_main(argc - 1, argv + 1);
    if (sub)
        return fit_cli_main(argc - 1, argv + 1);
    options o = { .sets = calloc((size_t)argc, sizeof(const char *)), .argc = argc,
                  .argv = argv };
    preset *p = malloc(sizeof *p);
    io_error e = { "" };
    char path[PATH_MAX];
    char **given = malloc(sizeof(char *) * ((size_t)argc + 1)); /* getopt permutes argv */
    if (given)
        memcpy(given, argv, sizeof(char *) * ((size_t)argc + 1));
    io_status st = (!o.sets || !p || !given) ? io_fail(&e, IO_EFAIL, "gelview: out of memory")
                                   : parse_args(argc, argv, &o, &e);
    int ask = st == IO_OK && is_query(&o);
    if (st == IO_OK && !ask && (st = prepare(&o, p, path, &e)) == IO_OK &&
        may_use_threads(&o, p))
        prefer_short_spins(given);  /* the new process prepares again: nothing has run yet */
    if (st == IO_OK)
        st = ask ? query(&o, &e) : o.headless ? run_job(&o, p, &e) : run_panel(&o, p, &e);
    if (st != IO_OK)
        fprintf(stderr, "%s%s\n", has_prefix(e.msg) ? "" : "gelview: ", e.msg);
    free(p);
    free(o.sets);
    free(given);
    return exit_code(st);
}
