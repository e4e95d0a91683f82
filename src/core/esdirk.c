#include "esdirk.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define G_ 0.43586652150845899941601945 /* 1767732205903/4055673282236 */

static const esdirk_table table = {
    .gamma = G_,
    .A = {
        { 0, 0, 0, 0 },
        { G_, G_, 0, 0 },
        { 2746238789719.0 / 10658868560708.0, -640167445237.0 / 6845629431997.0, G_, 0 },
        { 1471266399579.0 / 7840856788654.0, -4482444167858.0 / 7529755066697.0,
          11266239266428.0 / 11593286722821.0, G_ },
    },
    .b = { 1471266399579.0 / 7840856788654.0, -4482444167858.0 / 7529755066697.0,
           11266239266428.0 / 11593286722821.0, G_ },
    .bhat = { 2756255671327.0 / 12835298489170.0, -10771552573575.0 / 22201958757719.0,
              9247589265047.0 / 10645013368117.0, 2193209047091.0 / 5459859503100.0 },
    .c = { 0, 1767732205903.0 / 2027836641118.0, 0.6, 1.0 },
};

const esdirk_table *esdirk_table_get(void) { return &table; }

ode_opts ode_opts_from(const gel_solver_opts *o)
{
    return (ode_opts){ .rtol = o->rtol, .atol = o->atol, .dt_init = o->dt_init,
                       .dt_max = o->dt_max, .dt_min = o->dt_min, .fixed_dt = o->fixed_dt };
}

enum {
    NEWTON_MAXIT = 6,
    JAC_MAX_AGE = 20,   /* steps before a stale Jacobian is refreshed anyway */
    SLOW_ITERS = 2,     /* a stage needing more Newton iterations asks for a fresh J: with
                           fast reactions J drifts within a few steps, and an analytic J plus a
                           refactorization costs about one extra iteration (measured) */
};
static const double NEWTON_KAPPA = 0.1; /* Newton stops at this fraction of the tolerance */
static const double GDT_SLACK = 0.3;     /* refactor when gamma dt moved by more than this */

static double *vec(int n) { return calloc((size_t)n, sizeof(double)); }

gel_status ode_init(ode_integrator *it, const ode_problem *p, const ode_opts *o, gel_stats *stats,
                    gel_error *err)
{
    memset(it, 0, sizeof *it);
    it->prob = *p;
    it->opts = *o;
    it->stats = stats;
    int n = p->n, ok = 1;
    double **all[] = { &it->y, &it->z, &it->Y, &it->delta, &it->resid, &it->err, &it->mz,
                       &it->y_old, &it->f_old, &it->k[0], &it->k[1], &it->k[2], &it->k[3] };
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
        ok &= (*all[i] = vec(n)) != NULL;
    if (!ok) {
        ode_free(it);
        return gel_fail(err, GEL_ENOMEM, NAN, "integrator: out of memory");
    }
    return GEL_OK;
}

void ode_free(ode_integrator *it)
{
    double **all[] = { &it->y, &it->z, &it->Y, &it->delta, &it->resid, &it->err, &it->mz,
                       &it->y_old, &it->f_old, &it->k[0], &it->k[1], &it->k[2], &it->k[3] };
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++) {
        free(*all[i]);
        *all[i] = NULL;
    }
}

static void rhs(ode_integrator *it, const double *y, double *f)
{
    it->prob.rhs(it->prob.ctx, y, f);
    it->stats->rhs_evals++;
}

/* Weighted RMS norm with weights from the larger of two states. */
/* Weighted RMS norm over one block of components, weights from the larger of two states. */
static double block_wrms(const ode_integrator *it, int lo, int hi, const double *v,
                         const double *y1, const double *y2)
{
    double s = 0;
    const unsigned char *mask = it->prob.norm_mask;
    for (int i = lo; i < hi; i++) {
        if (mask && !mask[i])
            continue;
        double ymax = fmax(fabs(y1[i]), fabs(y2[i]));
        double w = v[i] / (it->opts.atol + it->opts.rtol * ymax);
        s += w * w;
    }
    return sqrt(s / (hi - lo));
}

/* The largest block norm: blocks (Fourier modes) that are nearly zero must not dilute the
 * error of the ones that carry the solution. */
static double wrms(const ode_integrator *it, const double *v, const double *y1, const double *y2)
{
    int blocks = it->prob.norm_blocks > 1 ? it->prob.norm_blocks : 1, size = it->prob.n / blocks;
    double worst = 0;
    for (int b = 0; b < blocks; b++)
        worst = fmax(worst, block_wrms(it, b * size, (b + 1) * size, v, y1, y2));
    return worst;
}

