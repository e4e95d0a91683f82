#include "geometry.h"

#include "gel1d.h"
#include "gel2d.h"

/* ---- the column */

static gel_status column_create(const gel_config *cfg, const gel_chemistry *ch, void **out,
                                gel_error *err)
{
    gel1d *s = NULL;
    gel_status st = gel1d_create_chem(cfg, ch, &s, err);
    *out = s;
    return st;
}

static void column_free(void **disc)
{
    gel1d *s = *disc;
    gel1d_free(&s);
    *disc = NULL;
}

static gel_driver *column_driver(void *disc) { return gel1d_driver(disc); }
static const gel_config *column_config(const void *disc) { return gel1d_config(disc); }
static void column_outputs(const void *disc, gel_outputs *o) { gel1d_outputs_get(disc, o); }
static void column_heights(const void *disc, double *h)
{
    gel_outputs o;
    gel1d_outputs_get(disc, &o);
    h[0] = o.h;
}
static void column_probe(void *disc, double t, gel_probe *p) { gel1d_probe(disc, t, p); }

/* The column's profiles as a snapshot one point wide; u(0) = 0 is not stored by gel1d. */
static gel_status column_fields(const void *disc, gel_fields *f, gel_error *err)
{
    const gel1d *g = disc;
    const gel_chemistry *ch = gel1d_chemistry(g);
    gel_status st = gel_fields_alloc(f, 1, 1.0, gel1d_grid(g), ch, err);
    if (st != GEL_OK)
        return st;
    f->t = gel1d_time(g);
    f->finite = gel1d_config(g)->model.mechanics == GEL_MECH_FINITE;
    gel1d_field_get(g, GEL_FIELD_U, f->uz + 1);
    gel1d_field_get(g, GEL_FIELD_P, f->p);
    for (int k = 0; k < ch->n; k++)
        gel1d_species_get(g, k, f->sp[k]);
    return GEL_OK;
}

static void column_limits(const void *disc, gel_explicit_limits *lim)
{
    gel1d_explicit_limits(disc, lim);
}

static gel_status column_reconfigure(void *disc, const gel_config *cfg, gel_error *err)
{
    return gel1d_reconfigure(disc, cfg, err);
}

const gel_geometry gel_geometry_column = {
    .name = "column", .dimension = 1, .create = column_create, .free = column_free,
    .driver = column_driver, .config = column_config, .outputs = column_outputs,
    .heights = column_heights,
    .fields = column_fields, .probe = column_probe, .explicit_limits = column_limits,
    .reconfigure = column_reconfigure,
};

/* ---- the film */

static gel_status film_create(const gel_config *cfg, const gel_chemistry *ch, void **out,
                              gel_error *err)
{
    gel2d *s = NULL;
    gel_status st = gel2d_create_chem(cfg, ch, &s, err);
    *out = s;
    return st;
}

static void film_free(void **disc)
{
    gel2d *s = *disc;
    gel2d_free(&s);
    *disc = NULL;
}

static gel_driver *film_driver(void *disc) { return gel2d_driver(disc); }
static const gel_config *film_config(const void *disc) { return gel2d_config(disc); }
static void film_outputs(const void *disc, gel_outputs *o) { gel2d_outputs_get(disc, o); }
static void film_heights(const void *disc, double *h) { gel2d_height_profile(disc, h); }
static void film_probe(void *disc, double t, gel_probe *p) { gel2d_probe(disc, t, p); }

static gel_status film_fields(const void *disc, gel_fields *f, gel_error *err)
{
    return gel2d_fields(disc, f, err);
}

static void film_limits(const void *disc, gel_explicit_limits *lim)
{
    gel2d_explicit_limits(disc, lim);
}

static gel_status film_reconfigure(void *disc, const gel_config *cfg, gel_error *err)
{
    return gel2d_reconfigure(disc, cfg, err);
}

const gel_geometry gel_geometry_film = {
    .name = "film", .dimension = 2, .create = film_create, .free = film_free,
    .driver = film_driver, .config = film_config, .outputs = film_outputs,
    .heights = film_heights,
    .fields = film_fields, .probe = film_probe, .explicit_limits = film_limits,
    .reconfigure = film_reconfigure,
};

const gel_geometry *gel_geometry_for(const gel_config *cfg)
{
    static const gel_geometry *const builtin[] = { &gel_geometry_column, &gel_geometry_film };
    for (size_t i = 0; i < sizeof builtin / sizeof builtin[0]; i++)
        if (builtin[i]->dimension == cfg->dimension)
            return builtin[i];
    return NULL;
}
