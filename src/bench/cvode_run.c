/* The outside comparator: SUNDIALS CVODE (variable-order BDF 1-5, Newton with KLU) on the 1D
 * column's semi-discrete system y' = f(y), using the core's right-hand side and analytic
 * Jacobian (gel1d_rhs, gel1d_jacobian_*), so both integrate the same finite volumes.
 *
 * The core keeps its state layout private; the runner finds where each field sits by
 * writing marker values through gel1d_field_set and reading the state back. The event
 * (acid replacement) is applied the way the column does: the supernatant acid is replaced
 * by the initial profile of a column made with the event's acid. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"
#include "bench_util.h"
#include "gel1d.h"

#ifdef HAVE_CVODE

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

enum { NF = 5 };
static const gel_field MAPPED[NF] = { GEL_FIELD_U, GEL_FIELD_C, GEL_FIELD_A, GEL_FIELD_B,
                                      GEL_FIELD_BETA };
static const double MARK = 1e6; /* far from any physical value */

typedef struct {
    gel1d *col;
    int n, nnz, *colptr, *rowind;
    int *idx[NF];        /* state index of value k of MAPPED[f] */
    size_t len[NF];
    double *acid_after;  /* the event's acid, every cell (NULL: no event) */
} cv_problem;

static int map_fields(cv_problem *p, const gel_config *cfg)
{
    gel1d *scratch;
    gel_error err;
    if (gel1d_create(cfg, &scratch, &err) != GEL_OK)
        return -1;
    double *y = malloc(sizeof(double) * (size_t)p->n), *v = malloc(sizeof(double) * (size_t)p->n);
    int rc = y && v ? 0 : -1;
    for (int f = 0; f < NF && rc == 0; f++) {
        p->len[f] = gel1d_field_size(scratch, MAPPED[f]);
        p->idx[f] = malloc(sizeof(int) * p->len[f]);
        for (size_t k = 0; k < p->len[f]; k++)
            v[k] = MARK * (f + 1) + (double)k;
        rc = p->idx[f] && gel1d_field_set(scratch, MAPPED[f], v, &err) == GEL_OK ? 0 : -1;
    }
    if (rc == 0)
        gel1d_state_get(scratch, y);
    for (int i = 0; rc == 0 && i < p->n; i++) {
        int f = (int)floor(y[i] / MARK) - 1;
        if (f >= 0 && f < NF)
            p->idx[f][(size_t)llround(y[i] - MARK * (f + 1))] = i;
    }
    free(y);
    free(v);
    gel1d_free(&scratch);
    return rc;
}

static int event_acid(cv_problem *p, const gel_config *cfg)
{
    gel_config after = *cfg;
    after.front.phi_i = cfg->event.phi_i;
    after.event.time = NAN;
    gel1d *s;
    gel_error err;
    if (gel1d_create(&after, &s, &err) != GEL_OK)
        return -1;
    p->acid_after = malloc(sizeof(double) * p->len[2]);
    if (p->acid_after)
        gel1d_field_get(s, GEL_FIELD_A, p->acid_after);
    gel1d_free(&s);
    return p->acid_after ? 0 : -1;
}

static void problem_free(cv_problem *p)
{
    gel1d_free(&p->col);
    free(p->colptr);
    free(p->rowind);
    free(p->acid_after);
    for (int f = 0; f < NF; f++)
        free(p->idx[f]);
}

static int problem_init(cv_problem *p, const gel_config *cfg)
{
    gel_error err;
    *p = (cv_problem){ 0 };
    if (gel1d_create(cfg, &p->col, &err) != GEL_OK)
        return -1;
    p->n = (int)gel1d_state_size(p->col);
    p->nnz = gel1d_jacobian_nnz(p->col);
    if (p->nnz < 0)
        return -1;
    p->colptr = malloc(sizeof(int) * (size_t)(p->n + 1));
    p->rowind = malloc(sizeof(int) * (size_t)p->nnz);
    if (!p->colptr || !p->rowind || map_fields(p, cfg) != 0)
        return -1;
    gel1d_jacobian_pattern(p->col, p->colptr, p->rowind);
    return isnan(cfg->event.time) ? 0 : event_acid(p, cfg);
}

static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *user)
{
    (void)t;
    const cv_problem *p = user;
    double *f = N_VGetArrayPointer(ydot);
    gel1d_rhs(p->col, N_VGetArrayPointer(y), f);
    for (int i = 0; i < p->n; i++)
        if (!isfinite(f[i]))
            return 1; /* recoverable: CVODE retries with a smaller step */
    return 0;
}

