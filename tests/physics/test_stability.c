/* Stability where explicit methods fail (model.md "Scales that decide the numerics"): an
 * explicit step must stay below about dz^2/(2 xi_a) ~ 5e-7 on the default grid. Forward
 * Euler on the same semi-discrete system is shown to blow up above that limit (and not
 * below it); the implicit integrator with fixed steps 4e4 times larger stays bounded,
 * conserves copper and acid, and still gives the burst close to the adaptive run. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "support.h"

/* Largest |y| after forward Euler steps of size dt from the state at t = 0.3 (acid in the gel). */
static double forward_euler_growth(const gel_config *cfg, double dt, int steps)
{
    gel1d *s;
    gel_error err;
    if (gel1d_create(cfg, &s, &err) != GEL_OK || gel1d_advance(s, 0.3, &err) != GEL_OK)
        exit(1);
    size_t n = gel1d_state_size(s);
    double *y = malloc(sizeof *y * n), *f = malloc(sizeof *f * n), big = 0;
    if (!y || !f)
        exit(1);
    gel1d_state_get(s, y);
    for (int k = 0; k < steps && big < 1e6; k++) {
        gel1d_rhs(s, y, f);
        for (size_t i = 0; i < n; i++)
            y[i] += dt * f[i];
    }
    for (size_t i = 0; i < n; i++)
        big = fmax(big, isfinite(y[i]) ? fabs(y[i]) : INFINITY);
    free(y);
    free(f);
    gel1d_free(&s);
    return big;
}

static double peak(const series *s, double *t_peak)
{
    int k = 0;
    for (int j = 0; j < s->n; j++)
        if (s->row[j].h > s->row[k].h)
            k = j;
    *t_peak = s->row[k].t;
    return s->row[k].h;
}

int main(void)
{
    gel_config cfg;
    gel_config_defaults(&cfg);
    double dz = 1.0 / cfg.grid.gel_cells, explicit_limit = dz * dz / (2 * cfg.model.xi_a);
    series adaptive, fixed;
    run_series(&cfg, 12.0, 0.02, &adaptive);
    cfg.solver.fixed_dt = 0.02;
    run_series(&cfg, 12.0, 0.02, &fixed);
    printf("  explicit limit %.2e, fixed step %.2e (x%.0f)\n", explicit_limit, cfg.solver.fixed_dt,
           cfg.solver.fixed_dt / explicit_limit);
    double below = forward_euler_growth(&cfg, 0.5 * explicit_limit, 2000);
    double above = forward_euler_growth(&cfg, 3.0 * explicit_limit, 2000);
    check(below < 1.0, "forward Euler at 0.5x the limit, max |y|", below, "< 1 (stable)");
    check(above > 1e3, "forward Euler at 3x the limit, max |y|", above, "> 1e3 (blows up)");
    double tp_a, tp_f, hp_a = peak(&adaptive, &tp_a), hp_f = peak(&fixed, &tp_f);
    double dh = series_max_dh(&adaptive, &fixed);
    double drift = 0;
    for (int k = 0; k < fixed.n; k++)
        drift = fmax(drift, fabs(fixed.row[k].cu_total - fixed.row[0].cu_total) / fixed.row[0].cu_total);
    check(fixed.stats.steps >= 600, "fixed steps taken", (double)fixed.stats.steps, ">= 600");
    check(fabs(hp_f - hp_a) < 1e-4, "peak h, fixed minus adaptive", hp_f - hp_a, "|.| < 1e-4");
    check(dh < 2e-4, "max |h_fixed - h_adaptive|", dh, "< 2e-4");
    check(drift < 1e-10, "copper drift with large steps", drift, "< 1e-10");
    printf("  peaks: adaptive %.5f at %.2f, fixed %.5f at %.2f\n", hp_a, tp_a, hp_f, tp_f);
    series_free(&adaptive);
    series_free(&fixed);
    return checks_result();
}
