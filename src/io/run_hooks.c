#include "run_hooks.h"

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "checkpoint.h"
#include "profiles.h"
#include "vtk.h"

enum { DEFAULT_CHECKPOINT_EVERY = 100 };

/* Set by the handler, read by the run loop after every row: all a handler may safely do. */
static volatile sig_atomic_t stop_signal;

/* The first SIGINT/SIGTERM asks for a stop after the row (and its checkpoint); a second one
 * stops at once: the checkpoint on disk is then the last one written (a rename makes it
 * whole), and the CSV beyond it is cut back when the run is resumed. */
static void on_signal(int sig)
{
    if (stop_signal)
        _exit(128 + sig);
    stop_signal = sig;
}

struct run_hooks {
    profiles *prof;        /* --profiles (NULL: none) */
    vtk_series *vtk;
    long vtk_every;
    const char *ck_path;   /* NULL: no checkpoints */
    int ck_lock;           /* the checkpoint last written, flock'ed (-1: none yet) */
    long ck_every;
    double *snap;
    size_t n_snap;
    long first_row;        /* 0, or the resumed checkpoint's row */
    int resumed;           /* first_row is a checkpoint's (row 0 included) */
    FILE *resumed_csv;     /* a resumed run's CSV, opened for appending */
    /* The CSV file as far as the checkpoints know it (csv_path NULL: not a regular file). */
    const char *csv_path;
    long csv_rows;
    long long csv_bytes;   /* bytes covered by csv_crc */
    unsigned long csv_crc;
    csv_out *csv;          /* the CSV's rows (NULL: no CSV), flushed before a checkpoint */
    int signals_installed;
    struct sigaction old_int, old_term;
};

/* "N" as a whole number >= 1 (NULL: def). */
static int parse_every(const char *text, long def, long *v)
{
    if (!text) {
        *v = def;
        return 1;
    }
    char *end;
    errno = 0;
    long n = strtol(text, &end, 10);
    if (errno || end == text || *end || n < 1)
        return 0;
    *v = n;
    return 1;
}

long run_hooks_vtk_every(const run_hooks_opts *o, const gel_config *cfg)
{
    long n;
    if (o && o->vtk_every)
        return parse_every(o->vtk_every, 1, &n) ? n : 1;
    n = lround(cfg->render.frame_every / cfg->run.output_dt);
    return n > 1 ? n : 1;
}

static int is_regular(const char *path)
{
    struct stat sb;
    return stat(path, &sb) == 0 && S_ISREG(sb.st_mode);
}

/* Extends h->csv_crc over the CSV's bytes from h->csv_bytes to `to`. */
static int crc_csv_to(run_hooks *h, long long to)
{
    FILE *f = fopen(h->csv_path, "rb");
    if (!f)
        return -1;
    int ok = fseeko(f, (off_t)h->csv_bytes, SEEK_SET) == 0;
    char buf[1 << 15];
    while (ok && h->csv_bytes < to) {
        size_t want = (size_t)(to - h->csv_bytes < (long long)sizeof buf ? to - h->csv_bytes
                                                                          : (long long)sizeof buf);
        size_t got = fread(buf, 1, want, f);
        h->csv_crc = checkpoint_crc32(h->csv_crc, buf, got);
        h->csv_bytes += (long long)got;
        ok = got == want;
    }
    fclose(f);
    return ok ? 0 : -1;
}

/* ---- resuming ---- */

static void format_value(const gel_config *cfg, const gel_param_desc *d, char *buf, size_t n)
{
    double v = gel_param_get(cfg, d);
    if (isnan(v)) {
        snprintf(buf, n, "unset");
        return;
    }
    if (gel_param_value_name(d, v)) {
        snprintf(buf, n, "%s", gel_param_value_name(d, v));
        return;
    }
    for (int prec = 1; prec <= 17; prec++) {  /* the shortest text that reads back to v */
        snprintf(buf, n, "%.*g", prec, v);
        if (strtod(buf, NULL) == v)
            break;
    }
}