static int jacobian(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *user,
                    N_Vector t1, N_Vector t2, N_Vector t3)
{
    (void)t, (void)fy, (void)t1, (void)t2, (void)t3;
    const cv_problem *p = user;
    sunindextype *cp = SUNSparseMatrix_IndexPointers(J), *ri = SUNSparseMatrix_IndexValues(J);
    for (int j = 0; j <= p->n; j++)
        cp[j] = p->colptr[j];
    for (int k = 0; k < p->nnz; k++)
        ri[k] = p->rowind[k];
    return gel1d_jacobian_values(p->col, N_VGetArrayPointer(y), SUNSparseMatrix_Data(J)) ? -1 : 0;
}

static void quiet(int code, const char *module, const char *fn, char *msg, void *data)
{
    (void)code, (void)module, (void)fn, (void)msg, (void)data;
}

typedef struct {
    SUNContext ctx;
    N_Vector y;
    SUNMatrix A;
    SUNLinearSolver LS;
    void *mem;
    gel_stats before;    /* counters up to the event */
} cv_solver;

static int solver_init(cv_solver *c, cv_problem *p, const gel_config *cfg)
{
    *c = (cv_solver){ 0 };
    if (SUNContext_Create(NULL, &c->ctx) != 0 || !(c->y = N_VNew_Serial(p->n, c->ctx)))
        return -1;
    gel1d_state_get(p->col, N_VGetArrayPointer(c->y));
    c->A = SUNSparseMatrix(p->n, p->n, p->nnz, CSC_MAT, c->ctx);
    c->LS = c->A ? SUNLinSol_KLU(c->y, c->A, c->ctx) : NULL;
    c->mem = CVodeCreate(CV_BDF, c->ctx);
    if (!c->LS || !c->mem)
        return -1;
    CVodeSetErrHandlerFn(c->mem, quiet, NULL);
    int rc = CVodeInit(c->mem, rhs, 0.0, c->y) | CVodeSetUserData(c->mem, p) |
             CVodeSStolerances(c->mem, cfg->solver.rtol, cfg->solver.atol) |
             CVodeSetLinearSolver(c->mem, c->LS, c->A) | CVodeSetJacFn(c->mem, jacobian) |
             CVodeSetMaxNumSteps(c->mem, 1000000);
    return rc == 0 ? 0 : -1;
}

static void solver_free(cv_solver *c)
{
    CVodeFree(&c->mem);
    if (c->LS)
        SUNLinSolFree(c->LS);
    if (c->A)
        SUNMatDestroy(c->A);
    if (c->y)
        N_VDestroy(c->y);
    if (c->ctx)
        SUNContext_Free(&c->ctx);
}

static void stats_of(void *mem, gel_stats *st)
{
    long steps = 0, rej = 0, nni = 0, ncf = 0, setups = 0, nje = 0, nfe = 0;
    CVodeGetNumSteps(mem, &steps);
    CVodeGetNumErrTestFails(mem, &rej);
    CVodeGetNumNonlinSolvIters(mem, &nni);
    CVodeGetNumNonlinSolvConvFails(mem, &ncf);
    CVodeGetNumLinSolvSetups(mem, &setups);
    CVodeGetNumJacEvals(mem, &nje);
    CVodeGetNumRhsEvals(mem, &nfe);
    /* KLU factors once and refactors at every later setup */
    *st = (gel_stats){ .steps = steps, .rejected = rej, .newton_iters = nni, .newton_fails = ncf,
                       .jac_evals = nje, .factorizations = setups > 0, .rhs_evals = nfe,
                       .refactorizations = setups > 0 ? setups - 1 : 0 };
}

static void add_stats(gel_stats *st, const gel_stats *b)
{
    st->steps += b->steps;
    st->rejected += b->rejected;
    st->newton_iters += b->newton_iters;
    st->newton_fails += b->newton_fails;
    st->jac_evals += b->jac_evals;
    st->factorizations += b->factorizations;
    st->refactorizations += b->refactorizations;
    st->rhs_evals += b->rhs_evals;
}

/* Integrates to t (through the event when it falls inside); CVODE's flag. CVODE may step
 * past the event time and interpolate back: the solution before the event is smooth there
 * (6.4's stop time cannot be cleared after a re-initialization). */
