/* Fixed-step BDF1, BDF2, Crank-Nicolson and forward Euler (see ode.h). Each implicit step
 * solves M (Y - z) = gdt f(Y) by full Newton (ode_implicit_solve) and takes (Y - z) / gdt as the derivative at the new point, which
 * satisfies M y' = f(Y) also in algebraic rows, for the Hermite dense output. */
#include "ode_internal.h"

#include <math.h>
#include <string.h>

static const double BDF2_MAX_RATIO = 2.0; /* beyond (zero-stability: 1 + sqrt 2), BDF1 */

gel_status ode_implicit_solve(ode_integrator *it, const ode_newton_sys *ns, const double *y_setup,
                              double gdt, gel_error *err)
{
    int n = it->prob.n;
    double *k = it->k[ESDIRK_STAGES - 1];
    gel_status st = GEL_OK;
    if (y_setup) {
        if ((st = ns->lin->setup(ns->lin->ctx, y_setup, 1, gdt, it->stats, err)) != GEL_OK)
            return st;
        it->have_jac = 1;
        it->jac_age = 0;
        it->gdt_factored = gdt;
    }
    for (int i = 0; i < n; i++)
        it->Y[i] = it->z[i] + gdt * it->k[0][i];
    if (!ode_newton(it, ns, gdt, err, &st)) {
        if (st == GEL_RETRY)
            return ode_callback_error(it, st, GEL_ESTEP, err);
        if (st != GEL_OK)
            return st;
        it->stats->newton_fails++;
        return gel_fail(err, GEL_ENEWTON, it->t, "%s: Newton did not converge (gamma dt = %.3g)",
                        ode_method_name(it->opts.method), gdt);
    }
    for (int i = 0; i < n; i++)
        k[i] = (it->Y[i] - it->z[i]) / gdt;
    return GEL_OK;
}

static const double SDIRK2_GAMMA = 0.29289321881345247560; /* 1 - 1/sqrt 2 */

gel_status ode_sdirk2(ode_integrator *it, int part, const ode_linsys *lin, const double *y0,
                      double dt, gel_error *err)
{
    int n = it->prob.n;
    double gdt = SDIRK2_GAMMA * dt, *k1 = it->k[1], *k = it->k[ESDIRK_STAGES - 1];
    const ode_newton_sys ns = { .part = part, .lin = lin, .max_iters = NEWTON_MAXIT_FIXED,
                                .full = 1 };
    memcpy(it->z, y0, sizeof(double) * (size_t)n);
    gel_status st = ode_implicit_solve(it, &ns, y0, gdt, err);
    if (st != GEL_OK)
        return st;
    memcpy(k1, k, sizeof(double) * (size_t)n);
    for (int i = 0; i < n; i++)
        it->z[i] = y0[i] + (1 - SDIRK2_GAMMA) * dt * k1[i];
    return ode_implicit_solve(it, &ns, NULL, gdt, err);
}

/* Variable-step BDF2 with w = dt / previous step. */
int ode_bdf2_coefficients(const ode_integrator *it, double dt, double *gdt)
{
    double h_prev = it->t - it->t_old, w = h_prev > 0 ? dt / h_prev : 0;
    if (!(h_prev > 0) || w > BDF2_MAX_RATIO)
        return 0;
    double a = (1 + w) * (1 + w) / (1 + 2 * w), b = w * w / (1 + 2 * w);
    for (int i = 0; i < it->prob.n; i++)
        it->z[i] = a * it->y[i] - b * it->y_old[i];
    *gdt = dt * (1 + w) / (1 + 2 * w);
    return 1;
}

/* BDF2 starts (after a restart) with one SDIRK2 step: second order, L-stable and safe with
 * a singular M, so the start costs no accuracy (a BDF1 start would, before the asymptotic
 * range, on fast transients). */
static gel_status bdf_step(ode_integrator *it, double dt, int order, gel_error *err)
{
    const ode_newton_sys ns = { .part = ODE_PART_ALL, .lin = &it->prob.lin,
                                .max_iters = NEWTON_MAXIT_FIXED, .full = 1 };
    double gdt = dt;
    if (order == 2 && !ode_bdf2_coefficients(it, dt, &gdt))
        return ode_sdirk2(it, ODE_PART_ALL, &it->prob.lin, it->y, dt, err);
    if (order < 2)
        memcpy(it->z, it->y, sizeof(double) * (size_t)it->prob.n);
    return ode_implicit_solve(it, &ns, it->y, gdt, err);
}

gel_status ode_bdf1_step(ode_integrator *it, double dt, gel_error *err)
{
    return bdf_step(it, dt, 1, err);
}

gel_status ode_bdf2_step(ode_integrator *it, double dt, gel_error *err)
{
    return bdf_step(it, dt, 2, err);
}

/* Trapezoidal rule M (Y - y - dt/2 y') = dt/2 f(Y), y' the derivative kept from the last
 * step (M y' = f(y)). With a singular M its algebraic rows read 0 = f(Y): the constraint
 * holds at every step's end instead of being averaged, (f(Y) + f(y))/2 = 0, which would
 * only be marginally stable. Just after a restart y' is f(y), not a solution of M y' = f(y),
 * so a DAE starts with one SDIRK2 step; an ODE starts with plain CN. */
gel_status ode_cn_step(ode_integrator *it, double dt, gel_error *err)
{
    if (it->prob.mass && !(it->t > it->t_old))
        return ode_sdirk2(it, ODE_PART_ALL, &it->prob.lin, it->y, dt, err);
    const ode_newton_sys ns = { .part = ODE_PART_ALL, .lin = &it->prob.lin,
                                .max_iters = NEWTON_MAXIT_FIXED, .full = 1 };
    double gdt = 0.5 * dt;
    for (int i = 0; i < it->prob.n; i++)
        it->z[i] = it->y[i] + gdt * it->k[0][i];
    return ode_implicit_solve(it, &ns, it->y, gdt, err);
}

/* y + dt f(y) (M = I, checked at creation); a non-finite state is the blow-up beyond the
 * stability limit, reported with the time it happened. */
gel_status ode_euler_step(ode_integrator *it, double dt, gel_error *err)
{
    int n = it->prob.n, finite = 1;
    for (int i = 0; i < n; i++) {
        it->Y[i] = it->y[i] + dt * it->k[0][i];
        finite &= isfinite(it->Y[i]);
    }
    gel_status st = finite ? ode_eval(it, ODE_PART_ALL, it->Y, it->k[ESDIRK_STAGES - 1]) : GEL_OK;
    if (st != GEL_OK)
        return ode_callback_error(it, st, GEL_ESTEP, err);
    for (int i = 0; finite && i < n; i++)
        finite &= isfinite(it->k[ESDIRK_STAGES - 1][i]);
    if (!finite)
        return gel_fail(err, GEL_ENAN, it->t + dt,
                        "forward Euler diverged (non-finite state): dt = %.3g is beyond its "
                        "stability limit 2/|lambda_max|", dt);
    return GEL_OK;
}
