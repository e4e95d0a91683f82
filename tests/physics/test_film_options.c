/* The 2D film's model options (docs/validation.md "The model each scene needs"): their keys parse and
 * range-check; the reduced film (model.lateral_mechanics = 0) stays near the full model on
 * the strong scene and is the full model (and the 1D column) for a uniform front; dropping
 * advection changes h by little; computing the flow every step changes nothing without
 * advection. The two readings of docs/fig3_timing.md: acid.zeta_length = alpha is its default
 * exactly, and with model.interface_pressure = 1 a uniform-front film is still the column.
 * Small grids and short runs: the README's numbers come from model_effects. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "film_support.h"
#include "support.h"

enum { ROWS = 10 };
static const double DT = 0.05; /* t <= 0.5 */

/* h(x, t) at every x of nx, every DT up to ROWS DT. */
static double *film_heights(const gel_config *cfg)
{
    int nx = cfg->grid.nx;
    double *h = malloc(sizeof(double) * (size_t)(ROWS * nx));
    if (!h)
        exit(1);
    gel2d *s = film_create_or_die(cfg);
    for (int k = 0; k < ROWS; k++) {
        film_advance_or_die(s, DT * (k + 1));
        gel2d_height_profile(s, h + (size_t)k * nx);
    }
    gel2d_free(&s);
    return h;
}

static double max_diff(const double *a, const double *b, int n)
{
    double d = 0;
    for (int i = 0; i < n; i++)
        d = fmax(d, fabs(a[i] - b[i]));
    return d;
}

static double option_effect(gel_config a, gel_config b)
{
    double *ha = film_heights(&a), *hb = film_heights(&b);
    double d = max_diff(ha, hb, ROWS * a.grid.nx);
    free(ha);
    free(hb);
    return d;
}

static void check_keys(void)
{
    const char *keys[] = { "model.advection", "model.lateral_mechanics", "solver.flow_every_step",
                           "model.interface_pressure", "solver.mirror" };
    for (int i = 0; i < 5; i++) {
        const gel_param_desc *d = gel_core_param_find(keys[i]);
        gel_config c;
        gel_error err;
        gel_config_defaults(&c);
        check(d != NULL, keys[i], d ? 1 : 0, "in the parameter table");
        if (!d)
            continue;
        int model = i < 2;  /* the model options also take -1: auto (model_choice.h) */
        int ok = gel_param_set(&c, d, 0, &err) == GEL_OK && gel_param_get(&c, d) == 0 &&
                 gel_param_set(&c, d, 1, &err) == GEL_OK && gel_param_get(&c, d) == 1;
        int lowest = model ? -2 : -1;
        ok = ok && (!model || (gel_param_set(&c, d, -1, &err) == GEL_OK &&
                               gel_param_set(&c, d, 1, &err) == GEL_OK));
        int rejects = gel_param_set(&c, d, 2, &err) != GEL_OK && gel_param_set(&c, d, lowest, &err) != GEL_OK &&
                      gel_param_set(&c, d, 0.5, &err) != GEL_OK && gel_param_get(&c, d) == 1;
        check(ok && rejects, keys[i], ok + rejects,
              "== 2 (takes 0 and 1, the model options -1; rejects 2, -1 or -2, 0.5)");
    }
}

static void check_reduced_film(void)
{
    gel_config full = film_strong(16), reduced = full;
    reduced.model.lateral_mechanics = 0;
    double d = option_effect(full, reduced);
    printf("reduced film against the full model, strong scene, nx = 16, t <= 0.5: max |dh| = %.3g\n", d);
    check(d > 1e-9 && d <= 1e-4, "reduced film: max |dh| against the full model", d, "in (1e-9, 1e-4]");
}

/* A uniform front excites only the mean mode, where the reduced film's equations are the
 * full model's: the same film, and the 1D column, to the integrator's error (the reduced
 * film has no U, so its error norm averages over fewer unknowns and its steps differ). */
static void check_reduced_uniform(void)
{
    gel_config full = film_strong(8);
    full.front.dip_depth = 0;
    gel_config reduced = full, col = full;
    reduced.model.lateral_mechanics = 0;
    col.dimension = 1;
    double same = option_effect(full, reduced);
    printf("uniform front, nx = 8, t <= 0.5: reduced against full film max |dh| = %.3g\n", same);
    check(same <= 1e-5, "uniform front: reduced against full film", same, "<= 1e-5");
    double *h2 = film_heights(&reduced), d = 0;
    gel1d *c;
    gel_error err;
    if (gel1d_create(&col, &c, &err) != GEL_OK)
        exit(1);
    for (int k = 0; k < ROWS; k++) {
        gel_outputs o;
        if (gel1d_advance(c, DT * (k + 1), &err) != GEL_OK)
            exit(1);
        gel1d_outputs_get(c, &o);
        for (int x = 0; x < full.grid.nx; x++)
            d = fmax(d, fabs(o.h - h2[k * full.grid.nx + x]));
    }
    check(d <= 1e-5, "uniform front: max |h_reduced - h_1D|", d, "<= 1e-5");
    gel1d_free(&c);
    free(h2);
}

