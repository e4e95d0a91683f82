/* Convergence of the strong-acid 2D scene in Fourier modes (spectral: the error must fall much
 * faster than any low order), in z (second order) and in time (the method's order), on the
 * gel height h(x, t) at 32 common points over 0 < t <= 0.6, the burst. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "film_support.h"
#include "support.h"

enum { PTS = 32, ROWS = 12 };

static void heights(const gel_config *cfg, double *H)
{
    gel2d *s = film_create_or_die(cfg);
    int nx = cfg->grid.nx;
    double *h = malloc(sizeof *h * (size_t)nx);
    if (!h)
        exit(1);
    for (int k = 0; k < ROWS; k++) {
        film_advance_or_die(s, 0.05 * (k + 1));
        gel2d_height_profile(s, h);
        for (int j = 0; j < PTS; j++)
            H[k * PTS + j] = h[j * (nx / PTS)];
    }
    free(h);
    gel2d_free(&s);
}

static double max_diff(const double *a, const double *b)
{
    double m = 0;
    for (int i = 0; i < PTS * ROWS; i++)
        m = fmax(m, fabs(a[i] - b[i]));
    return m;
}

static void modes(void)
{
    static double H[3][PTS * ROWS];
    /* Below nx = 64 the initial front (0.1 H thick, slanted) is not resolved and the
     * convergence is still pre-asymptotic; the default tolerances' time error (~1e-5) stays
     * below the differences measured here. */
    for (int l = 0; l < 3; l++) {
        gel_config c = film_strong(64 << l);
        heights(&c, H[l]);
    }
    double d1 = max_diff(H[0], H[1]), d2 = max_diff(H[1], H[2]);
    printf("  nx 64 -> 128: %.3e, 128 -> 256: %.3e, ratio %.1f\n", d1, d2, d1 / d2);
    check(d1 / d2 > 8, "mode refinement: error ratio per doubling", d1 / d2, "> 8 (beyond 3rd order)");
    check(d2 < 3e-4, "nx 128 -> 256 difference (the default nx is 128)", d2, "< 3e-4");
}

static void z_grid(void)
{
    static double H[3][PTS * ROWS];
    for (int l = 0; l < 3; l++) {
        gel_config c = film_strong(32);
        c.grid.gel_cells = 18 << l;
        c.grid.sup_cells = 45 << l;
        c.grid.sup_first = 0.4 / (1 << l);
        c.solver.rtol = 1e-6;
        c.solver.atol = 1e-10;
        heights(&c, H[l]);
    }
    double d1 = max_diff(H[0], H[1]), d2 = max_diff(H[1], H[2]);
    printf("  z cells x2: %.3e, x4: %.3e, order %.2f\n", d1, d2, log2(d1 / d2));
    check(log2(d1 / d2) > 1.7, "z refinement: observed order", log2(d1 / d2), "> 1.7");
}

/* The integrator's order on the 2D DAE (momentum algebraic): fixed steps against a run with
 * tight tolerances, on the burst (0 < t <= 0.6) at a coarse nx. */
static void time_steps(void)
{
    static double ref[PTS * ROWS], H[3][PTS * ROWS];
    gel_config c = film_strong(32);
    c.solver.rtol = 1e-9;
    c.solver.atol = 1e-13;
    heights(&c, ref);
    double e[3];
    for (int l = 0; l < 3; l++) {
        gel_config f = film_strong(32);
        f.solver.fixed_dt = 0.01 / (1 << l);
        heights(&f, H[l]);
        e[l] = max_diff(H[l], ref);
    }
    printf("  fixed dt 0.01, 0.005, 0.0025: errors %.3e %.3e %.3e, orders %.2f %.2f\n", e[0], e[1], e[2],
           log2(e[0] / e[1]), log2(e[1] / e[2]));
    check(log2(e[1] / e[2]) >= 1.8, "time order on the 2D film (ESDIRK3(2), a DAE)", log2(e[1] / e[2]), ">= 1.8");
}

int main(void)
{
    modes();
    z_grid();
    time_steps();
    return checks_result();
}