/* The checkpoint's config against the one given now: IO_EINPUT naming the first difference. */
static io_status same_config(const char *file, const checkpoint *ck, const preset *p,
                             io_error *err)
{
    const char *key = checkpoint_config_diff(&ck->cfg, &p->cfg);
    if (!key)
        return IO_OK;
    size_t count;
    const gel_param_desc *table = gel_param_table(&count), *d = gel_param_find(key);
    char was[40], now[40];
    format_value(&ck->cfg, d, was, sizeof was);
    format_value(&p->cfg, d, now, sizeof now);
    const char *origin = p->origin[d - table];
    return io_fail(err, IO_EINPUT, "--resume %s: the checkpoint was made with %s = %s, but now %s = %s"
               " (%s)", file, key, was, key, now, origin[0] ? origin : "the default");
}

/* A CSV the checkpoint knows: checks its first csv_bytes against the checkpoint's CRC. */
static io_status check_csv(run_hooks *h, const char *file, const checkpoint *ck, io_error *err)
{
    h->csv_bytes = 0;
    h->csv_crc = 0;
    struct stat sb;
    if (stat(h->csv_path, &sb) != 0 || sb.st_size < ck->csv_bytes || crc_csv_to(h, ck->csv_bytes) ||
        (h->csv_crc & 0xffffffffUL) != (ck->csv_crc & 0xffffffffUL))
        return io_fail(err, IO_EINPUT, "--resume %s: %s does not start with the %ld rows the "
                   "checkpoint was written after (changed, or another file)", file,
                   h->csv_path, ck->csv_rows);
    h->csv_rows = ck->csv_rows;
    return IO_OK;
}

/* Whether a checkpoint filed under row k of the run r may be at time t: row k's time
 * (k * output_dt, or t_end for its last row), or later but before row k + 1 when a signal
 * stopped the solver between two steps of a long row (run_hooks_interrupted). */
static int row_at(const gel_run_opts *r, long k, double t)
{
    const double slack = 1e-9 * r->output_dt;
    double rows = r->t_end / r->output_dt;
    if (k < 0 || (double)k > rows + 2)
        return 0;
    double tk = (double)k * r->output_dt, tol = slack * fmax(1.0, (double)k);
    return (t >= tk - tol && t < fmin(tk + r->output_dt, r->t_end)) ||
           (t == r->t_end && tk >= t - slack && tk - r->output_dt < t);
}

/* Values that no state of the model holds: the solvers' loaders convert some (counters, the
 * iteration count) to integers, where a NaN or a huge value is undefined behaviour. */
static const double SNAPSHOT_MAX_ABS = 1e9;

/* The snapshot by itself, before it is loaded: every value finite and bounded, the row at the
 * checkpoint's time in its own configuration. */
static io_status check_snapshot(const char *file, const checkpoint *ck, io_error *err)
{
    for (size_t i = 0; i < ck->n_snap; i++)
        if (!isfinite(ck->snap[i]) || fabs(ck->snap[i]) > SNAPSHOT_MAX_ABS)
            return io_fail(err, IO_EINPUT, "--resume %s: corrupt checkpoint: snapshot value %zu "
                           "is %g", file, i, ck->snap[i]);
    if (!row_at(&ck->cfg.run, ck->row, ck->t))
        return io_fail(err, IO_EINPUT, "--resume %s: corrupt checkpoint: row %ld is not at its "
                       "time t = %.9g (run.output_dt = %g, run.t_end = %g)", file, ck->row,
                       ck->t, ck->cfg.run.output_dt, ck->cfg.run.t_end);
    if (ck->csv_rows < -1 || ck->csv_bytes < -1 || (ck->csv_rows < 0) != (ck->csv_bytes < 0))
        return io_fail(err, IO_EINPUT, "--resume %s: corrupt checkpoint: csv_rows %ld with "
                       "csv_bytes %lld", file, ck->csv_rows, ck->csv_bytes);
    return IO_OK;
}

/* The loaded state: the time the header says, and a state of the model (sim.h). */
static io_status check_loaded(const char *file, const checkpoint *ck, gel_sim *s, io_error *err)
{
    gel_error gerr;
    if (gel_sim_time(s) != ck->t)
        return io_fail(err, IO_EINPUT, "--resume %s: corrupt checkpoint: its snapshot is at t = "
                       "%.9g, its header says %.9g", file, gel_sim_time(s), ck->t);
    if (gel_sim_check(s, &gerr) != GEL_OK)
        return io_fail(err, IO_EINPUT, "--resume %s: corrupt checkpoint: %s", file, gerr.msg);
    return IO_OK;
}

