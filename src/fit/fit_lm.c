#include "fit_lm.h"

#include <cminpack-1/cminpack.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The Jacobian's relative step: test_fit shows 1e-4 and 1e-5 agree to 7e-9. */
static const double REL_STEP = 1e-4;
/* A failed trial point's residuals: large, so that LM rejects the step and shrinks it. */
static const double FAILED_RESIDUAL = 1e3;

typedef struct {
    fit_problem p;
    const fit_opts *o;
    int n;
    long m;
    fit_job base;               /* the last adaptive run, its steps recorded */
    int have_base;
    long evaluations, jacobians;
    io_error err;
    int failed;
} lm_ctx;

static double to_x(const fit_free *f, double u) { return f->lo + (f->hi - f->lo) * 0.5 * (1 + sin(u)); }
static double dx_du(const fit_free *f, double u) { return (f->hi - f->lo) * 0.5 * cos(u); }
static double to_u(const fit_free *f, double x)
{
    double s = 2 * (x - f->lo) / (f->hi - f->lo) - 1;
    return asin(fmax(-1, fmin(1, s)));
}

/* The model's values in residual order (series by series). */
static void residuals(const fit_data *d, const fit_job *j, int weighted, double *out)
{
    long k = 0;
    for (int s = 0; s < FIT_SERIES; s++)
        for (long i = 0; d->have[s] && i < d->n; i++, k++)
            out[k] = weighted ? (j->sample[s][i] - d->y[s][i]) / d->sigma[s][i]
                              : j->sample[s][i];
}

/* The adaptive run at x, its steps recorded (kept for the Jacobian at the same x). */
static fit_job *base_run(lm_ctx *c, const double *x)
{
    if (c->have_base && memcmp(c->base.x, x, sizeof(double) * (size_t)c->n) == 0)
        return &c->base;
    fit_job_free(&c->base);
    memset(&c->base, 0, sizeof c->base);
    memcpy(c->base.x, x, sizeof(double) * (size_t)c->n);
    c->base.record = 1;
    fit_eval(&c->p, &c->base);
    c->evaluations++;
    c->have_base = !c->base.failed;
    return &c->base;
}

/* Central differences through base's replayed steps (base: the adaptive run at x). */
static io_status jacobian_from(const fit_problem *p, const fit_job *b, const double *x,
                               double rel, int threads, double *jac, io_error *err)
{
    int n = p->spec->n_free;
    long m = fit_data_residuals(p->data);
    fit_job jobs[2 * FIT_MAX_FREE];
    io_status st = IO_OK;
    memset(jobs, 0, sizeof jobs);
    for (int k = 0; k < n; k++) {
        const fit_free *f = &p->spec->free[k];
        double h = rel * fmax(fabs(x[k]), 1e-3 * (f->hi - f->lo));
        for (int side = 0; side < 2; side++) {
            fit_job *j = &jobs[2 * k + side];
            memcpy(j->x, x, sizeof(double) * (size_t)n);
            j->x[k] = side ? fmin(f->hi, x[k] + h) : fmax(f->lo, x[k] - h);
            j->replay = b->steps;
            j->n_replay = b->n_steps;
        }
    }
    fit_eval_batch(p, jobs, 2 * n, threads);
    double *lo = malloc(2 * (size_t)m * sizeof *lo), *hi = lo ? lo + m : NULL;
    for (int k = 0; k < n; k++) {
        fit_job *a = &jobs[2 * k], *z = &jobs[2 * k + 1];
        if (a->failed || z->failed || !lo) {
            st = io_fail(err, IO_EFAIL, "the Jacobian's run for %s failed: %s",
                         p->spec->free[k].d->key, !lo ? "out of memory"
                                                      : a->failed ? a->reason : z->reason);
            break;
        }
        residuals(p->data, a, 0, lo);
        residuals(p->data, z, 0, hi);
        for (long i = 0; i < m; i++)
            jac[k * m + i] = (hi[i] - lo[i]) / (z->x[k] - a->x[k]);
    }
    free(lo);
    for (int k = 0; k < 2 * n; k++)
        fit_job_free(&jobs[k]);
    return st;
}

io_status fit_jacobian(const fit_problem *p, const double *x, double rel, int threads,
                       double *jac, io_error *err)
{
    lm_ctx c = { .p = *p, .n = p->spec->n_free, .m = fit_data_residuals(p->data) };
    fit_job *b = base_run(&c, x);
    io_status st = b->failed ? io_fail(err, IO_EFAIL, "%s", b->reason)
                             : jacobian_from(p, b, x, rel, threads, jac, err);
    fit_job_free(&c.base);
    return st;
}

/* The weights 1/sigma in residual order. */
static void weights(const fit_data *d, double *w)
{
    long k = 0;
    for (int s = 0; s < FIT_SERIES; s++)
        for (long i = 0; d->have[s] && i < d->n; i++)
            w[k++] = 1 / d->sigma[s][i];
}

