/* The methods that split f into transport (implicit) and reactions (see ode.h).
 *
 * IMEX is SBDF2 (Ascher, Ruuth & Wetton 1995): BDF2 for the transport, the reactions
 * extrapolated from the last two steps, started by one IMEX-Euler step. Chosen over
 * ARS(2,2,2) because it needs one transport solve per step, keeps the same history as BDF2
 * (the last step's end points, so checkpoints need nothing new) and compares directly with
 * fully implicit BDF2: the difference is only where the stiff reactions are evaluated, so
 * its stability limit dt ~ 1/(r phi*) shows what treating them explicitly costs.
 *
 * Strang: reactions over dt/2 (the model's point-wise react_advance), transport over dt by
 * SDIRK2 (Alexander's two-stage, L-stable, stiffly accurate: no explicit stage, so it is safe
 * with a singular M, and one matrix for both stages), reactions over dt/2. */
#include "ode_internal.h"

#include <math.h>
#include <string.h>

gel_status ode_imex_step(ode_integrator *it, double dt, gel_error *err)
{
    int n = it->prob.n;
    double gdt, *ex = it->k[1], *r_old = it->k[2];
    int bdf2 = ode_bdf2_coefficients(it, dt, &gdt);
    gel_status st = ode_eval(it, ODE_PART_REACTION, it->y, ex);
    if (st == GEL_OK && bdf2)
        st = ode_eval(it, ODE_PART_REACTION, it->y_old, r_old);
    if (st != GEL_OK) /* at accepted states: no smaller step helps */
        return ode_callback_error(it, st, GEL_EDOMAIN, err);
    if (bdf2) {
        double w = dt / (it->t - it->t_old);
        for (int i = 0; i < n; i++)
            ex[i] = gdt * ((1 + w) * ex[i] - w * r_old[i]);
    } else {
        memcpy(it->z, it->y, sizeof(double) * (size_t)n);
        gdt = dt;
        for (int i = 0; i < n; i++)
            ex[i] *= dt;
    }
    const ode_newton_sys ns = { .part = ODE_PART_TRANSPORT, .lin = &it->prob.lin_transport,
                                .ex = ex, .max_iters = NEWTON_MAXIT_FIXED, .full = 1 };
    return ode_implicit_solve(it, &ns, it->y, gdt, err);
}

gel_status ode_strang_step(ode_integrator *it, double dt, gel_error *err)
{
    int n = it->prob.n;
    double *y0 = it->k[2], *k = it->k[ESDIRK_STAGES - 1];
    memcpy(y0, it->y, sizeof(double) * (size_t)n);
    gel_status st = it->prob.react_advance(it->prob.ctx, y0, 0.5 * dt, err);
    if (st == GEL_OK)
        st = ode_sdirk2(it, ODE_PART_TRANSPORT, &it->prob.lin_transport, y0, dt, err);
    if (st == GEL_OK)
        st = it->prob.react_advance(it->prob.ctx, it->Y, 0.5 * dt, err);
    if (st != GEL_OK)
        return st;
    /* The derivative at the end for the dense output: transport's plus the reactions' (exact
     * where M = I on the reacting rows, as ode_problem asks). */
    if ((st = ode_eval(it, ODE_PART_REACTION, it->Y, it->resid)) != GEL_OK)
        return ode_callback_error(it, st, GEL_ESTEP, err);
    for (int i = 0; i < n; i++)
        k[i] += it->resid[i];
    return GEL_OK;
}