/* --profiles: a new file, or for a resumed run (s at the checkpoint's time) the old one cut
 * back to that time. */
static io_status open_profiles(run_hooks *h, const run_hooks_opts *o, const gel_sim *s,
                               io_error *err)
{
    io_error perr;
    io_status rc = profiles_open(o->profiles, profiles_layout(gel_sim_config(s)),
                                 o->resume ? gel_sim_time(s) : -1, &h->prof, &perr);
    return rc ? io_fail(err, rc, "--profiles %s: %s", o->profiles, perr.msg) : IO_OK;
}

static io_status resume(run_hooks *h, const run_hooks_opts *o, const preset *p, gel_sim *s,
                        io_error *err)
{
    checkpoint ck;
    io_error cerr;
    const char *file = o->resume;
    io_status st = checkpoint_read(file, &ck, &cerr);
    if (st != IO_OK)
        return io_fail(err, st, "--resume %s: %s", file, cerr.msg);
    io_status rc = same_config(file, &ck, p, err);
    if (!rc && ck.n_snap != gel_sim_snapshot_size(s))
        /* the configuration matched and the checksum held: another build's state layout */
        rc = io_fail(err, IO_EINPUT, "--resume %s: corrupt checkpoint: a snapshot of %zu "
                     "values where this gelview's solver has %zu for the same configuration "
                     "(written by another version of gelview?)", file, ck.n_snap, gel_sim_snapshot_size(s));
    if (!rc)
        rc = check_snapshot(file, &ck, err);
    if (!rc && ck.t > p->cfg.run.t_end)
        rc = io_fail(err, IO_EINPUT, "--resume %s: the checkpoint is at t = %.9g, after the end of "
                 "the run (run.t_end = %.9g)", file, ck.t, p->cfg.run.t_end);
    h->csv_path = o->csv && strcmp(o->csv, "-") != 0 ? o->csv : NULL;
    int exists = h->csv_path && access(h->csv_path, F_OK) == 0;
    int append = exists && ck.csv_bytes >= 0 && is_regular(h->csv_path);
    if (!rc && append)
        rc = check_csv(h, file, &ck, err);
    else if (!rc && exists && ck.csv_bytes < 0 && is_regular(h->csv_path))
        rc = io_fail(err, IO_EINPUT, "--resume %s: the checkpoint was written without a CSV file, and "
                 "%s exists: name a new file (or remove it)", file, h->csv_path);
    if (!rc) {
        gel_sim_snapshot_load(s, ck.snap);
        h->first_row = ck.row;
        h->resumed = 1;
        rc = check_loaded(file, &ck, s, err);
    }
    checkpoint_free(&ck);
    if (!rc && o->profiles)  /* its header checked before the CSV is touched */
        rc = open_profiles(h, o, s, err);
    if (rc || !append)
        return rc;
    /* Everything checked: now the CSV may be cut back to the checkpoint's rows. */
    if (truncate(h->csv_path, (off_t)h->csv_bytes) != 0 ||
        !(h->resumed_csv = fopen(h->csv_path, "a")))
        return io_fail(err, IO_EFAIL, "cannot reopen %s: %s", h->csv_path, strerror(errno));
    return IO_OK;
}

/* ---- the hooks ---- */

