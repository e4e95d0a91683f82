#include "fit_opt.h"

#include <math.h>
#include <nlopt.h>
#include <string.h>

#include "fit_eval.h"
#include "gel_clock.h"
#include "model_choice.h"
#include "summary.h"

/* An infeasible point's value in the global stage (DIRECT-L has no constraints): above any
 * feasible one, growing with the violation so the search still sees a slope. A failed run
 * is worse still. */
static const double INFEASIBLE = 1e10, FAILED = 1e20;
/* A constraint holds within this fraction of its bound (COBYLA's own tolerance). */
static const double FEASIBLE_TOL = 1e-6;
enum { DEFAULT_EVALUATIONS = 400 };
static const double DEFAULT_SECONDS = 300, GLOBAL_SHARE = 0.7;

typedef struct {
    const fit_spec *s;
    fit_problem p;
    const opt_opts *o;
    opt_result *r;
    const char *stage;
    double t0;
} opt_ctx;

/* The kinds of quantity a summary path shows: they choose the film's model. */
static unsigned kinds_of(const char *path)
{
    if (strncmp(path, "hysteresis.", 11) == 0)
        return GEL_SHOWS_P | GEL_SHOWS_H;
    if (strncmp(path, "film.t_flow", 11) == 0 || strncmp(path, "film.qz", 7) == 0 ||
        strncmp(path, "film.flow", 9) == 0)
        return GEL_SHOWS_FLOW;
    if (strncmp(path, "bound_cu.", 9) == 0)
        return GEL_SHOWS_B;
    return GEL_SHOWS_H;
}

/* The violation of constraint c at value v (> 0: violated), relative to its bound. */
static double violation(const fit_target *c, double v)
{
    double scale = fabs(c->bound) > 0 ? fabs(c->bound) : 1;
    return (c->sense > 0 ? c->bound - v : v - c->bound) / scale;
}

static void history_row(const opt_ctx *c, const double *x, const fit_job *j, double obj,
                        const double *cv, int feasible)
{
    FILE *h = c->r->history;
    if (!h)
        return;
    fprintf(h, "%ld,%s", c->r->evaluations, c->stage);
    for (int k = 0; k < c->s->n_free; k++)
        fprintf(h, ",%.10g", x[k]);
    fprintf(h, isfinite(obj) ? ",%.10g" : ",", obj);
    for (int k = 0; k < c->s->n_constraints; k++)
        fprintf(h, isfinite(cv[k]) ? ",%.10g" : ",", cv[k]);
    fprintf(h, ",%s,", j->failed ? "failed" : feasible ? "feasible" : "infeasible");
    if (j->failed) {
        fputc('"', h);
        for (const char *q = j->reason; *q; q++)
            fprintf(h, *q == '"' ? "\"\"" : "%c", *q);
        fputc('"', h);
    }
    fputc('\n', h);
}

/* One run at x: the objective and constraint values (NaN: failed or not reached). */
static int evaluate(opt_ctx *c, const double *x, double *obj, double *cv)
{
    fit_job j;
    memset(&j, 0, sizeof j);
    memcpy(j.x, x, sizeof(double) * (size_t)c->s->n_free);
    fit_eval(&c->p, &j);
    c->r->evaluations++;
    int ok = !j.failed;
    if (ok && summary_lookup(&j.r, c->s->objective.path, obj) != 1) {
        ok = 0;
        snprintf(j.reason, sizeof j.reason, "%s not reached", c->s->objective.path);
        j.failed = 1;
    }
    int feasible = ok;
    for (int k = 0; k < c->s->n_constraints; k++) {
        if (!ok || summary_lookup(&j.r, c->s->constraint[k].path, &cv[k]) != 1)
            cv[k] = NAN;
        feasible = feasible && isfinite(cv[k]) && violation(&c->s->constraint[k], cv[k]) <= FEASIBLE_TOL;
    }
    if (!ok)
        *obj = NAN;
    c->r->failed += !ok;
    history_row(c, x, &j, *obj, cv, feasible);
    fit_job_free(&j);
    opt_result *r = c->r;
    if (feasible && (!r->found || c->s->objective.sense * (*obj - r->objective) > 0)) {
        r->found = r->feasible = 1;
        memcpy(r->x, x, sizeof(double) * (size_t)c->s->n_free);
        r->objective = *obj;
        memcpy(r->constraint, cv, sizeof(double) * (size_t)c->s->n_constraints);
        if (c->o->progress)
            fprintf(c->o->progress, "optimize: %s, run %ld: %s = %.6g\n", c->stage,
                    r->evaluations, c->s->objective.path, *obj);
    }
    return ok;
}

static double global_f(unsigned n, const double *x, double *grad, void *user)
{
    (void)n;
    (void)grad;
    opt_ctx *c = user;
    double obj, cv[FIT_MAX_CONSTRAINTS];
    if (!evaluate(c, x, &obj, cv))
        return FAILED;
    double v = 0;
    for (int k = 0; k < c->s->n_constraints; k++)
        v += fmax(0, isfinite(cv[k]) ? violation(&c->s->constraint[k], cv[k]) : 1);
    return v > 0 ? INFEASIBLE * (1 + v) : -c->s->objective.sense * obj;
}

/* The local stage: constraints apart, from the same evaluation (COBYLA asks for the
 * objective first, then each constraint at the same x). */
typedef struct {
    opt_ctx *c;
    double x[FIT_MAX_FREE], obj, cv[FIT_MAX_CONSTRAINTS], scale;
    int ok, have;
} local_cache;

static void local_eval(local_cache *lc, const double *x)
{
    int n = lc->c->s->n_free;
    if (lc->have && memcmp(lc->x, x, sizeof(double) * (size_t)n) == 0)
        return;
    memcpy(lc->x, x, sizeof(double) * (size_t)n);
    lc->ok = evaluate(lc->c, x, &lc->obj, lc->cv);
    lc->have = 1;
}

