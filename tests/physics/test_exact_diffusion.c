/* Pure diffusion (chemistry off: r = 0, nu = 0, uniform bound copper), model.md "Checks that
 * need no paper" and SI Sec. S5: du/dt = d2u/dz2, u(0) = 0, du/dz(1) = c0 = -gamma b0.
 * The discrete solution is compared with the exact series; the measured orders in z (grid
 * halving, tight tolerances) and in t (fixed steps on a fine grid) are printed and asserted. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "support.h"

enum { N_LEVELS = 4 };
static const double PI = 3.14159265358979323846;

static gel_config diffusion_config(int gel_cells, double gel_ratio)
{
    gel_config c;
    gel_config_defaults(&c);
    c.model.r = 0;
    c.model.nu = 0;
    c.front.phi_i = 0;
    c.grid.gel_cells = gel_cells;
    c.grid.gel_ratio = gel_ratio;
    c.grid.sup_cells = 4;
    c.solver.rtol = 1e-11;
    c.solver.atol = 1e-14;
    return c;
}

/* u(z, t) from u(z, 0) = 0: c0 z - 2 c0 sum (-1)^n sin(k z) exp(-k^2 t) / k^2. */
static double series_from_rest(double c0, double z, double t)
{
    double u = c0 * z;
    for (int n = 0; n < 2000; n++) {
        double k = (2 * n + 1) * PI / 2;
        u -= 2 * c0 * ((n % 2) ? -1 : 1) * sin(k * z) * exp(-k * k * t) / (k * k);
    }
    return u;
}

static gel1d *create_or_die(const gel_config *cfg)
{
    gel1d *s;
    gel_error err;
    if (gel1d_create(cfg, &s, &err) != GEL_OK) {
        fprintf(stderr, "%s\n", err.msg);
        exit(1);
    }
    return s;
}

/* Max over the gel nodes of |u - exact| at t, starting from u = 0. */
static double space_error(int cells, double ratio, double t)
{
    gel_config cfg = diffusion_config(cells, ratio);
    gel1d *s = create_or_die(&cfg);
    double c0 = -cfg.model.gamma * 0.5 * cfg.model.phi_star;
    double *u = calloc((size_t)cells, sizeof *u);
    gel_error err;
    if (!u || gel1d_field_set(s, GEL_FIELD_U, u, &err) != GEL_OK || gel1d_advance(s, t, &err) != GEL_OK)
        exit(1);
    gel1d_field_get(s, GEL_FIELD_U, u);
    const gel_grid1d *g = gel1d_grid(s);
    double e = 0;
    for (int j = 0; j < cells; j++)
        e = fmax(e, fabs(u[j] - series_from_rest(c0, g->face[j + 1], t)));
    free(u);
    gel1d_free(&s);
    return e;
}

/* |h - exact| at t = 1 with fixed steps dt from u0 = c0 z + A sin(pi z / 2). */
static double time_error(double dt)
{
    const double A = 0.05, k = PI / 2, t = 1.0;
    gel_config cfg = diffusion_config(400, 1.0);
    cfg.solver.fixed_dt = dt;
    gel1d *s = create_or_die(&cfg);
    double c0 = -cfg.model.gamma * 0.5 * cfg.model.phi_star;
    const gel_grid1d *g = gel1d_grid(s);
    double *u = malloc(sizeof *u * 400);
    gel_error err;
    for (int j = 0; u && j < 400; j++)
        u[j] = c0 * g->face[j + 1] + A * sin(k * g->face[j + 1]);
    if (!u || gel1d_field_set(s, GEL_FIELD_U, u, &err) != GEL_OK || gel1d_advance(s, t, &err) != GEL_OK)
        exit(1);
    gel_outputs o;
    gel1d_outputs_get(s, &o);
    free(u);
    gel1d_free(&s);
    return fabs(o.h - (1 + c0 + A * exp(-k * k * t)));
}

static double min_order(const char *what, const double *e, const double *step)
{
    double worst = INFINITY;
    for (int i = 0; i < N_LEVELS; i++) {
        printf("  %s %-8g error %.3e", what, step[i], e[i]);
        if (i > 0) {
            double p = log(e[i - 1] / e[i]) / log(step[i - 1] / step[i]);
            worst = fmin(worst, p);
            printf("  order %.2f", p);
        }
        printf("\n");
    }
    return worst;
}

int main(void)
{
    double e[N_LEVELS], h[N_LEVELS];
    for (int i = 0; i < N_LEVELS; i++) {
        h[i] = 1.0 / (10 << i);
        e[i] = space_error(10 << i, 1.0, 0.2);
    }
    check(min_order("dz", e, h) >= 1.8, "order in z, uniform gel grid", log2(e[2] / e[3]), ">= 1.8");
    for (int i = 0; i < N_LEVELS; i++)
        e[i] = space_error(10 << i, 3.0, 0.2);
    check(min_order("dz~", e, h) >= 1.8, "order in z, graded gel grid (ratio 3)", log2(e[2] / e[3]), ">= 1.8");
    for (int i = 0; i < N_LEVELS; i++) {
        h[i] = 0.1 / (1 << i);
        e[i] = time_error(h[i]);
    }
    check(min_order("dt", e, h) >= 1.8, "order in t, fixed steps", log2(e[2] / e[3]), ">= 1.8 (method: 3)");
    return checks_result();
}