static double initial_step(ode_integrator *it)
{
    if (it->opts.fixed_dt > 0)
        return it->opts.fixed_dt;
    if (it->opts.dt_init > 0)
        return it->opts.dt_init;
    double d0 = wrms(it, it->y, it->y, it->y), d1 = wrms(it, it->k[0], it->y, it->y);
    double dt = (d0 > 1e-5 && d1 > 1e-5) ? 0.01 * d0 / d1 : 1e-6;
    return fmin(dt, 1e-3); /* no error history yet: a small first step costs little */
}

void ode_restart(ode_integrator *it, const double *y, double t)
{
    memcpy(it->y, y, sizeof(double) * (size_t)it->prob.n);
    it->t = it->t_old = t;
    memcpy(it->y_old, y, sizeof(double) * (size_t)it->prob.n);
    it->fsal = 0;
    it->have_jac = 0;
    it->gdt_factored = 0;
    it->eta = 1.0;
    rhs(it, it->y, it->k[0]);
    it->fsal = 1;
    it->dt = initial_step(it);
    memcpy(it->f_old, it->k[0], sizeof(double) * (size_t)it->prob.n);
}

void ode_set_opts(ode_integrator *it, const ode_opts *o)
{
    it->opts = *o;
    if (o->fixed_dt > 0)
        it->dt = o->fixed_dt;
}

/* Makes sure M - gdt J is ready for this step; refreshes J when asked, slow or too old. */
static gel_status prepare_matrix(ode_integrator *it, double gdt, int fresh_jac, gel_error *err)
{
    int stale = it->jac_age >= JAC_MAX_AGE || (it->jac_age > 0 && it->max_iters > SLOW_ITERS);
    int new_jac = (fresh_jac && it->jac_age > 0) || !it->have_jac || stale;
    if (!new_jac && it->gdt_factored > 0 && fabs(gdt / it->gdt_factored - 1.0) <= GDT_SLACK)
        return GEL_OK;
    gel_status st = it->prob.lin.setup(it->prob.lin.ctx, it->y, new_jac, gdt, it->stats, err);
    if (st != GEL_OK)
        return st;
    if (new_jac) {
        it->have_jac = 1;
        it->jac_age = 0;
    }
    it->gdt_factored = gdt;
    return GEL_OK;
}

/* M x into out (a copy when M = I). */
static void apply_mass(const ode_integrator *it, const double *x, double *out)
{
    if (it->prob.mass)
        it->prob.mass(it->prob.ctx, x, out);
    else
        memcpy(out, x, sizeof(double) * (size_t)it->prob.n);
}

/* Simplified Newton for M (Y - z) - gdt f(Y) = 0, starting from it->Y. Returns 1 on
 * convergence. The matrix M - gdt_factored J may lag gdt by up to GDT_SLACK. */
static int newton_stage(ode_integrator *it, double gdt, gel_error *err, gel_status *st)
{
    int n = it->prob.n;
    double prev = 0, eta = fmax(it->eta, 1e-10);
    eta = pow(eta, 0.8);
    for (int m = 0; m < NEWTON_MAXIT; m++) {
        rhs(it, it->Y, it->resid);
        for (int i = 0; i < n; i++)
            it->delta[i] = it->Y[i] - it->z[i];
        apply_mass(it, it->delta, it->mz);
        for (int i = 0; i < n; i++)
            it->delta[i] = -(it->mz[i] - gdt * it->resid[i]);
        *st = it->prob.lin.solve(it->prob.lin.ctx, it->Y, gdt, it->delta, it->stats, err);
        if (*st != GEL_OK)
            return 0;
        it->stats->newton_iters++;
        for (int i = 0; i < n; i++)
            it->Y[i] += it->delta[i];
        double dn = wrms(it, it->delta, it->Y, it->y);
        if (!isfinite(dn))
            return 0;
        if (m > 0) {
            double theta = dn / prev;
            if (theta >= 0.9)
                return 0;
            eta = theta / (1.0 - theta);
        }
        if (eta * dn <= NEWTON_KAPPA || dn == 0.0) {
            it->eta = eta;
            if (m + 1 > it->max_iters)
                it->max_iters = m + 1;
            return 1;
        }
        prev = dn;
    }
    return 0;
}

