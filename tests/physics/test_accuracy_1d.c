/* The shipped 1D presets' grid and tolerances hold max |dh| <= 1e-4 against a converged run
 * (4x the cells, supernatant cell at the gel 4x thinner, tolerances 1000x tighter) on variants
 * of them: the stress moduli, the front's steepness, strength and height. The variants are
 * the ones nearest the bound when the error control saw only the state's RMS norm (chi 3x
 * failed with 1.5e-4, gamma 0.5x and 3x gave 8e-5). usage: test_accuracy_1d STRONG_1D WEAK_1D
 * [all]: the two presets; "all" runs every variant of the list, not only the test's handful,
 * and each also on the weak preset (phi_i: the weak scene's acid in place of its own). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "preset.h"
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

/* A variant of base, or the weak preset itself. */
static gel_config variant_config(const gel_config *base, const gel_config *weak, const variant *v)
{
    gel_config c = v->what == V_WEAK ? *weak : *base;
    switch (v->what) {
    case V_GAMMA: c.model.gamma *= v->value; break;
    case V_CHI: c.model.chi *= v->value; break;
    case V_STEEP: c.front.Gamma = v->value; break;
    case V_PHI: c.front.phi_i = v->value; break;
    case V_FRONT_H: c.front.z0 = 1.0 + v->value / c.model.alpha; break;
    case V_WEAK: break;
    }
    return c;
}

static void check_variant(const gel_config *base, const gel_config *weak, const variant *v,
                          const char *scene)
{
    gel_config c = variant_config(base, weak, v), f = converged_config(&c);
    series s, ref;
    run_series(&c, c.run.t_end, c.run.output_dt, &s);
    run_series(&f, c.run.t_end, c.run.output_dt, &ref);
    char what[80];
    snprintf(what, sizeof what, "%s%s: max |dh| (%ld steps)", scene, v->name, s.stats.steps);
    check(series_max_dh(&s, &ref) <= 1e-4, what, series_max_dh(&s, &ref), "<= 1e-4");
    series_free(&s);
    series_free(&ref);
}

int main(int argc, char **argv)
{
    gel_config strong, weak;
    if (argc < 3) {
        fprintf(stderr, "usage: test_accuracy_1d STRONG_1D WEAK_1D [all]\n");
        return 2;
    }
    preset_error e;
    if (preset_config_load(argv[1], &strong, &e) != IO_OK ||
        preset_config_load(argv[2], &weak, &e) != IO_OK) {
        fprintf(stderr, "%s\n", e.msg);
        return 2;
    }
    int all = argc > 3 && strcmp(argv[3], "all") == 0;
    for (size_t i = 0; i < sizeof variants / sizeof variants[0]; i++)
        if (all || variants[i].in_test)
            check_variant(&strong, &weak, &variants[i], "");
    for (size_t i = 0; all && i < sizeof variants / sizeof variants[0]; i++)
        if (variants[i].what != V_WEAK)
            check_variant(&weak, &weak, &variants[i], "weak_acid_1d, ");
    return checks_result();
}