io_status run_hooks_open(const run_hooks_opts *o, const preset *p, gel_sim *s,
                         run_hooks **out, io_error *err)
{
    *out = NULL;
    run_hooks *h = calloc(1, sizeof *h);
    if (!h)
        return io_fail(err, IO_EFAIL, "out of memory");
    io_status rc = IO_OK;
    h->ck_lock = -1;
    h->ck_path = o->checkpoint ? o->checkpoint : o->resume;
    if (!parse_every(o->vtk_every, run_hooks_vtk_every(NULL, &p->cfg), &h->vtk_every))
        rc = io_fail(err, IO_EINPUT, "--vtk-every %s: want a whole number of output rows >= 1",
                 o->vtk_every);
    else if (!parse_every(o->checkpoint_every, DEFAULT_CHECKPOINT_EVERY, &h->ck_every))
        rc = io_fail(err, IO_EINPUT, "--checkpoint-every %s: want a whole number of output rows >= 1",
                 o->checkpoint_every);
    else if (o->vtk_every && !o->vtk_dir)
        rc = io_fail(err, IO_EINPUT, "--vtk-every needs --vtk DIR");
    else if (o->checkpoint_every && !h->ck_path)
        rc = io_fail(err, IO_EINPUT, "--checkpoint-every needs --checkpoint FILE");
    if (!rc && h->ck_path) {
        h->n_snap = gel_sim_snapshot_size(s);
        if (!(h->snap = malloc(sizeof(double) * (h->n_snap ? h->n_snap : 1))))
            rc = io_fail(err, IO_EFAIL, "out of memory");
    }
    if (!rc && o->resume)
        rc = resume(h, o, p, s, err);
    else if (!rc)
        h->csv_path = o->csv && strcmp(o->csv, "-") != 0 ? o->csv : NULL;
    io_error verr;
    if (!rc && o->profiles && !o->resume)
        rc = open_profiles(h, o, s, err);
    if (!rc && o->vtk_dir &&
        (rc = vtk_series_open(o->vtk_dir, o->resume ? gel_sim_time(s) : -1, &h->vtk, &verr)))
        io_fail(err, rc, "--vtk %s: %s", o->vtk_dir, verr.msg);
    if (!rc && h->vtk && o->provenance)
        vtk_series_set_provenance(h->vtk, o->provenance);
    if (!rc && h->ck_path) {
        struct sigaction sa;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_signal;
        sa.sa_flags = SA_RESTART;
        sigemptyset(&sa.sa_mask);
        stop_signal = 0;
        sigaction(SIGINT, &sa, &h->old_int);
        sigaction(SIGTERM, &sa, &h->old_term);
        h->signals_installed = 1;
    }
    if (rc) {
        if (h->resumed_csv)
            fclose(h->resumed_csv);
        h->resumed_csv = NULL;
        run_hooks_close(&h);
        return rc;
    }
    *out = h;
    return IO_OK;
}

long run_hooks_first_row(const run_hooks *h) { return h ? h->first_row : 0; }

int run_hooks_resumed(const run_hooks *h) { return h && h->resumed; }

FILE *run_hooks_csv(run_hooks *h) { return h ? h->resumed_csv : NULL; }

static io_status write_checkpoint(run_hooks *h, gel_sim *s, long k, csv_out *csv, io_error *err)
{
    checkpoint ck = { .row = k, .t = gel_sim_time(s), .csv_rows = -1, .csv_bytes = -1,
                      .cfg = *gel_sim_config(s), .n_snap = h->n_snap, .snap = h->snap };
    if (csv && h->csv_path && is_regular(h->csv_path)) {
        io_status st = csv_out_flush(csv, err);  /* the rows the checkpoint counts, on disk */
        long long end = csv_out_end(csv);
        if (st)
            return st;
        if (end < 0 || crc_csv_to(h, end))
            return io_fail(err, IO_EFAIL, "cannot read back %s for the checkpoint: %s", h->csv_path,
                       strerror(errno));
        ck.csv_rows = h->csv_rows;
        ck.csv_bytes = h->csv_bytes;
        ck.csv_crc = h->csv_crc;
    }
    gel_sim_snapshot_save(s, h->snap);
    io_error cerr;
    if (checkpoint_write_locked(h->ck_path, &ck, &h->ck_lock, &cerr) != IO_OK)
        return io_fail(err, IO_EFAIL, "checkpoint: %s", cerr.msg);
    return IO_OK;
}

/* The status and message of a stop by signal sig, with the checkpoint of row k written. */
static io_status stopped(const run_hooks *h, const gel_sim *s, long k, int sig, io_error *err)
{
    return io_fail(err, sig == SIGINT ? IO_ESIGINT : IO_ESIGTERM, "stopped by %s at t = %.9g: "
                   "checkpoint %s written (row %ld); --resume %s continues",
                   sig == SIGINT ? "SIGINT" : "SIGTERM", gel_sim_time(s), h->ck_path, k,
                   h->ck_path);
}

/* ---- the sinks (out_sink.h): profiles and VTK files from the stop's fields, then the
 * checkpoint, after the CSV's row ---- */