/* Runs the implicit stages of a step of size dt. Returns 1 if every stage converged. */
static int run_stages(ode_integrator *it, double dt, gel_error *err, gel_status *st)
{
    int n = it->prob.n;
    double gdt = table.gamma * dt;
    for (int s = 1; s < ESDIRK_STAGES; s++) {
        for (int i = 0; i < n; i++) {
            double acc = 0;
            for (int j = 0; j < s; j++)
                acc += table.A[s][j] * it->k[j][i];
            it->z[i] = it->y[i] + dt * acc;
            it->Y[i] = it->z[i] + gdt * it->k[s - 1][i]; /* predictor */
        }
        if (!newton_stage(it, gdt, err, st))
            return 0;
        /* The stage derivative from the converged Y, not f(Y): f would amplify the Newton
         * residual by the stiff eigenvalues (~1e7 here). */
        for (int i = 0; i < n; i++)
            it->k[s][i] = (it->Y[i] - it->z[i]) / gdt;
    }
    return 1;
}

static double error_norm(ode_integrator *it, double dt)
{
    int n = it->prob.n;
    for (int i = 0; i < n; i++) {
        double e = 0;
        for (int j = 0; j < ESDIRK_STAGES; j++)
            e += (table.b[j] - table.bhat[j]) * it->k[j][i];
        it->err[i] = dt * e;
    }
    return wrms(it, it->err, it->y, it->Y);
}

static void accept(ode_integrator *it, double dt)
{
    int n = it->prob.n;
    it->t_old = it->t;
    memcpy(it->y_old, it->y, sizeof(double) * (size_t)n);
    memcpy(it->f_old, it->k[0], sizeof(double) * (size_t)n);
    it->t += dt;
    memcpy(it->y, it->Y, sizeof(double) * (size_t)n); /* stiffly accurate: y_new = last stage */
    memcpy(it->k[0], it->k[ESDIRK_STAGES - 1], sizeof(double) * (size_t)n); /* FSAL */
    it->fsal = 1;
    it->jac_age++;
    it->stats->steps++;
    it->stats->dt = dt;
}

static double clamp_step(const ode_integrator *it, double dt)
{
    return it->opts.dt_max > 0 ? fmin(dt, it->opts.dt_max) : dt;
}

/* Why the last attempt failed, for the message when the step size collapses. */
typedef enum { FAIL_NONE, FAIL_ERROR_TEST, FAIL_NEWTON, FAIL_NAN } fail_reason;

static gel_status collapsed(const ode_integrator *it, double dt, fail_reason why, gel_error *err)
{
    if (why == FAIL_NAN)
        return gel_fail(err, GEL_ENAN, it->t, "non-finite values in the state (step %.3g)", dt);
    if (why == FAIL_NEWTON)
        return gel_fail(err, GEL_ENEWTON, it->t,
                        "Newton iteration diverged with a fresh Jacobian down to step %.3g", dt);
    return gel_fail(err, GEL_ESTEP, it->t, "step size collapsed to %.3g (floor %.3g)", dt,
                    it->opts.dt_min);
}

gel_status ode_step(ode_integrator *it, double t_stop, gel_error *err)
{
    gel_status st = GEL_OK;
    int fresh_jac = 0;
    fail_reason why = FAIL_NONE;
    if (!it->fsal) {
        rhs(it, it->y, it->k[0]);
        it->fsal = 1;
    }
    for (;;) {
        double dt = clamp_step(it, it->dt), left = t_stop - it->t;
        int clipped = dt >= left;
        if (clipped)
            dt = left;
        if (dt < it->opts.dt_min && (!clipped || why != FAIL_NONE))
            return collapsed(it, dt, why, err);
        if ((st = prepare_matrix(it, table.gamma * dt, fresh_jac, err)) != GEL_OK)
            return st;
        it->max_iters = 0;
        if (!run_stages(it, dt, err, &st)) {
            if (st != GEL_OK)
                return st;
            it->stats->newton_fails++;
            if (!fresh_jac && it->jac_age > 0) {
                fresh_jac = 1; /* first blame the stale Jacobian, then the step size */
                continue;
            }
            why = FAIL_NEWTON;
            if (it->opts.fixed_dt > 0)
                return collapsed(it, dt, why, err);
            it->dt = dt * 0.25;
            continue;
        }
        double e = error_norm(it, dt); /* also the finiteness check with fixed steps */
        if (!isfinite(e)) {
            why = FAIL_NAN;
            if (it->opts.fixed_dt > 0)
                return collapsed(it, dt, why, err);
            it->dt = dt * 0.25;
            continue;
        }
        if (e > 1.0 && !(it->opts.fixed_dt > 0)) {
            why = FAIL_ERROR_TEST;
            it->stats->rejected++;
            it->dt = dt * fmax(0.2, 0.9 * pow(e, -1.0 / 3.0));
            continue;
        }
        accept(it, dt);
        if (!(it->opts.fixed_dt > 0)) {
            double grow = fmin(why == FAIL_NONE ? 5.0 : 1.0,
                               fmax(0.2, 0.9 * pow(fmax(e, 1e-10), -1.0 / 3.0)));
            /* A step clipped to t_stop says nothing about the size the error allows. */
            it->dt = clipped ? fmax(it->dt, dt * grow) : dt * grow;
        }
        return GEL_OK;
    }
}

