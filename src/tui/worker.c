#include "gel_clock.h"
#include "worker.h"

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "model_choice.h"
#include "out_run.h"
#include "params.h"

/* Behind its pacing schedule by more than this (a slow step, a restart), the thread starts
 * the schedule afresh instead of rushing to catch up. */
static const double MAX_LAG = 0.25;  /* wall seconds */
/* The film (gel_sim_fields synthesises every field on the grid) costs a good part of a 2D
 * output step (docs/benchmarks.md "Measurements behind the code"), so while the run goes on
 * it is taken only once this
 * many times its cost has passed since the last one; when the run stops (a pause, a step,
 * the end) the film catches up with the state shown. The panel redraws no faster anyway. */
static const double FILM_BUDGET = 9;  /* at most a tenth of the solver thread's time */

struct tui_worker {
    pthread_mutex_t mu;
    pthread_cond_t wake;    /* a request arrived, or the pacing deadline moved */
    pthread_t thread;
    gel_sim *sim;           /* only the solver thread touches it once the thread runs */
    tui_render_fn render;
    void *render_ctx;
    int utf8;
    /* requests, written by the panel under mu */
    int quit, paused, steps_wanted;
    double rate;
    int reconf_wanted, restart_wanted, render_wanted;
    gel_config reconf_cfg, restart_cfg;
    char render_path[TUI_PATH_MAX];
    tui_record *rec;        /* --csv (NULL: none, or stopped after a failed write) */
    out_sinks sinks;        /* rec's files as sinks of the run loop (none once stopped) */
    out_run run;            /* the one run loop (out_run.h), stepped at the panel's pace */
    gel_config first_cfg;   /* the first run's (the preset's), which restarts are told from */
    tui_film scratch;       /* the fields being taken, outside the lock */
    double film_for;        /* view.out.t of the last film taken or tried (NaN: none yet) */
    double film_wall, film_cost;  /* when the last film was taken, and its wall time */
    /* pacing, under mu: simulated time anchor_t was current at wall time anchor_wall */
    double anchor_wall, anchor_t;
    /* published under mu */
    tui_view view;
    tui_samples queue;
    tui_film film;          /* the fields at view.out.t (view.film_seq counts them) */
};

static const char *tau(const tui_worker *w) { return w->utf8 ? "τ" : "tau"; }

