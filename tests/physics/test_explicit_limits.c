/* The predicted explicit limits (explicit_limits.h) against their closed forms on the
 * default grid, in 1D and 2D; and the default scheme at 100 times the explicit-reaction
 * scheme's measured limit: stable and accurate (the stability map's claim, model.md "Scales
 * that decide the numerics"). The explicit schemes' failures are checked through the
 * command line (tests/stability.sh). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "gel2d.h"
#include "support.h"

/* Largest stable solver.fixed_dt of IMEX (reactions explicit) on strong_acid_1d, measured by
 * bisection to 2 %: 6.6e-3, 2.96 / (r phi*). */
static const double IMEX_LIMIT = 6.6e-3;

static void check_limits(void)
{
    gel_config cfg;
    gel_config_defaults(&cfg);
    gel1d *col;
    gel_error err;
    if (gel1d_create(&cfg, &col, &err) != GEL_OK)
        exit(1);
    gel_explicit_limits lim;
    gel1d_explicit_limits(col, &lim);
    double dz = 1.0 / cfg.grid.gel_cells, diff = dz * dz / (2 * cfg.model.xi_a);
    double react = 1.0 / (cfg.model.r * cfg.model.phi_star);
    printf("  1D: diffusion %.4e (dz^2/2xi_a %.4e), reactions %.4e (1/(r phi*) %.4e)\n",
           lim.diffusion, diff, lim.reaction, react);
    check(fabs(lim.diffusion / diff - 1) < 1e-12, "1D diffusion limit / (dz^2/2xi_a) - 1",
          lim.diffusion / diff - 1, "|.| < 1e-12");
    check(fabs(lim.reaction / react - 1) < 1e-12, "1D reaction time * r phi* - 1",
          lim.reaction / react - 1, "|.| < 1e-12");
    gel1d_free(&col);
    cfg.dimension = 2;
    cfg.grid.nx = 16;
    gel2d *film;
    if (gel2d_create(&cfg, &film, &err) != GEL_OK)
        exit(1);
    gel_explicit_limits lim2;
    gel2d_explicit_limits(film, &lim2);
    double k = 2 * 3.14159265358979 * (cfg.grid.nx / 2 - 1) / cfg.model.Lambda;
    double diff2 = 1.0 / (1.0 / diff + 0.5 * cfg.model.xi_a * k * k);
    check(fabs(lim2.diffusion / diff2 - 1) < 1e-9, "2D diffusion limit with k_max - 1",
          lim2.diffusion / diff2 - 1, "|.| < 1e-9");
    check(fabs(lim2.reaction / react - 1) < 1e-12, "2D reaction time * r phi* - 1",
          lim2.reaction / react - 1, "|.| < 1e-12");
    gel2d_free(&film);
}

/* Adaptive ESDIRK with steps up to 100x the explicit-reaction limit against a tight run:
 * measured max |dh| 2.1e-5, copper conserved. */
static void check_default_at_100x(void)
{
    gel_config cfg;
    gel_config_defaults(&cfg);
    series big, tight;
    cfg.solver.dt_max = 100 * IMEX_LIMIT;
    run_series(&cfg, 12.0, 0.01, &big);
    gel_config_defaults(&cfg);
    cfg.solver.rtol = 1e-9;
    cfg.solver.atol = 1e-13;
    run_series(&cfg, 12.0, 0.01, &tight);
    double dh = series_max_dh(&big, &tight), drift = 0;
    for (int k = 0; k < big.n; k++)
        drift = fmax(drift, fabs(big.row[k].cu_total / big.row[0].cu_total - 1));
    printf("  dt_max = %.3g: %ld steps, max |dh| %.3e\n", 100 * IMEX_LIMIT, big.stats.steps, dh);
    check(dh < 1e-4, "max |h - h_tight| at dt_max = 100x the IMEX limit", dh, "< 1e-4");
    check(drift < 1e-10, "copper drift", drift, "< 1e-10");
    series_free(&big);
    series_free(&tight);
}

int main(void)
{
    check_limits();
    check_default_at_100x();
    return checks_result();
}