static void xs_of(const lm_ctx *c, const double *u, double *x)
{
    for (int k = 0; k < c->n; k++)
        x[k] = to_x(&c->p.spec->free[k], u[k]);
}

static int lm_fcn(void *user, int m, int n, const double *u, double *fvec, double *fjac,
                  int ldfjac, int iflag)
{
    lm_ctx *c = user;
    double x[FIT_MAX_FREE];
    xs_of(c, u, x);
    if (iflag == 0) {
        if (c->o->progress)
            fprintf(c->o->progress, "fit: %ld runs, %ld Jacobians\n", c->evaluations, c->jacobians);
        return 0;
    }
    if (iflag == 1) {
        fit_job *b = base_run(c, x);
        if (b->failed)
            for (int i = 0; i < m; i++)
                fvec[i] = FAILED_RESIDUAL;
        else
            residuals(c->p.data, b, 1, fvec);
        return 0;
    }
    double *w = malloc((size_t)m * sizeof *w);
    fit_job *b = base_run(c, x);
    c->evaluations += 2 * n;
    if (!w || b->failed ||
        jacobian_from(&c->p, b, x, REL_STEP, c->o->threads, fjac, &c->err) != IO_OK) {
        if (!w || b->failed)
            io_fail(&c->err, IO_EFAIL, "%s", !w ? "fit: out of memory" : b->reason);
        free(w);
        c->failed = 1;
        return -1;
    }
    c->jacobians++;
    weights(c->p.data, w);
    for (int k = 0; k < n; k++)
        for (int i = 0; i < m; i++)
            fjac[k * ldfjac + i] *= w[i] * dx_du(&c->p.spec->free[k], u[k]);
    free(w);
    return 0;
}

/* Student's t quantile at 0.975 for dof degrees of freedom (Cornish-Fisher: within 1e-3 of
 * the exact value for dof >= 10, 0.7 % low at dof = 3). */
static double t975(long dof)
{
    const double z = 1.959963984540054;
    double v = dof > 0 ? (double)dof : 1, z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
    return z + (z3 + z) / (4 * v) + (5 * z5 + 16 * z3 + 3 * z) / (96 * v * v) +
           (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * v * v * v);
}

/* Covariance from J (weighted, m x n, destroyed) and the flags of item 2. */
static void uncertainties(const fit_spec *s, const fit_data *d, double *J, long m, fit_result *r)
{
    int n = s->n_free, ipvt[FIT_MAX_FREE];
    double rdiag[FIT_MAX_FREE], acnorm[FIT_MAX_FREE], wa[FIT_MAX_FREE];
    qrfac((int)m, n, J, (int)m, 1, ipvt, n, rdiag, acnorm, wa);
    for (int j = 0; j < n; j++)
        J[j + j * m] = rdiag[j];
    covar(n, J, (int)m, ipvt, 1e-12, wa);
    int scaled = (d->have[FIT_H] && !d->weighted[FIT_H]) ||
                 (d->have[FIT_BOUND_CU] && !d->weighted[FIT_BOUND_CU]);
    double s2 = scaled && r->dof > 0 ? r->chi2 / (double)r->dof : 1, t = t975(r->dof);
    for (int a = 0; a < n; a++) {
        double var = s2 * J[a + a * m];
        r->stderr_[a] = sqrt(fmax(var, 0));
        r->ci95[a][0] = r->x[a] - t * r->stderr_[a];
        r->ci95[a][1] = r->x[a] + t * r->stderr_[a];
        for (int b = 0; b < n; b++) {
            double den = sqrt(J[a + a * m] * J[b + b * m]);
            r->corr[a][b] = den > 0 ? J[(a < b ? a : b) + (a < b ? b : a) * m] / den : NAN;
        }
    }
    for (int a = 0; a < n; a++) {
        const char *key = s->free[a].d->key;
        double relerr = r->stderr_[a] / fabs(r->x[a]);
        if (!(r->stderr_[a] > 0))
            snprintf(r->why[a], sizeof r->why[a], "the data do not move the fit along %s "
                     "(a zero column of the Jacobian)", key);
        else if (relerr > 0.5)
            snprintf(r->why[a], sizeof r->why[a], "relative standard error %.0f %% > 50 %%",
                     100 * relerr);
        for (int b = 0; b < n && !r->why[a][0]; b++)
            if (b != a && fabs(r->corr[a][b]) > 0.99)
                snprintf(r->why[a], sizeof r->why[a], "correlation %.4f with %s",
                         r->corr[a][b], s->free[b].d->key);
        r->unidentifiable[a] = r->why[a][0] != '\0';
    }
}

