#include "run_model.h"

#include <string.h>

unsigned run_shows_csv(const gel_config *c)
{
    (void)c;
    /* h, bound_cu, bound_acid, c_interface, p_avg, h_max, x_h_max, qz_interface */
    return GEL_SHOWS_H | GEL_SHOWS_B | GEL_SHOWS_SPECIES | GEL_SHOWS_P | GEL_SHOWS_FLOW;
}

unsigned run_shows_profiles(const gel_config *c)
{
    (void)c;
    return GEL_SHOWS_H | GEL_SHOWS_B | GEL_SHOWS_FLOW; /* h, the integrals, V at the surface */
}

unsigned run_shows_vtk(const gel_config *c)
{
    (void)c;
    return GEL_SHOWS_ALL;
}

unsigned run_shows_summary(const gel_config *c)
{
    (void)c;
    /* peaks, release times, the hysteresis work (p_avg), the flow reversal, the fronts */
    return GEL_SHOWS_H | GEL_SHOWS_B | GEL_SHOWS_P | GEL_SHOWS_FLOW;
}

static unsigned field_kind(int field)
{
    switch (field) {
    case GEL_RFIELD_B: return GEL_SHOWS_B;
    case GEL_RFIELD_C:
    case GEL_RFIELD_A: return GEL_SHOWS_SPECIES;
    case GEL_RFIELD_SPEED: return GEL_SHOWS_FLOW;
    default: return GEL_SHOWS_P;
    }
}

unsigned run_shows_frames(const gel_config *c)
{
    const gel_render_opts *r = &c->render;
    /* the deformed mesh and the streamlines, whatever the colours show */
    return GEL_SHOWS_H | GEL_SHOWS_U | GEL_SHOWS_FLOW | field_kind(r->gel_field) |
           field_kind(r->sup_field);
}

void run_choose_model(preset *p, const gel_shown *shown, int n, gel_model_choice *choice,
                      char *desc, size_t size)
{
    gel_model_resolve(&p->cfg, shown, n, choice);
    gel_model_describe(&p->cfg, choice, desc, size);
}

void run_model_print(const gel_config *cfg, const gel_model_choice *choice, const char *desc,
                     FILE *report, FILE *warn, const char *prefix)
{
    if (cfg->dimension != 2)
        return;
    if (report)
        fprintf(report, "%smodel: %s\n", prefix, desc);
    for (int i = 0; warn && i < choice->n_warnings; i++)
        fprintf(warn, "%swarning: %s\n", prefix, choice->warning[i]);
}