static int advance(cv_solver *c, cv_problem *p, const gel_config *cfg, double t, int *event_done)
{
    sunrealtype tr;
    double te = cfg->event.time;
    if (!*event_done && !isnan(te) && t >= te) {
        int flag = CVode(c->mem, te, c->y, &tr, CV_NORMAL);
        if (flag < 0)
            return flag;
        double *y = N_VGetArrayPointer(c->y);
        int ng = (int)p->len[3];
        for (size_t j = (size_t)ng; j < p->len[2]; j++)
            y[p->idx[2][j]] = p->acid_after[j];
        *event_done = 1;
        stats_of(c->mem, &c->before); /* CVodeReInit resets the counters */
        if ((flag = CVodeReInit(c->mem, te, c->y)) < 0 || t <= te)
            return flag; /* at t = te itself the output is the state after the event */
    }
    return CVode(c->mem, t, c->y, &tr, CV_NORMAL);
}

/* h, bound copper and the sign test of one row; 1 for negative concentrations. */
static int row(const cv_problem *p, const gel_config *cfg, const double *y, double *h, double *bcu)
{
    const gel_grid1d *g = gel1d_grid(p->col);
    *h = 1.0 + y[p->idx[0][p->len[0] - 1]];
    *bcu = 0;
    for (size_t i = 0; i < p->len[3]; i++)
        *bcu += g->width[i] * y[p->idx[3][i]];
    for (int f = 1; f < NF; f++)
        for (size_t k = 0; k < p->len[f]; k++)
            if (y[p->idx[f][k]] < -1e-6 * bench_species_scale(cfg, MAPPED[f]))
                return 1;
    return 0;
}

static void cv_fail(bench_result *r, const char *why, double t)
{
    r->ok = 0;
    snprintf(r->fail, sizeof r->fail, "%s", why);
    r->t_fail = t;
}

static void integrate(const bench_run_opts *o, cv_problem *p, cv_solver *c, bench_result *r,
                      double t0)
{
    int rows = (int)llround(o->cfg->run.t_end / o->dt_out) + 1, event_done = 0;
    bench_osc osc = { 0 };
    double h_prev = NAN;
    for (int k = 0; k < rows && r->ok; k++) {
        double t = k * o->dt_out;
        int flag = k ? advance(c, p, o->cfg, t, &event_done) : 0;
        if (flag < 0) {
            char why[32];
            snprintf(why, sizeof why, "solver (CVODE flag %d)", flag);
            cv_fail(r, flag == CV_CONV_FAILURE ? "newton" : why, t);
            break;
        }
        if (o->trace) {
            double *h = o->trace->h + k, *bcu = o->trace->bcu + k;
            const char *why = row(p, o->cfg, N_VGetArrayPointer(c->y), h, bcu) && o->classify ? "negative" : NULL;
            if (!why && k > 0)
                why = bench_check_row(h, 1, h_prev, o->classify ? &osc : NULL);
            h_prev = *h;
            if (why)
                cv_fail(r, why, t);
        }
        if (r->ok && o->wall_limit > 0 && bench_seconds() - t0 > o->wall_limit)
            cv_fail(r, "timeout", t);
    }
}

int bench_have_cvode(void) { return 1; }

void bench_run_cvode(const bench_run_opts *o, bench_result *r)
{
    *r = (bench_result){ .ok = 1, .t_fail = NAN };
    double t0 = bench_seconds(), c0 = bench_cpu_seconds();
    cv_problem p = { 0 };
    cv_solver c = { 0 };
    if (o->cfg->dimension != 1 || problem_init(&p, o->cfg) != 0 || solver_init(&c, &p, o->cfg) != 0)
        cv_fail(r, "setup", 0);
    else
        integrate(o, &p, &c, r, t0);
    r->wall = bench_seconds() - t0;
    r->cpu = bench_cpu_seconds() - c0;
    if (c.mem) {
        stats_of(c.mem, &r->stats);
        add_stats(&r->stats, &c.before);
    }
    r->unknowns = p.n;
    solver_free(&c);
    problem_free(&p);
}

#else

int bench_have_cvode(void) { return 0; }

void bench_run_cvode(const bench_run_opts *o, bench_result *r)
{
    (void)o;
    *r = (bench_result){ .ok = 0, .t_fail = 0, .fail = "no-cvode" };
}

#endif
