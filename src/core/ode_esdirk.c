/* Steps of a stiffly accurate ESDIRK method given by its Butcher table (ode_tableaus.c:
 * ESDIRK3(2)4L[2]SA), adaptive or fixed (see ode.h). */
#include "ode_internal.h"

#include <math.h>
#include <stdio.h>

enum {
    NEWTON_MAXIT = 6,
    JAC_MAX_AGE = 20,   /* steps before a stale Jacobian is refreshed anyway */
    SLOW_ITERS = 2,     /* unless the problem says otherwise, a stage needing more Newton iterations asks for a fresh J: with
                           fast reactions J drifts within a few steps, and an analytic J plus a
                           refactorization costs about one extra iteration (measured) */
};
static const double GDT_SLACK = 0.3;     /* refactor when gamma dt moved by more than this */

/* Makes sure M - gdt J is ready for this step; refreshes J when asked, slow or too old. */
static gel_status prepare_matrix(ode_integrator *it, double gdt, int fresh_jac, gel_error *err)
{
    int slow = it->prob.slow_iters > 0 ? it->prob.slow_iters : SLOW_ITERS;
    int stale = it->jac_age >= JAC_MAX_AGE || (it->jac_age > 0 && it->max_iters > slow);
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

/* Stage predictor: the last step's cubic (its dense output) extrapolated to t + c dt.
 * Measured against Y = z + gdt k[s-1]: Newton iterations -9 % in 1D, -17 % (and Krylov
 * iterations -19 %) in 2D. Returns 0 (use the simple predictor) after a restart, when there
 * is no last step, or when t + c dt lies more than EXTRAPOLATE_MAX last steps beyond it. */
static const double EXTRAPOLATE_MAX = 2.0;

static int extrapolation_weights(const ode_integrator *it, double c, double dt, double w[4])
{
    double h = it->t - it->t_old;
    if (!(h > 0) || c * dt > EXTRAPOLATE_MAX * h)
        return 0;
    double s = 1.0 + c * dt / h, s2 = s * s, s3 = s2 * s;
    w[0] = 2 * s3 - 3 * s2 + 1;
    w[1] = h * (s3 - 2 * s2 + s);
    w[2] = -2 * s3 + 3 * s2;
    w[3] = h * (s3 - s2);
    return 1;
}

/* out = sum_{j < s} c[j] v[j] over components lo .. hi, summed in j's order; one pass per
 * term (the loops vectorize and the sums round exactly as term by term per component). */
static void combine_range(double *out, const double *c, double *const *v, int s, int lo, int hi)
{
    for (int i = lo; i < hi; i++)
        out[i] = c[0] * v[0][i];
    for (int j = 1; j < s; j++)
        for (int i = lo; i < hi; i++)
            out[i] += c[j] * v[j][i];
}

/* The same over all n components, each of nt threads a contiguous share. */
static void combine(double *out, const double *c, double *const *v, int s, int n, int nt)
{
    if (nt > 1)
        ODE_FOR(nt, b, nt, combine_range(out, c, v, s, (int)((long)n * b / nt),
                                         (int)((long)n * (b + 1) / nt)));
    else
        combine_range(out, c, v, s, 0, n);
}

/* The stage's explicit part z = y + dt sum A[s][j] k[j] and the predictor of Y. */
static void stage_start(ode_integrator *it, int s, double dt, double gdt)
{
    const esdirk_table *tab = it->method->tableau;
    int n = it->prob.n, nt = ode_threads(it);
    double w[4], *z = it->z, *Y = it->Y;
    const double *y = it->y, *y_old = it->y_old, *f_old = it->f_old, *k0 = it->k[0];
    combine(z, tab->A[s], it->k, s, n, nt);
    ODE_FOR(nt, i, n, z[i] = y[i] + dt * z[i]);
    if (extrapolation_weights(it, tab->c[s], dt, w)) {
        ODE_FOR(nt, i, n, Y[i] = w[0] * y_old[i] + w[1] * f_old[i] + w[2] * y[i] + w[3] * k0[i]);
    } else {
        const double *kp = it->k[s - 1];
        ODE_FOR(nt, i, n, Y[i] = z[i] + gdt * kp[i]);
    }
}

/* Runs the implicit stages of a step of size dt. Returns 1 if every stage converged. The
 * last stage is the new state (stiffly accurate), k[3] its derivative (FSAL). */
static int run_stages(ode_integrator *it, double dt, gel_error *err, gel_status *st)
{
    const esdirk_table *tab = it->method->tableau;
    int n = it->prob.n;
    double gdt = tab->gamma * dt;
    const ode_newton_sys ns = { .part = ODE_PART_ALL, .lin = &it->prob.lin,
                                .max_iters = NEWTON_MAXIT, .kappa = it->prob.newton_kappa };
    for (int s = 1; s < tab->stages; s++) {
        stage_start(it, s, dt, gdt);
        if (!ode_newton(it, &ns, gdt, err, st))
            return 0;
        /* The stage derivative from the converged Y, not f(Y): f would amplify the Newton
         * residual by the stiff eigenvalues (~1e7 here). */
        double *ks = it->k[s];
        const double *Y = it->Y, *z = it->z;
        ODE_FOR(ode_threads(it), i, n, ks[i] = (Y[i] - z[i]) / gdt);
    }
    return 1;
}

static double error_norm(ode_integrator *it, double dt)
{
    const esdirk_table *tab = it->method->tableau;
    int n = it->prob.n;
    double d[ESDIRK_STAGES];
    for (int j = 0; j < tab->stages; j++)
        d[j] = tab->b[j] - tab->bhat[j];
    int nt = ode_threads(it);
    double *e = it->err;
    combine(e, d, it->k, tab->stages, n, nt);
    ODE_FOR(nt, i, n, e[i] *= dt);
    return ode_error_norm(it, it->err, it->y, it->Y);
}

/* Why the last attempt failed, for the message when the step size collapses. */
typedef enum { FAIL_NONE, FAIL_ERROR_TEST, FAIL_NEWTON, FAIL_NAN, FAIL_RETRY, FAIL_SOLVE } fail_reason;

static gel_status collapsed(const ode_integrator *it, double dt, fail_reason why, gel_error *err)
{
    if (why == FAIL_RETRY)
        return gel_fail(err, GEL_ESTEP, it->t, "%s: the model asks for a step below %.3g "
                        "(floor %.3g)", it->cb_err.msg, dt, it->opts.dt_min);
    if (why == FAIL_NAN)
        return gel_fail(err, GEL_ENAN, it->t, "non-finite values in the state (step %.3g)", dt);
    if (why == FAIL_SOLVE) {  /* err holds the linear solver's last failure (its residual) */
        char msg[sizeof err->msg];
        snprintf(msg, sizeof msg, "%s", err->msg);
        return gel_fail(err, GEL_ESOLVE, it->t, "%s, with every step down to %.3g", msg, dt);
    }
    if (why == FAIL_NEWTON)
        return gel_fail(err, GEL_ENEWTON, it->t,
                        "Newton iteration diverged with a fresh Jacobian down to step %.3g", dt);
    return gel_fail(err, GEL_ESTEP, it->t, "step size collapsed to %.3g (floor %.3g)", dt,
                    it->opts.dt_min);
}

/* A replayed step (ode_set_step_times): Newton to 1e-6 of the tolerance, so that the
 * iteration's stopping point does not make the outputs jump between nearby parameters. */
static const double FROZEN_KAPPA = 1e-6;
enum { FROZEN_MAXIT = 40 };

static gel_status frozen_step(ode_integrator *it, double t_stop, gel_error *err)
{
    const esdirk_table *tab = it->method->tableau;
    size_t k = it->frozen_next;
    while (k < it->n_frozen && it->frozen[k] <= it->t)
        k++;
    it->frozen_next = k;
    double t1 = k < it->n_frozen ? fmin(it->frozen[k], t_stop) : t_stop;
    if (!isfinite(t1))
        return gel_fail(err, GEL_ESTEP, it->t, "the replayed step sequence ends at t = %.9g",
                        it->t);
    double dt = t1 - it->t, gdt = tab->gamma * dt;
    const ode_newton_sys ns = { .part = ODE_PART_ALL, .lin = &it->prob.lin,
                                .max_iters = FROZEN_MAXIT, .kappa = FROZEN_KAPPA };
    gel_status st = GEL_OK;
    for (int fresh = 0; fresh < 2; fresh++) {
        if ((st = prepare_matrix(it, gdt, fresh, err)) != GEL_OK)
            return st;
        it->max_iters = 0;
        int ok = 1;
        for (int s = 1; ok && s < tab->stages; s++) {
            stage_start(it, s, dt, gdt);
            ok = ode_newton(it, &ns, gdt, err, &st);
            for (int i = 0; ok && i < it->prob.n; i++)
                it->k[s][i] = (it->Y[i] - it->z[i]) / gdt;
        }
        if (ok && isfinite(error_norm(it, dt))) {
            ode_accept(it, dt);
            it->t = t1;  /* exactly on the recorded time */
            return GEL_OK;
        }
        if (st < 0)
            return st;
        it->stats->newton_fails++;
    }
    return gel_fail(err, GEL_ENEWTON, it->t, "Newton did not converge on the replayed step "
                    "%.3g", dt);
}

gel_status ode_esdirk_step(ode_integrator *it, double t_stop, gel_error *err)
{
    const esdirk_table *tab = it->method->tableau;
    if (it->frozen)
        return frozen_step(it, t_stop, err);
    double order = tab->embedded_order + 1; /* of the error estimate's leading term */
    gel_status st = GEL_OK;
    int fresh_jac = 0;
    fail_reason why = FAIL_NONE;
    if ((st = ode_start_derivative(it, err)) != GEL_OK)
        return st;
    for (;;) {
        double dt = ode_clamp_step(it, it->dt), left = t_stop - it->t;
        int clipped = dt >= left;
        if (clipped)
            dt = left;
        if (dt < it->opts.dt_min && (!clipped || why != FAIL_NONE))
            return collapsed(it, dt, why, err);
        if ((st = prepare_matrix(it, tab->gamma * dt, fresh_jac, err)) != GEL_OK)
            return st;
        it->max_iters = 0;
        if (!run_stages(it, dt, err, &st)) {
            /* A linear solve that fails (GMRES beyond its cap) with a guessed first step
             * (dt_init = 1 on the film) is a failed attempt, like Newton's: a smaller step
             * conditions the system better. Below the automatic first step it ends the run,
             * as anything else does: a grid whose solves fail at every size would
             * otherwise creep on at tiny steps. */
            if (st == GEL_ESOLVE && dt > it->guess_floor) {
                it->stats->newton_fails++;
                why = FAIL_SOLVE;
                it->dt = dt * 0.25;
                st = GEL_OK;
                continue;
            }
            if (st < 0)
                return st;
            it->stats->newton_fails++;
            if (st == GEL_RETRY) { /* a fresh Jacobian would not help: straight to smaller */
                why = FAIL_RETRY;
                if (it->opts.fixed_dt > 0)
                    return collapsed(it, dt, why, err);
                it->dt = dt * 0.25;
                continue;
            }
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
            it->dt = dt * fmax(0.2, 0.9 * pow(e, -1.0 / order));
            continue;
        }
        ode_accept(it, dt);
        it->guess_floor = INFINITY;  /* the guess is behind: failed solves end the run */
        if (!(it->opts.fixed_dt > 0)) {
            double grow = fmin(why == FAIL_NONE ? 5.0 : 1.0,
                               fmax(0.2, 0.9 * pow(fmax(e, 1e-10), -1.0 / order)));
            /* A step clipped to t_stop says nothing about the size the error allows. */
            it->dt = clipped ? fmax(it->dt, dt * grow) : dt * grow;
        }
        return GEL_OK;
    }
}
