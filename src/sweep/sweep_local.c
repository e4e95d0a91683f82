/* The in-process engine: one solver per thread on the runner's threads (run_pool.h, shared
 * with fit and optimize), the threads sharing only the queue of points and the CSV behind
 * one mutex. Rows go to the file only, so that memory stays flat
 * however many points run; a finished sweep's CSV is read back once to sort it. */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "gel_clock.h"
#include "run_pool.h"
#include "sweep_internal.h"
#include "sweep_point.h"

typedef struct {
    const sweep_opts *o;
    const sweep_plan *pl;
    long n_have;           /* points with a row in the CSV */
    const volatile sig_atomic_t *stop;
    long *todo, n_todo;
    pthread_mutex_t mu;
    int fd;                /* the CSV, appended */
    long done, failed;     /* this run's */
    double run_seconds;    /* wall time inside the runs, summed over threads */
    double t0, last_shown;
    io_status st;          /* the first write failure */
    io_error err;
} engine;

static double cpu_seconds(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec +
           (double)ru.ru_stime.tv_sec + 1e-6 * (double)ru.ru_stime.tv_usec;
}

/* "points done, failures, ETA": redrawn on a terminal twice a second, else every 10 s. */
static void progress(engine *e, int last)
{
    int tty = isatty(STDERR_FILENO);
    double t = gel_clock();
    if (e->o->quiet || (!last && t - e->last_shown < (tty ? 0.5 : 10.0)))
        return;
    e->last_shown = t;
    long total = e->pl->n_points, have = e->n_have;
    double eta = e->done > 0 ? (t - e->t0) / (double)e->done * (double)(e->n_todo - e->done) : NAN;
    fprintf(stderr, "%ssweep: %ld of %ld points, %ld failed, %.1f s", tty ? "\r" : "", have,
            total, e->failed, t - e->t0);
    if (!last && isfinite(eta))
        fprintf(stderr, ", ETA %.0f s   ", eta);
    fputs(tty && !last ? "" : "\n", stderr);
}

/* Called with the mutex held. */
static void record(engine *e, const char *row, int failed)
{
    if (e->st == IO_OK)
        e->st = sweep_append_whole(e->fd, row, e->o->csv, &e->err);
    e->n_have += e->st == IO_OK;
    e->done++;
    e->failed += failed;
    progress(e, 0);
}

/* The queue's stop: a signal or a failed write. */
static int stopped(void *ctx)
{
    engine *e = ctx;
    pthread_mutex_lock(&e->mu);
    int stop = *e->stop || e->st != IO_OK;
    pthread_mutex_unlock(&e->mu);
    return stop;
}

/* Point todo[k]: run, then its row to the file. */
static int run_point(void *ctx, long k)
{
    engine *e = ctx;
    long i = e->todo[k];
    double v[SWEEP_MAX_AXES], t = gel_clock();
    sweep_outcome out;
    char row[SWEEP_ROW_MAX];
    sweep_point_values(e->pl, i, v);
    if (sweep_run_point(e->pl, v, e->stop, &out) != IO_OK)
        return 1;  /* stopped: the point has no row and runs again on resume */
    sweep_row_format(e->pl, v, &out, row, sizeof row);
    pthread_mutex_lock(&e->mu);
    e->run_seconds += gel_clock() - t;
    record(e, row, out.failed);
    pthread_mutex_unlock(&e->mu);
    return 0;
}

/* The CSV opened for appending, its header written if it is new or empty. */
static io_status open_csv(engine *e, io_error *err)
{
    e->fd = open(e->o->csv, O_WRONLY | O_APPEND | O_CREAT, 0666);
    struct stat sb;
    if (e->fd < 0 || fstat(e->fd, &sb) != 0)
        return io_fail(err, IO_EFAIL, "gelview: sweep: cannot open %s: %s", e->o->csv,
                       strerror(errno));
    char header[SWEEP_ROW_MAX];
    sweep_row_header(e->pl, header, sizeof header);
    return sb.st_size > 0 ? IO_OK
                          : sweep_append_whole(e->fd, header, e->o->csv, err);
}

