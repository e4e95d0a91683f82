/* The default grid and tolerances hold max |dh| <= 1e-4 against a converged run (4x the
 * cells, supernatant cell at the gel 4x thinner, tolerances 1000x tighter) on variants of the
 * shipped 1D presets: the stress moduli, the front's steepness, strength and height. The
 * variants are the ones nearest the bound when the error control saw only the state's RMS
 * norm (chi 3x failed with 1.5e-4, gamma 0.5x and 3x gave 8e-5). usage: test_accuracy_1d
 * [all]: "all" runs every variant of the list, not only the test's handful. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "support.h"

enum { V_GAMMA, V_CHI, V_STEEP, V_PHI, V_FRONT_H, V_WEAK };

typedef struct {
    const char *name;
    int what;
    double value; /* factor on gamma or chi; Gamma; phi_i; front height in H */
    int in_test;
} variant;

static const variant variants[] = {
    { "base", V_GAMMA, 1.0, 0 },       { "gamma 0.5x", V_GAMMA, 0.5, 1 },
    { "gamma 3x", V_GAMMA, 3.0, 0 },   { "chi 0.5x", V_CHI, 0.5, 0 },
    { "chi 3x", V_CHI, 3.0, 1 },       { "Gamma 500", V_STEEP, 500, 0 },
    { "Gamma 8000", V_STEEP, 8000, 0 }, { "phi_i 6e-5", V_PHI, 6e-5, 0 },
    { "phi_i 6e-4", V_PHI, 6e-4, 0 },  { "front 7 H", V_FRONT_H, 7, 0 },
    { "front 40 H", V_FRONT_H, 40, 1 }, { "weak_acid_1d", V_WEAK, 0, 0 },
};

static gel_config variant_config(const variant *v)
{
    gel_config c;
    gel_config_defaults(&c);
    switch (v->what) {
    case V_GAMMA: c.model.gamma *= v->value; break;
    case V_CHI: c.model.chi *= v->value; break;
    case V_STEEP: c.front.Gamma = v->value; break;
    case V_PHI: c.front.phi_i = v->value; break;
    case V_FRONT_H: c.front.z0 = 1.0 + v->value / c.model.alpha; break;
    case V_WEAK:
        c.front.phi_i = 6e-5;
        c.event.time = 8.4;
        c.event.phi_i = 3e-4;
        break;
    }
    return c;
}

static void check_variant(const variant *v)
{
    gel_config c = variant_config(v), f = converged_config(&c);
    double t_end = v->what == V_WEAK ? 24.0 : 12.0;
    series s, ref;
    run_series(&c, t_end, 0.01, &s);
    run_series(&f, t_end, 0.01, &ref);
    char what[80];
    snprintf(what, sizeof what, "%s: max |dh| (%ld steps)", v->name, s.stats.steps);
    check(series_max_dh(&s, &ref) <= 1e-4, what, series_max_dh(&s, &ref), "<= 1e-4");
    series_free(&s);
    series_free(&ref);
}

int main(int argc, char **argv)
{
    int all = argc > 1 && strcmp(argv[1], "all") == 0;
    for (size_t i = 0; i < sizeof variants / sizeof variants[0]; i++)
        if (all || variants[i].in_test)
            check_variant(&variants[i]);
    return checks_result();
}
