/* One evaluation of a fit or an optimization: a full in-process run of the base preset with
 * the free keys at x, sampled at the data's times (h, bound_cu) and, if asked, with the
 * derived quantities of --summary. A run can record its accepted step ends, and replay
 * another run's (ode_set_step_times): a replayed run's samples are smooth in x, which is
 * what difference Jacobians need. Batches run on several threads, one solver each. */
#ifndef FIT_EVAL_H
#define FIT_EVAL_H

#include "derived.h"
#include "fit_data.h"
#include "fit_spec.h"

typedef struct {
    const fit_spec *spec;
    const fit_data *data;   /* the sample times (NULL: none) */
    unsigned shows;         /* the kinds of quantity read (model_choice.h) */
    int derived;            /* 1: the derived quantities too (the run goes to run.t_end) */
} fit_problem;

typedef struct {
    double x[FIT_MAX_FREE];
    const double *replay;   /* step ends to land on (NULL: adaptive) */
    size_t n_replay;
    int record;             /* 1: the step ends into steps (free() them) */
    /* results */
    int failed;
    char reason[IO_MSG_MAX];
    double *sample[FIT_SERIES];  /* at the data's times, allocated here (free: fit_job_free) */
    derived_result r;
    double *steps;
    size_t n_steps, cap_steps;
    double seconds;         /* the run's wall time */
} fit_job;

/* Runs j; a failure (bad values, a failed run) is j->failed with its reason. */
void fit_eval(const fit_problem *p, fit_job *j);
/* Runs jobs[0..n) on up to threads threads (<= 0: every core). */
void fit_eval_batch(const fit_problem *p, fit_job *jobs, int n, int threads);
void fit_job_free(fit_job *j);

#endif