static void note(tui_worker *w, tui_note_level level, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static void note(tui_worker *w, tui_note_level level, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(w->view.note.text, sizeof w->view.note.text, fmt, ap);
    va_end(ap);
    w->view.note.level = level;
    w->view.note.seq++;
}

static void restart_pacing(tui_worker *w)
{
    w->anchor_wall = gel_clock();
    w->anchor_t = w->view.out.t;
}

/* Takes the fields for the view into the scratch film; outside mu (it reads only the
 * simulation and fields only this thread writes). Returns 0, or -1 with a note pending. */
static int take_film(tui_worker *w, gel_error *err)
{
    double start = gel_clock();
    int rc = tui_film_take(&w->scratch, w->sim, err) == GEL_OK ? 0 : -1;
    w->film_wall = gel_clock();
    w->film_cost = w->film_wall - start;
    gel_outputs out;  /* the output time the view gets for this state */
    gel_sim_outputs(w->sim, &out);
    w->film_for = out.t;
    return rc;
}

static int film_due(const tui_worker *w)
{
    return gel_clock() - w->film_wall >= FILM_BUDGET * w->film_cost;
}

/* The run has stopped (paused, done) on a state the film does not show yet. */
static int film_stale(const tui_worker *w)
{
    return w->view.state != TUI_FAILED && w->film_for != w->view.out.t;
}

/* The film just taken becomes the view's; under mu. */
static void swap_film(tui_worker *w, int took, const gel_error *err)
{
    if (!took) {
        note(w, TUI_NOTE_WARN, "the film view is not updated: %s", err->msg);
        return;
    }
    tui_film tmp = w->film;
    w->film = w->scratch;
    w->scratch = tmp;
    w->view.film_seq++;
}

/* What --csv gets besides its rows (record.h); a failed write stops the CSV with a note, and
 * the run goes on. Under mu. */
typedef enum { RECORD_COMMENT, RECORD_RESTART } record_what;

static void record_stopped(tui_worker *w, const char *msg)
{
    note(w, TUI_NOTE_ERROR, "--csv stopped: %.*s", TUI_NOTE_MAX - 64, msg);
    w->rec = NULL;
    w->sinks.n = 0;
}

static void record(tui_worker *w, record_what what, const char *comment)
{
    char msg[TUI_NOTE_MAX - 64];
    if (!w->rec)
        return;
    int rc = what == RECORD_COMMENT ? tui_record_comment(w->rec, comment, msg, sizeof msg)
                                    : tui_record_restart(w->rec, &w->first_cfg,
                                                         gel_sim_config(w->sim), msg, sizeof msg);
    if (rc)
        record_stopped(w, msg);
}

/* A stop of the run loop at the current time (row 0 of a run: nothing to advance): the
 * record's row. Under mu. */
static void record_first_row(tui_worker *w)
{
    out_run_init(&w->run, w->sim, &w->sinks, 0);
    if (out_run_step(&w->run) == OUT_RUN_SINK)
        record_stopped(w, w->run.err.msg);
}

/* Copies the simulation's state into the view and queues a sample; under mu. */
static void publish(tui_worker *w)
{
    gel_sim_outputs(w->sim, &w->view.out);
    w->view.stats = *gel_sim_stats(w->sim);
    w->view.cfg = *gel_sim_config(w->sim);
    w->view.dimension = gel_sim_dimension(w->sim);
    tui_sample x = { w->view.out.t, w->view.out.h, w->view.out.bound_cu, 0 };  /* push sets columns */
    if (tui_samples_push(&w->queue, &x, w->film.t == x.t ? &w->film : NULL))
        note(w, TUI_NOTE_WARN, "out of memory: the plots miss a sample at t = %g", x.t);
}

static int can_step(const tui_worker *w)
{
    tui_run_state s = w->view.state;
    return s != TUI_DONE && s != TUI_FAILED && (!w->paused || w->steps_wanted > 0);
}

static void set_state(tui_worker *w)
{
    if (w->view.state != TUI_DONE && w->view.state != TUI_FAILED)
        w->view.state = w->paused ? TUI_PAUSED : TUI_RUNNING;
}

/* Sleeps until the wall time `until` (0: until a request); under mu. */
static void wait_until(tui_worker *w, double until)
{
    if (until <= 0) {
        pthread_cond_wait(&w->wake, &w->mu);
        return;
    }
    struct timespec ts;
    ts.tv_sec = (time_t)until;
    ts.tv_nsec = (long)((until - (double)ts.tv_sec) * 1e9);
    if (ts.tv_nsec >= 1000000000L) {
        ts.tv_sec++;
        ts.tv_nsec -= 1000000000L;
    }
    pthread_cond_timedwait(&w->wake, &w->mu, &ts);
}

/* The wall time at which simulated time t is due, or 0 if it is due now. */
static double due_time(tui_worker *w, double t)
{
    if (w->rate <= 0 || w->steps_wanted > 0)
        return 0;
    double now = gel_clock(), due = w->anchor_wall + (t - w->anchor_t) / w->rate;
    if (now - due > MAX_LAG)
        restart_pacing(w);
    return due > now ? due : 0;
}

/* The view keeps the last good output, as the headless CSV keeps its rows: a failed state
 * (NaN, a collapsed gel) is named on the message line, never shown as a value. Under mu. */
static void failed_step(tui_worker *w, const gel_error *err)
{
    w->view.stats = *gel_sim_stats(w->sim);
    w->view.state = TUI_FAILED;
    note(w, TUI_NOTE_ERROR, "run failed at t = %.6g %s: %s (r restarts)",
         isnan(err->t) ? w->view.out.t : err->t, tau(w),
         err->msg[0] ? err->msg : gel_status_name(err->code));
}

/* One stop of the run loop (out_run.h: a row and the record's snapshots), or a wait until
 * it is due; under mu, released while computing. */
static void do_step(tui_worker *w)
{
    out_stop next;
    if (!out_run_next(&w->run, &next)) {
        w->view.state = TUI_DONE;
        w->steps_wanted = 0;
        note(w, TUI_NOTE_OK, "reached the end of the run, t = %g %s (r restarts)",
             w->view.out.t, tau(w));
        return;
    }
    double due = due_time(w, next.t);
    if (due > 0) {
        wait_until(w, due);
        return;
    }
    if (w->steps_wanted > 0)
        w->steps_wanted--;
    w->view.busy = 1;
    int want = film_due(w);
    pthread_mutex_unlock(&w->mu);
    gel_error ferr;
    out_run_result res = out_run_step(&w->run);
    want = want && res != OUT_RUN_SOLVER;
    int took = want && take_film(w, &ferr) == 0;
    pthread_mutex_lock(&w->mu);
    w->view.busy = 0;
    if (res == OUT_RUN_SOLVER) {
        failed_step(w, &w->run.gerr);
        return;
    }
    if (want)
        swap_film(w, took, &ferr);
    publish(w);
    if (res == OUT_RUN_SINK)
        record_stopped(w, w->run.err.msg);
}

/* Only the live parameters of the request are taken, over the simulation's own values:
 * a request made before a restart still applies after it. */
static void do_restart(tui_worker *w);

static void do_reconfigure(tui_worker *w)
{
    gel_config cfg = *gel_sim_config(w->sim), old = cfg;
    char what[200];
    const char *key = NULL;
    tui_params_take_live(&cfg, &w->reconf_cfg);
    gel_model_resolve(&cfg, NULL, 0, NULL);  /* auto: the panel shows every kind of output */
    w->reconf_wanted = 0;
    if (!gel_config_restart_equal(&old, &cfg, &key)) {  /* the change needs another model */
        note(w, TUI_NOTE_WARN, "%s: the change needs another model (%s): restarting from t = 0",
             key, gel_model_name(&cfg));
        w->restart_cfg = cfg;
        do_restart(w);
        return;
    }
    if (tui_params_diff(&old, &cfg, w->utf8, what, sizeof what) == 0)
        return;
    pthread_mutex_unlock(&w->mu);
    gel_error err;
    gel_status st = gel_sim_reconfigure(w->sim, &cfg, &err);
    pthread_mutex_lock(&w->mu);
    publish(w);
    restart_pacing(w);
    if (st != GEL_OK) {
        w->view.refusals++;
        note(w, TUI_NOTE_ERROR, "%s not applied: %s", what, err.msg);
        return;
    }
    out_run_resync(&w->run);  /* output_dt may have changed */
    if (w->view.state == TUI_FAILED)  /* the last good state is kept: it may go on from it */
        w->view.state = TUI_PAUSED;
    set_state(w);
    char line[TUI_NOTE_MAX];
    tui_params_diff(&old, &cfg, 0, line, sizeof line);  /* ASCII units in the file */
    snprintf(line + strlen(line), sizeof line - strlen(line), " applied live");
    char comment[TUI_NOTE_MAX + 32];
    snprintf(comment, sizeof comment, "t = %.9g: %s", w->view.out.t, line);
    record(w, RECORD_COMMENT, comment);
    note(w, TUI_NOTE_OK, "%s applied from t = %.4g %s", what, w->view.out.t, tau(w));
}

static void do_restart(tui_worker *w)
{
    gel_config cfg = w->restart_cfg, old = *gel_sim_config(w->sim);
    gel_model_resolve(&cfg, NULL, 0, NULL);  /* as the first run: for everything shown */
    w->restart_wanted = 0;
    w->view.busy = 1;
    pthread_mutex_unlock(&w->mu);
    gel_sim *fresh = NULL;
    gel_error err, ferr;
    gel_status st = gel_sim_create(&cfg, &fresh, &err);
    int took = 0;
    if (st == GEL_OK) {
        gel_sim_free(&w->sim);
        w->sim = fresh;
        took = take_film(w, &ferr) == 0;
    }
    pthread_mutex_lock(&w->mu);
    w->view.busy = 0;
    if (st != GEL_OK) {
        note(w, TUI_NOTE_ERROR, "restart refused: %s", err.msg);
        return;
    }
    w->view.generation++;
    tui_samples_clear(&w->queue);
    w->view.state = TUI_PAUSED;
    set_state(w);
    swap_film(w, took, &ferr);
    publish(w);
    restart_pacing(w);
    record(w, RECORD_RESTART, NULL);
    record_first_row(w);
    char what[200];
    if (tui_params_diff(&old, &cfg, w->utf8, what, sizeof what) > 0)
        note(w, TUI_NOTE_OK, "restarted from t = 0 with %s", what);
    else
        note(w, TUI_NOTE_OK, "restarted from t = 0");
}

/* The film of the state the stopped run shows, with a sample that carries its columns. */
static void do_film(tui_worker *w)
{
    gel_error ferr;
    pthread_mutex_unlock(&w->mu);
    int took = take_film(w, &ferr) == 0;
    pthread_mutex_lock(&w->mu);
    swap_film(w, took, &ferr);
    if (took)
        publish(w);
}

static void do_render(tui_worker *w)
{
    char path[TUI_PATH_MAX], msg[200];
    snprintf(path, sizeof path, "%s", w->render_path);
    w->render_wanted = 0;
    w->view.busy = 1;
    pthread_mutex_unlock(&w->mu);
    msg[0] = '\0';
    int rc = w->render(w->render_ctx, w->sim, path, msg, sizeof msg);
    pthread_mutex_lock(&w->mu);
    w->view.busy = 0;
    if (rc == 0)
        note(w, TUI_NOTE_OK, "frame at t = %.4g %s written to %s", w->view.out.t, tau(w), path);
    else
        note(w, TUI_NOTE_ERROR, "no frame written: %s", msg[0] ? msg : "the renderer failed");
}

/* Requests first, in the order that keeps them meaningful: a restart supersedes live
 * changes; a render shows the state the panel shows; then steps; then the film of a
 * stopped run. */
static void *worker_main(void *arg)
{
    tui_worker *w = arg;
    pthread_mutex_lock(&w->mu);
    while (!w->quit) {
        if (w->restart_wanted)
            do_restart(w);
        else if (w->reconf_wanted)
            do_reconfigure(w);
        else if (w->render_wanted)
            do_render(w);
        else if (can_step(w))
            do_step(w);
        else if (film_stale(w))
            do_film(w);
        else
            wait_until(w, 0);
    }
    pthread_mutex_unlock(&w->mu);
    return NULL;
}

static int init_sync(tui_worker *w)
{
    pthread_condattr_t ca;
    if (pthread_condattr_init(&ca))
        return -1;
    /* Deadlines are computed on the monotonic clock: a wall-clock jump must not stall it. */
    int rc = pthread_condattr_setclock(&ca, CLOCK_MONOTONIC) || pthread_cond_init(&w->wake, &ca);
    pthread_condattr_destroy(&ca);
    if (rc)
        return -1;
    if (pthread_mutex_init(&w->mu, NULL)) {
        pthread_cond_destroy(&w->wake);
        return -1;
    }
    return 0;
}

/* The thread blocks every asynchronous signal, so Ctrl-C and resizes reach the panel's thread. */
static int spawn(tui_worker *w)
{
    sigset_t all, old;
    sigfillset(&all);
    pthread_sigmask(SIG_SETMASK, &all, &old);
    int rc = pthread_create(&w->thread, NULL, worker_main, w);
    pthread_sigmask(SIG_SETMASK, &old, NULL);
    return rc ? -1 : 0;
}

int tui_worker_start(gel_sim *sim, const tui_opts *opts, tui_record *rec, double rate,
                     int paused, int utf8, tui_worker **out)
{
    tui_worker *w = calloc(1, sizeof *w);
    *out = NULL;
    if (!w || init_sync(w)) {
        free(w);
        return -1;
    }
    w->sim = sim;
    w->render = opts->render;
    w->render_ctx = opts->render_ctx;
    w->utf8 = utf8;
    w->rate = rate;
    w->paused = paused;
    w->rec = rec;
    io_error rerr;  /* two sinks in an empty set: it cannot be full */
    tui_record_add_sinks(rec, &w->sinks, &rerr);
    w->film_for = NAN;
    set_state(w);
    gel_error ferr;
    swap_film(w, take_film(w, &ferr) == 0, &ferr);
    publish(w);
    w->first_cfg = *gel_sim_config(sim);
    record_first_row(w);
    restart_pacing(w);
    if (spawn(w)) {
        pthread_mutex_destroy(&w->mu);
        pthread_cond_destroy(&w->wake);
        tui_samples_free(&w->queue);
        tui_film_free(&w->film);
        tui_film_free(&w->scratch);
        free(w);
        return -1;
    }
    *out = w;
    return 0;
}

void tui_worker_free(tui_worker **pw)
{
    tui_worker *w = *pw;
    if (!w)
        return;
    pthread_mutex_lock(&w->mu);
    w->quit = 1;
    pthread_cond_signal(&w->wake);
    pthread_mutex_unlock(&w->mu);
    pthread_join(w->thread, NULL);
    pthread_mutex_destroy(&w->mu);
    pthread_cond_destroy(&w->wake);
    gel_sim_free(&w->sim);
    tui_samples_free(&w->queue);
    tui_film_free(&w->film);
    tui_film_free(&w->scratch);
    free(w);
    *pw = NULL;
}

/* Every request changes fields between begin() and end(), which wakes the thread. */
static void begin(tui_worker *w) { pthread_mutex_lock(&w->mu); }

static void end(tui_worker *w)
{
    set_state(w);
    pthread_cond_signal(&w->wake);
    pthread_mutex_unlock(&w->mu);
}

void tui_worker_set_paused(tui_worker *w, int paused)
{
    begin(w);
    if (w->paused && !paused)
        restart_pacing(w);
    w->paused = paused;
    if (paused)
        w->steps_wanted = 0;
    end(w);
}

void tui_worker_step(tui_worker *w)
{
    begin(w);
    w->paused = 1;
    w->steps_wanted = 1;
    end(w);
}

void tui_worker_set_rate(tui_worker *w, double rate)
{
    begin(w);
    w->rate = rate;
    restart_pacing(w);
    end(w);
}

void tui_worker_reconfigure(tui_worker *w, const gel_config *cfg)
{
    begin(w);
    w->reconf_cfg = *cfg;
    w->reconf_wanted = 1;
    end(w);
}

void tui_worker_restart(tui_worker *w, const gel_config *cfg)
{
    begin(w);
    w->restart_cfg = *cfg;
    w->restart_wanted = 1;
    w->reconf_wanted = 0;  /* cfg includes every live change asked for so far */
    end(w);
}

void tui_worker_render(tui_worker *w, const char *path)
{
    begin(w);
    snprintf(w->render_path, sizeof w->render_path, "%s", path);
    w->render_wanted = 1;
    end(w);
}

void tui_worker_poll(tui_worker *w, tui_view *v, tui_samples *fresh, tui_film *film)
{
    pthread_mutex_lock(&w->mu);
    int stale = v->film_seq != w->view.film_seq && tui_film_copy(film, &w->film);
    *v = w->view;
    if (stale)
        v->film_seq--;  /* out of memory: no film shown; the next poll tries again */
    tui_samples_clear(fresh);
    tui_samples tmp = *fresh;
    *fresh = w->queue;
    w->queue = tmp;
    pthread_mutex_unlock(&w->mu);
}