static io_status profiles_sink_write(void *self, const out_snapshot *snap, io_error *err)
{
    run_hooks *h = self;
    io_error werr;
    io_status st = profiles_write(h->prof, snap->fields, &werr);
    return st ? io_fail(err, st, "--profiles: %s", werr.msg) : IO_OK;
}

static const out_sink_ops PROFILES_SINK = { .name = "--profiles", .next = out_sink_every_row,
                                            .needs_fields = out_sink_fields_always,
                                            .write = profiles_sink_write };

/* Every vtk_every rows, and the last. */
static double vtk_sink_next(void *self, const out_clock *c)
{
    const run_hooks *h = self;
    return c->row % h->vtk_every == 0 || c->row == c->last_row ? c->t_row : INFINITY;
}

static io_status vtk_sink_write(void *self, const out_snapshot *snap, io_error *err)
{
    run_hooks *h = self;
    io_error werr;
    io_status st = vtk_series_write(h->vtk, snap->fields, &werr);
    return st ? io_fail(err, st, "--vtk: %s", werr.msg) : IO_OK;
}

static const out_sink_ops VTK_SINK = { .name = "--vtk", .next = vtk_sink_next,
                                       .needs_fields = out_sink_fields_always,
                                       .write = vtk_sink_write };

/* After every row: the rows the CSV holds, a checkpoint every ck_every rows, at the last and
 * after a signal (then the stop). */
static io_status checkpoint_sink_write(void *self, const out_snapshot *snap, io_error *err)
{
    run_hooks *h = self;
    long k = snap->at.row;
    gel_sim *s = snap->sim;
    if (h->csv)
        h->csv_rows++;
    int sig = stop_signal;
    if (!(k % h->ck_every == 0 || snap->at.last || sig))
        return IO_OK;
    io_status rc = write_checkpoint(h, s, k, h->csv, err);
    if (rc || !sig)
        return rc;
    return stopped(h, s, k, sig, err);
}

static const out_sink_ops CHECKPOINT_SINK = { .name = "--checkpoint", .next = out_sink_every_row,
                                              .write = checkpoint_sink_write };

io_status run_hooks_add_sinks(run_hooks *h, out_sinks *set, csv_out *csv, io_error *err)
{
    io_status st = IO_OK;
    if (!h)
        return IO_OK;
    h->csv = csv;
    if (h->prof)
        st = out_sinks_add(set, &PROFILES_SINK, h, err);
    if (!st && h->vtk)
        st = out_sinks_add(set, &VTK_SINK, h, err);
    if (!st && h->ck_path)
        st = out_sinks_add(set, &CHECKPOINT_SINK, h, err);
    return st;
}

const volatile sig_atomic_t *run_hooks_stop_flag(const run_hooks *h)
{
    return h && h->signals_installed ? &stop_signal : NULL;
}

io_status run_hooks_interrupted(run_hooks *h, gel_sim *s, long k, csv_out *csv, io_error *err)
{
    io_status rc = write_checkpoint(h, s, k, csv, err);
    return rc ? rc : stopped(h, s, k, stop_signal, err);
}

void run_hooks_close(run_hooks **ph)
{
    run_hooks *h = *ph;
    if (!h)
        return;
    if (h->signals_installed) {
        sigaction(SIGINT, &h->old_int, NULL);
        sigaction(SIGTERM, &h->old_term, NULL);
    }
    vtk_series_free(&h->vtk);
    if (h->ck_lock >= 0)
        close(h->ck_lock);
    io_error ignored; /* every output was written whole with write(2): nothing is buffered */
    profiles_close(&h->prof, &ignored);
    free(h->snap);
    free(h);
    *ph = NULL;
}

io_status run_sim_create(const preset *p, const char *prefix, gel_sim **s, io_error *err)
{
    gel_error gerr;
    if (gel_sim_create(&p->cfg, s, &gerr) == GEL_OK)
        return IO_OK;
    if (gerr.code == GEL_EINVAL) {
        preset_blame(p, NULL, gerr.msg, err);
        return IO_EINPUT;
    }
    return io_fail(err, IO_EFAIL, "%srun failed at t = 0: %s", prefix,
                   gerr.msg[0] ? gerr.msg : gel_status_name(gerr.code));
}
