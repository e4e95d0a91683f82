/* The shipped 2D preset's grid and tolerances hold max |dh| <= 1e-4 over the whole interface
 * h(x, t), t <= T, against a converged run (2x the Fourier points, 2x the cells, the
 * supernatant cell at the gel 2x thinner, rtol 100x tighter), on the variants of it nearest
 * the bound (docs/benchmarks.md "Speed and accuracy": every variant measured; both peak at t = 0.2-0.45). The converged run's x
 * points include the preset's, so no interpolation enters the error.
 * usage: test_accuracy_2d PRESET [all] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "film_support.h"
#include "preset.h"
#include "support.h"

enum { ROWS = 25 };

enum { V_GAMMA, V_CHI, V_STEEP, V_PHI, V_FRONT_Z0 };

typedef struct {
    const char *name;
    int what;
    double value; /* factor on gamma or chi; Gamma; phi_i; z0 */
    double t_end; /* past the burst: the error peaks at t = 0.2-0.45 */
    int in_test;
} variant;

static const variant variants[] = {
    { "base", V_GAMMA, 1.0, 1.0, 0 },        { "gamma 0.5x", V_GAMMA, 0.5, 1.0, 0 },
    { "gamma 3x", V_GAMMA, 3.0, 0.5, 1 },    { "chi 0.5x", V_CHI, 0.5, 1.0, 0 },
    { "chi 3x", V_CHI, 3.0, 0.5, 1 },        { "Gamma 500", V_STEEP, 500, 1.0, 0 },
    { "phi_i 6e-4", V_PHI, 6e-4, 2.0, 0 },   { "phi_i 6e-5", V_PHI, 6e-5, 3.0, 0 },
    { "front 40 H", V_FRONT_Z0, 1.0835, 2.0, 0 },
};

static gel_config variant_config(const gel_config *base, const variant *v)
{
    gel_config c = *base;
    switch (v->what) {
    case V_GAMMA: c.model.gamma *= v->value; break;
    case V_CHI: c.model.chi *= v->value; break;
    case V_STEEP: c.front.Gamma = v->value; break;
    case V_PHI: c.front.phi_i = v->value; break;
    case V_FRONT_Z0: c.front.z0 = v->value; break;
    }
    return c;
}

static gel_config converged(const gel_config *c)
{
    gel_config f = *c;
    f.grid.nx *= 2;
    f.grid.gel_cells *= 2;
    f.grid.sup_cells *= 2;
    f.grid.sup_first /= 2;
    f.solver.rtol /= 100;
    return f;
}

/* h at every stride-th x point, rows t = T k / ROWS, k = 1..ROWS, into h[ROWS][nx/stride]. */
static void heights(const gel_config *c, double t_end, int stride, double *h)
{
    gel2d *s = film_create_or_die(c);
    int n = c->grid.nx / stride;
    double *row = malloc(sizeof *row * (size_t)c->grid.nx);
    for (int k = 0; k < ROWS; k++) {
        film_advance_or_die(s, t_end * (k + 1) / ROWS);
        gel2d_height_profile(s, row);
        for (int j = 0; j < n; j++)
            h[k * n + j] = row[j * stride];
    }
    free(row);
    gel2d_free(&s);
}

static void check_variant(const gel_config *base, const variant *v)
{
    gel_config c = variant_config(base, v), f = converged(&c);
    int n = c.grid.nx;
    double *a = malloc(sizeof *a * ROWS * (size_t)n), *b = malloc(sizeof *b * ROWS * (size_t)n);
    heights(&c, v->t_end, 1, a);
    heights(&f, v->t_end, 2, b);
    double worst = 0;
    for (int i = 0; i < ROWS * n; i++)
        worst = fmax(worst, fabs(a[i] - b[i]));
    char what[96];
    snprintf(what, sizeof what, "%s: max |dh| over x and t <= %g", v->name, v->t_end);
    check(worst <= 1e-4, what, worst, "<= 1e-4");
    free(a);
    free(b);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: test_accuracy_2d PRESET [all]\n");
        return 2;
    }
    gel_config base;
    preset_error e;
    if (preset_config_load(argv[1], &base, &e) != IO_OK) {
        fprintf(stderr, "%s\n", e.msg);
        return 2;
    }
    int all = argc > 2 && strcmp(argv[2], "all") == 0;
    for (size_t i = 0; i < sizeof variants / sizeof variants[0]; i++)
        if (all || variants[i].in_test)
            check_variant(&base, &variants[i]);
    return checks_result();
}