static const char *lm_message(int info)
{
    switch (info) {
    case 1: return "the sum of squares changes by less than ftol";
    case 2: return "the parameters change by less than xtol";
    case 3: return "the sum of squares and the parameters both converged";
    case 4: return "the residuals are orthogonal to the Jacobian's columns (gtol)";
    case 5: return "the evaluation budget ran out";
    default: return "the tolerances are too small to improve further";
    }
}

/* The final model, residuals, chi2 and covariance at r->x. */
static io_status finish(lm_ctx *c, fit_result *r, io_error *err)
{
    long m = c->m;
    int n = c->n;
    fit_job *b = base_run(c, r->x);
    if (b->failed)
        return io_fail(err, IO_EFAIL, "the run at the fitted values failed: %s", b->reason);
    double *fv = malloc((size_t)m * sizeof *fv), *J = malloc((size_t)(m * n) * sizeof *J),
           *w = malloc((size_t)m * sizeof *w);
    io_status st = fv && J && w ? IO_OK : io_fail(err, IO_EFAIL, "fit: out of memory");
    if (st == IO_OK)
        st = jacobian_from(&c->p, b, r->x, REL_STEP, c->o->threads, J, err);
    if (st == IO_OK) {
        c->evaluations += 2 * n;
        residuals(c->p.data, b, 1, fv);
        weights(c->p.data, w);
        r->chi2 = 0;
        for (long i = 0; i < m; i++)
            r->chi2 += fv[i] * fv[i];
        r->dof = m - n;
        for (int k = 0; k < n; k++)
            for (long i = 0; i < m; i++)
                J[k * m + i] *= w[i];
        long k = 0;
        for (int s = 0; s < FIT_SERIES; s++) {
            if (!c->p.data->have[s])
                continue;
            r->model[s] = malloc((size_t)c->p.data->n * sizeof(double));
            r->residual[s] = malloc((size_t)c->p.data->n * sizeof(double));
            for (long i = 0; i < c->p.data->n && r->model[s] && r->residual[s]; i++, k++) {
                r->model[s][i] = b->sample[s][i];
                r->residual[s][i] = c->p.data->y[s][i] - b->sample[s][i];
            }
        }
        uncertainties(c->p.spec, c->p.data, J, m, r);
    }
    free(fv);
    free(J);
    free(w);
    return st;
}

io_status fit_least_squares(const fit_spec *s, const fit_data *d, const fit_opts *o,
                            fit_result *r, io_error *err)
{
    memset(r, 0, sizeof *r);
    lm_ctx c = { .p = { .spec = s, .data = d, .shows = GEL_SHOWS_H | GEL_SHOWS_B },
                 .o = o, .n = s->n_free, .m = fit_data_residuals(d) };
    int n = c.n, m = (int)c.m, ipvt[FIT_MAX_FREE], nfev = 0, njev = 0;
    if (m <= n)
        return io_fail(err, IO_EINPUT, "%s:0: %d residuals for %d free keys: fewer data than "
                       "parameters", s->data_path, m, n);
    double u[FIT_MAX_FREE], diag[FIT_MAX_FREE], qtf[FIT_MAX_FREE], wa1[FIT_MAX_FREE],
           wa2[FIT_MAX_FREE], wa3[FIT_MAX_FREE], x0[FIT_MAX_FREE];
    double *fvec = malloc((size_t)m * sizeof *fvec), *fjac = malloc((size_t)(m * n) * sizeof *fjac),
           *wa4 = malloc((size_t)m * sizeof *wa4);
    io_status st = fvec && fjac && wa4 ? IO_OK : io_fail(err, IO_EFAIL, "fit: out of memory");
    for (int k = 0; k < n; k++) {
        x0[k] = s->free[k].start;
        u[k] = to_u(&s->free[k], x0[k]);
    }
    if (st == IO_OK && base_run(&c, x0)->failed)
        st = io_fail(err, IO_EFAIL, "the run at the start values failed: %s", c.base.reason);
    if (st == IO_OK) {
        r->info = lmder(lm_fcn, &c, m, n, u, fvec, fjac, m, 1e-10, 1e-8, 1e-10, 200 * (n + 1),
                        diag, 1, 100.0, 1, &nfev, &njev, ipvt, qtf, wa1, wa2, wa3, wa4);
        if (c.failed)
            st = io_fail(err, IO_EFAIL, "%s", c.err.msg);
    }
    if (st == IO_OK) {
        xs_of(&c, u, r->x);
        r->converged = r->info >= 1 && r->info <= 4;
        snprintf(r->message, sizeof r->message, "%s", lm_message(r->info));
        st = finish(&c, r, err);
        r->evaluations = c.evaluations;
        r->jacobians = c.jacobians;
    }
    fit_job_free(&c.base);
    free(fvec);
    free(fjac);
    free(wa4);
    return st;
}

void fit_result_free(fit_result *r)
{
    for (int s = 0; s < FIT_SERIES; s++) {
        free(r->residual[s]);
        free(r->model[s]);
        r->residual[s] = r->model[s] = NULL;
    }
}