void ode_hermite_weights(const ode_integrator *it, double t_out, double w[4])
{
    double h = it->t - it->t_old;
    if (h <= 0 || t_out >= it->t) {
        w[0] = w[1] = w[3] = 0;
        w[2] = 1;
        return;
    }
    double s = (t_out - it->t_old) / h, s2 = s * s, s3 = s2 * s;
    w[0] = 2 * s3 - 3 * s2 + 1;
    w[1] = h * (s3 - 2 * s2 + s);
    w[2] = -2 * s3 + 3 * s2;
    w[3] = h * (s3 - s2);
}

void ode_interpolate(const ode_integrator *it, double t_out, double *y_out)
{
    double w[4];
    ode_hermite_weights(it, t_out, w);
    for (int i = 0; i < it->prob.n; i++)
        y_out[i] = w[0] * it->y_old[i] + w[1] * it->f_old[i] + w[2] * it->y[i] + w[3] * it->k[0][i];
}

double ode_interpolate_component(const ode_integrator *it, double t_out, int i)
{
    double w[4];
    ode_hermite_weights(it, t_out, w);
    return w[0] * it->y_old[i] + w[1] * it->f_old[i] + w[2] * it->y[i] + w[3] * it->k[0][i];
}

void ode_interpolate_derivative(const ode_integrator *it, double t_out, double *dy)
{
    double h = it->t - it->t_old;
    int n = it->prob.n;
    if (h <= 0) {
        memcpy(dy, it->k[0], sizeof(double) * (size_t)n);
        return;
    }
    double s = fmin(fmax((t_out - it->t_old) / h, 0.0), 1.0);
    double d00 = (6 * s * s - 6 * s) / h, d10 = 3 * s * s - 4 * s + 1;
    double d01 = -d00, d11 = 3 * s * s - 2 * s;
    for (int i = 0; i < n; i++)
        dy[i] = d00 * it->y_old[i] + d10 * it->f_old[i] + d01 * it->y[i] + d11 * it->k[0][i];
}

enum { SNAP_SCALARS = 6 };

size_t ode_snapshot_size(const ode_integrator *it) { return SNAP_SCALARS + 4 * (size_t)it->prob.n; }

void ode_snapshot_save(ode_integrator *it, double *buf)
{
    size_t n = (size_t)it->prob.n;
    buf[0] = it->t;
    buf[1] = it->dt;
    buf[2] = it->t_old;
    buf[3] = it->eta;
    buf[4] = it->max_iters;
    buf[5] = it->fsal;
    memcpy(buf + SNAP_SCALARS, it->y, sizeof(double) * n);
    memcpy(buf + SNAP_SCALARS + n, it->y_old, sizeof(double) * n);
    memcpy(buf + SNAP_SCALARS + 2 * n, it->f_old, sizeof(double) * n);
    memcpy(buf + SNAP_SCALARS + 3 * n, it->k[0], sizeof(double) * n);
    it->have_jac = 0;
    it->gdt_factored = 0;
}

void ode_snapshot_load(ode_integrator *it, const double *buf)
{
    size_t n = (size_t)it->prob.n;
    it->t = buf[0];
    it->dt = buf[1];
    it->t_old = buf[2];
    it->eta = buf[3];
    it->max_iters = (int)buf[4];
    it->fsal = (int)buf[5];
    memcpy(it->y, buf + SNAP_SCALARS, sizeof(double) * n);
    memcpy(it->y_old, buf + SNAP_SCALARS + n, sizeof(double) * n);
    memcpy(it->f_old, buf + SNAP_SCALARS + 2 * n, sizeof(double) * n);
    memcpy(it->k[0], buf + SNAP_SCALARS + 3 * n, sizeof(double) * n);
    it->have_jac = 0;
    it->gdt_factored = 0;
}