/* Per run: its wall time (inflated when other work shares the cores) and the process's CPU
 * time per run; and how busy the threads were (the runs' summed wall time over threads x
 * wall: the queue's overhead, not the speed-up, which src/bench/sweep_bench.sh measures). */
static void report(const engine *e, int threads, double wall, double cpu)
{
    if (e->o->quiet || e->done == 0)
        return;
    double runs = (double)e->done;
    fprintf(stderr, "sweep: %ld runs in %.2f s wall, %.2f s CPU on %d threads: %.2f ms wall and "
            "%.2f ms CPU per run, threads busy %.0f%%\n", e->done, wall, cpu, threads,
            1e3 * e->run_seconds / runs, 1e3 * cpu / runs, 100 * e->run_seconds / (wall * threads));
}

/* The CSV in point order: read back and rewritten through a temporary file. */
static io_status sort_csv(const engine *e, io_error *err)
{
    sweep_rows rows;
    io_status st = sweep_rows_init(&rows, e->pl, err);
    if (st == IO_OK)
        st = sweep_rows_read(&rows, e->pl, e->o->csv, 0, err);
    if (st == IO_OK)
        st = sweep_rows_write(&rows, e->pl, e->o->csv, err);
    sweep_rows_free(&rows);
    return st;
}

static io_status finish(engine *e, io_error *err)
{
    io_status st = e->st;
    if (st != IO_OK)
        *err = e->err;
    else if (fsync(e->fd) != 0)
        st = io_fail(err, IO_EFAIL, "gelview: sweep: cannot sync %s: %s", e->o->csv,
                     strerror(errno));
    close(e->fd);
    if (st == IO_OK && *e->stop)
        return sweep_signal_status(err);
    return st == IO_OK && e->n_have == e->pl->n_points ? sort_csv(e, err) : st;
}

/* The points without a row in the CSV (whose torn last row, if any, is cut off). */
/* Whether the CSV holds more than its header: rows (whole or torn) to reuse or cut. */
static int has_rows(const engine *e)
{
    char header[SWEEP_ROW_MAX];
    struct stat sb;
    sweep_row_header(e->pl, header, sizeof header);
    return stat(e->o->csv, &sb) == 0 && sb.st_size > (off_t)strlen(header);
}

static io_status find_todo(engine *e, io_error *err)
{
    sweep_rows rows;
    io_status st = sweep_rows_init(&rows, e->pl, err);
    if (st == IO_OK && has_rows(e))  /* of this configuration only, before a torn row is cut */
        st = sweep_check_meta(e->o, e->pl, err);
    if (st == IO_OK)
        st = sweep_rows_read(&rows, e->pl, e->o->csv, 1, err);
    if (st == IO_OK && !(e->todo = malloc((size_t)e->pl->n_points * sizeof *e->todo)))
        st = io_fail(err, IO_EFAIL, "gelview: sweep: out of memory");
    for (long i = 0; st == IO_OK && i < e->pl->n_points; i++)
        if (!rows.row[i])
            e->todo[e->n_todo++] = i;
    e->n_have = rows.n_done;
    sweep_rows_free(&rows);
    return st;
}

io_status sweep_local(const sweep_opts *o, const sweep_plan *pl, io_error *err)
{
    engine e = { .o = o, .pl = pl, .fd = -1 };
    io_status st = find_todo(&e, err);
    if (st == IO_OK)  /* after find_todo: another sweep's CSV keeps its record */
        st = sweep_write_meta(o, pl, err);
    if (st == IO_OK)
        st = open_csv(&e, err);
    if (st == IO_OK) {
        int threads = run_pool_threads(e.n_todo, o->threads);
        run_pool_jobs jobs = { .ctx = &e, .run = run_point, .stop = stopped };
        pthread_mutex_init(&e.mu, NULL);
        e.stop = sweep_signals_install();
        e.t0 = gel_clock();
        double cpu0 = cpu_seconds();
        run_pool(&jobs, e.n_todo, threads);
        progress(&e, 1);
        report(&e, threads, gel_clock() - e.t0, cpu_seconds() - cpu0);
        st = finish(&e, err);
        sweep_signals_restore();
        pthread_mutex_destroy(&e.mu);
    }
    free(e.todo);
    return st;
}