static double local_f(unsigned n, const double *x, double *grad, void *user)
{
    (void)n;
    (void)grad;
    local_cache *lc = user;
    local_eval(lc, x);
    return lc->ok ? -lc->c->s->objective.sense * lc->obj / lc->scale : FAILED;
}

typedef struct {
    local_cache *lc;
    int k;
} local_constraint;

static double local_g(unsigned n, const double *x, double *grad, void *user)
{
    (void)n;
    (void)grad;
    local_constraint *g = user;
    local_eval(g->lc, x);
    double v = g->lc->cv[g->k];
    return g->lc->ok && isfinite(v) ? violation(&g->lc->c->s->constraint[g->k], v) : 1.0;
}

static const char *nlopt_why(nlopt_result res)
{
    switch (res) {
    case NLOPT_MAXEVAL_REACHED: return "the evaluation budget ran out";
    case NLOPT_MAXTIME_REACHED: return "the time budget ran out";
    case NLOPT_XTOL_REACHED: return "the point converged (xtol)";
    case NLOPT_FTOL_REACHED: return "the objective converged (ftol)";
    case NLOPT_SUCCESS: return "converged";
    case NLOPT_STOPVAL_REACHED: return "the target value was reached";
    default: return "NLopt stopped with an error";
    }
}

static void box(nlopt_opt opt, const fit_spec *s)
{
    double lo[FIT_MAX_FREE], hi[FIT_MAX_FREE];
    for (int k = 0; k < s->n_free; k++) {
        lo[k] = s->free[k].lo;
        hi[k] = s->free[k].hi;
    }
    nlopt_set_lower_bounds(opt, lo);
    nlopt_set_upper_bounds(opt, hi);
}

static void global_stage(opt_ctx *c, long evals, double seconds, double *x)
{
    const fit_spec *s = c->s;
    nlopt_opt opt = nlopt_create(NLOPT_GN_DIRECT_L, (unsigned)s->n_free);
    double f;
    box(opt, s);
    nlopt_set_min_objective(opt, global_f, c);
    nlopt_set_maxeval(opt, (int)evals);
    nlopt_set_maxtime(opt, seconds);
    c->stage = "global";
    nlopt_result res = nlopt_optimize(opt, x, &f);
    snprintf(c->r->stopped, sizeof c->r->stopped, "global (DIRECT-L): %s", nlopt_why(res));
    nlopt_destroy(opt);
}

static void local_stage(opt_ctx *c, long evals, double seconds, double *x)
{
    const fit_spec *s = c->s;
    local_cache lc = { .c = c, .scale = fabs(c->r->objective) > 0 ? fabs(c->r->objective) : 1 };
    local_constraint g[FIT_MAX_CONSTRAINTS];
    nlopt_opt opt = nlopt_create(NLOPT_LN_COBYLA, (unsigned)s->n_free);
    double f, step[FIT_MAX_FREE];
    box(opt, s);
    for (int k = 0; k < s->n_free; k++)
        step[k] = 0.05 * (s->free[k].hi - s->free[k].lo);
    nlopt_set_initial_step(opt, step);
    nlopt_set_min_objective(opt, local_f, &lc);
    for (int k = 0; k < s->n_constraints; k++) {
        g[k] = (local_constraint){ &lc, k };
        nlopt_add_inequality_constraint(opt, local_g, &g[k], FEASIBLE_TOL);
    }
    nlopt_set_maxeval(opt, (int)evals);
    nlopt_set_maxtime(opt, seconds);
    nlopt_set_xtol_rel(opt, 1e-6);
    c->stage = "local";
    nlopt_result res = nlopt_optimize(opt, x, &f);
    size_t len = strlen(c->r->stopped);
    snprintf(c->r->stopped + len, sizeof c->r->stopped - len, "; local (COBYLA): %s",
             nlopt_why(res));
    nlopt_destroy(opt);
}

io_status fit_optimize(const fit_spec *s, const opt_opts *o, opt_result *r, io_error *err)
{
    FILE *history = r->history;
    memset(r, 0, sizeof *r);
    r->history = history;
    unsigned shows = kinds_of(s->objective.path);
    for (int k = 0; k < s->n_constraints; k++)
        shows |= kinds_of(s->constraint[k].path);
    opt_ctx c = { .s = s, .p = { .spec = s, .shows = shows, .derived = 1 }, .o = o, .r = r,
                  .t0 = gel_clock() };
    long evals = s->max_evaluations ? s->max_evaluations
                 : o->max_evaluations ? o->max_evaluations : DEFAULT_EVALUATIONS;
    double secs = s->max_seconds > 0 ? s->max_seconds
                  : o->max_seconds > 0 ? o->max_seconds : DEFAULT_SECONDS;
    double x[FIT_MAX_FREE];
    for (int k = 0; k < s->n_free; k++)
        x[k] = s->free[k].start;
    long g_evals = (long)(GLOBAL_SHARE * (double)evals);
    global_stage(&c, g_evals > 0 ? g_evals : 1, GLOBAL_SHARE * secs, x);
    long left = evals - r->evaluations;
    double t_left = secs - (gel_clock() - c.t0);
    if (r->found && left > 0 && t_left > 0) {
        memcpy(x, r->x, sizeof x);
        local_stage(&c, left, t_left, x);
    }
    for (int k = 0; k < s->n_constraints; k++)
        r->holds[k] = r->found && violation(&s->constraint[k], r->constraint[k]) <= FEASIBLE_TOL;
    r->seconds = gel_clock() - c.t0;
    (void)err;
    return IO_OK;
}