/* The reduced film carries no U: one unknown fewer per gel cell than the full film. */
static void check_reduced_unknowns(void)
{
    gel_config full = film_strong(8), reduced = full;
    reduced.model.lateral_mechanics = 0;
    gel2d *f, *r;
    gel_error err;
    if (gel2d_create(&full, &f, &err) != GEL_OK || gel2d_create(&reduced, &r, &err) != GEL_OK)
        exit(1);
    int fewer = gel2d_block_size(f) - gel2d_block_size(r);
    check(fewer == full.grid.gel_cells, "reduced film: unknowns fewer per mode part", fewer,
          "== grid.gel_cells (no U)");
    check(gel2d_block_index(r, GEL2D_UX, 0) == -1 && gel2d_block_index(f, GEL2D_UX, 0) >= 0,
          "reduced film: index of U", gel2d_block_index(r, GEL2D_UX, 0), "== -1 (full: >= 0)");
    gel2d_free(&f);
    gel2d_free(&r);
}

/* The mirror-symmetric film (solver.mirror = 1, the default) keeps the real part of each
 * mode, half the unknowns, and is the film with both parts to rounding: with the full and
 * the reduced mechanics, and with advection (an odd velocity carrying even fields). */
static void check_mirror(void)
{
    const char *name[] = { "full", "reduced", "full, advection on" };
    for (int v = 0; v < 3; v++) {
        gel_config both = film_strong(16);
        both.model.lateral_mechanics = v != 1;
        both.model.advection = v == 2;
        both.solver.mirror = 0;
        gel_config half = both;
        half.solver.mirror = 1;
        double d = option_effect(both, half);
        printf("mirror-symmetric film (%s) against both parts, nx = 16, t <= 0.5: max |dh| = %.3g\n",
               name[v], d);
        check(d <= 1e-10, "mirror-symmetric film: max |dh| against both parts", d, "<= 1e-10");
    }
    gel_config both = film_strong(8), half = both;
    both.solver.mirror = 0;
    half.solver.mirror = 1;
    gel2d *b, *h;
    gel_error err;
    if (gel2d_create(&both, &b, &err) != GEL_OK || gel2d_create(&half, &h, &err) != GEL_OK)
        exit(1);
    int nb = gel2d_driver(b)->n, nh = gel2d_driver(h)->n;
    check(2 * nh == nb, "mirror-symmetric film: unknowns, twice", 2 * nh, "== both parts'");
    gel2d_free(&b);
    gel2d_free(&h);
}

static void check_advection(void)
{
    gel_config on = film_strong(16), off = on;
    off.model.advection = 0;
    double d = option_effect(on, off);
    printf("advection off, strong scene, nx = 16, t <= 0.5: max |dh| = %.3g\n", d);
    check(d > 0 && d <= 1e-5, "advection off: max |dh|", d, "in (0, 1e-5]");
    gel_config every = off;
    every.solver.flow_every_step = 1;
    double same = option_effect(off, every);
    check(same == 0, "no advection: flow every step against lazily", same, "== 0");
}

/* max |h_film - h_1D| over x and the rows, the film's front uniform. */
static double uniform_against_column(gel_config film)
{
    gel_config col = film;
    col.dimension = 1;
    double *h2 = film_heights(&film), d = 0;
    gel1d *c;
    gel_error err;
    if (gel1d_create(&col, &c, &err) != GEL_OK)
        exit(1);
    for (int k = 0; k < ROWS; k++) {
        gel_outputs o;
        if (gel1d_advance(c, DT * (k + 1), &err) != GEL_OK)
            exit(1);
        gel1d_outputs_get(c, &o);
        for (int x = 0; x < film.grid.nx; x++)
            d = fmax(d, fabs(o.h - h2[k * film.grid.nx + x]));
    }
    gel1d_free(&c);
    free(h2);
    return d;
}

static void check_fig3_options(void)
{
    gel_config base = film_strong(8), alpha = base;
    alpha.front.zeta_length = alpha.model.alpha;
    double same = option_effect(base, alpha);
    check(same == 0, "acid.zeta_length = model.alpha against 0", same, "== 0");
    gel_config flat = base;
    flat.front.dip_depth = 0;
    flat.model.interface_pressure = 1;
    double d = uniform_against_column(flat);
    printf("p'(1) = 0, uniform front, nx = 8, t <= 0.5: max |h_film - h_1D| = %.3g\n", d);
    check(d <= 1e-5, "p'(1) = 0, uniform front: max |h_film - h_1D|", d, "<= 1e-5");
}

int main(void)
{
    check_keys();
    check_reduced_film();
    check_reduced_uniform();
    check_reduced_unknowns();
    check_mirror();
    check_advection();
    check_fig3_options();
    return checks_result();
}
