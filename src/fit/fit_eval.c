#include "fit_eval.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gel_clock.h"
#include "run_hooks.h"
#include "run_model.h"
#include "run_pool.h"
#include "sim.h"

static void fail(fit_job *j, const char *msg)
{
    j->failed = 1;
    snprintf(j->reason, sizeof j->reason, "%.*s", (int)sizeof j->reason - 1, msg);
}

static void record_step(void *ctx, double t0, double t1)
{
    fit_job *j = ctx;
    if (t1 <= t0 || j->failed)
        return;
    if (j->n_steps == j->cap_steps) {
        size_t cap = j->cap_steps ? 2 * j->cap_steps : 256;
        double *p = realloc(j->steps, cap * sizeof *p);
        if (!p) {
            fail(j, "out of memory");
            return;
        }
        j->steps = p;
        j->cap_steps = cap;
    }
    j->steps[j->n_steps++] = t1;
}

static int advance(gel_sim *s, double t, fit_job *j)
{
    gel_error gerr;
    if (gel_sim_advance(s, t, &gerr) == GEL_OK)
        return 1;
    char msg[IO_MSG_MAX];
    snprintf(msg, sizeof msg, "run failed at t = %.9g: %.600s",
             isnan(gerr.t) ? gel_sim_time(s) : gerr.t,
             gerr.msg[0] ? gerr.msg : gel_status_name(gerr.code));
    fail(j, msg);
    return 0;
}

/* Samples at the data's times, then on to run.t_end when the derived quantities are read. */
static void run(const fit_problem *p, gel_sim *s, gel_derived *d, fit_job *j)
{
    const fit_data *data = p->data;
    long n = data ? data->n : 0;
    for (int k = 0; k < FIT_SERIES && data; k++)
        free(j->sample[k]);
    for (int k = 0; k < FIT_SERIES && data; k++)
        if (!(j->sample[k] = calloc((size_t)n + 1, sizeof(double))))
            return fail(j, "out of memory");
    for (long i = 0; i < n; i++) {
        gel_outputs o;
        if (!advance(s, data->t[i], j))
            return;
        gel_sim_outputs(s, &o);
        j->sample[FIT_H][i] = o.h;
        j->sample[FIT_BOUND_CU][i] = o.bound_cu;
    }
    if (d && advance(s, gel_sim_config(s)->run.t_end, j))
        gel_derived_result(d, &j->r);
}

void fit_eval(const fit_problem *p, fit_job *j)
{
    double t0 = gel_clock();
    preset *pr = malloc(sizeof *pr);
    gel_sim *s = NULL;
    gel_derived *d = NULL;
    io_error err;
    gel_error gerr;
    char model[GEL_MODEL_TEXT_MAX + 64];
    gel_shown shown = { p->derived ? "the objective and constraints" : "the fitted data",
                        p->shows };
    gel_model_choice choice;
    j->failed = 0;
    j->n_steps = 0;
    if (!pr)
        fail(j, "out of memory");
    else if (fit_spec_preset(p->spec, j->x, pr, &err) != IO_OK)
        fail(j, err.msg);
    else if (run_choose_model(pr, &shown, 1, &choice, model, sizeof model),
             run_sim_create(pr, "", &s, &err) != IO_OK)
        fail(j, err.msg);
    else if (p->derived && (gel_derived_create(&pr->cfg, &d, &gerr) != GEL_OK ||
                            gel_sim_track(s, d, &gerr) != GEL_OK))
        fail(j, gerr.msg);
    else {
        if (j->record)
            gel_sim_on_step(s, record_step, j);
        if (j->replay)
            gel_sim_set_step_times(s, j->replay, j->n_replay);
        run(p, s, d, j);
    }
    gel_derived_free(&d);
    gel_sim_free(&s);
    free(pr);
    j->seconds = gel_clock() - t0;
}

void fit_job_free(fit_job *j)
{
    for (int k = 0; k < FIT_SERIES; k++) {
        free(j->sample[k]);
        j->sample[k] = NULL;
    }
    free(j->steps);
    j->steps = NULL;
    j->n_steps = j->cap_steps = 0;
}

/* ---- batches on the runner's threads */

typedef struct {
    const fit_problem *p;
    fit_job *jobs;
} batch;

static int run_job(void *ctx, long i)
{
    batch *b = ctx;
    fit_eval(b->p, &b->jobs[i]);
    return 0;
}

void fit_eval_batch(const fit_problem *p, fit_job *jobs, int n, int threads)
{
    batch b = { p, jobs };
    run_pool_jobs rj = { .ctx = &b, .run = run_job };
    run_pool(&rj, n, threads);
}
