#include "sim.h"

#include <math.h>
#include <stdlib.h>

#include "gel1d.h"
#include "gel2d.h"

/* One of the two solvers; every call dispatches on which. */
struct gel_sim {
    gel1d *column;   /* dimension 1 */
    gel2d *film;     /* dimension 2 */
};

gel_status gel_sim_create(const gel_config *cfg, gel_sim **out, gel_error *err)
{
    *out = NULL;
    gel_sim *s = calloc(1, sizeof *s);
    if (!s)
        return gel_fail(err, GEL_ENOMEM, NAN, "sim: out of memory");
    gel_status st = cfg->dimension == 2 ? gel2d_create(cfg, &s->film, err)
                                        : gel1d_create(cfg, &s->column, err);
    if (st != GEL_OK) {
        free(s);
        return st;
    }
    *out = s;
    return GEL_OK;
}

void gel_sim_free(gel_sim **ps)
{
    if (!*ps)
        return;
    gel1d_free(&(*ps)->column);
    gel2d_free(&(*ps)->film);
    free(*ps);
    *ps = NULL;
}

gel_status gel_sim_advance(gel_sim *s, double t_out, gel_error *err)
{
    return s->film ? gel2d_advance(s->film, t_out, err) : gel1d_advance(s->column, t_out, err);
}

double gel_sim_time(const gel_sim *s) { return s->film ? gel2d_time(s->film) : gel1d_time(s->column); }

void gel_sim_outputs(const gel_sim *s, gel_outputs *out)
{
    if (s->film)
        gel2d_outputs_get(s->film, out);
    else
        gel1d_outputs_get(s->column, out);
}

const gel_stats *gel_sim_stats(const gel_sim *s)
{
    return s->film ? gel2d_stats(s->film) : gel1d_stats(s->column);
}

const gel_config *gel_sim_config(const gel_sim *s)
{
    return s->film ? gel2d_config(s->film) : gel1d_config(s->column);
}

int gel_sim_dimension(const gel_sim *s) { return s->film ? 2 : 1; }

void gel_sim_explicit_limits(const gel_sim *s, gel_explicit_limits *lim)
{
    if (s->film)
        gel2d_explicit_limits(s->film, lim);
    else
        gel1d_explicit_limits(s->column, lim);
}

gel_status gel_sim_reconfigure(gel_sim *s, const gel_config *cfg, gel_error *err)
{
    return s->film ? gel2d_reconfigure(s->film, cfg, err) : gel1d_reconfigure(s->column, cfg, err);
}

/* The column's profiles as a snapshot one point wide; u(0) = 0 is not stored by gel1d. */
static gel_status column_fields(const gel1d *g, gel_fields *f, gel_error *err)
{
    const gel_chemistry *ch = gel1d_chemistry(g);
    gel_status st = gel_fields_alloc(f, 1, 1.0, gel1d_grid(g), ch, err);
    if (st != GEL_OK)
        return st;
    f->t = gel1d_time(g);
    gel1d_field_get(g, GEL_FIELD_U, f->uz + 1);
    gel1d_field_get(g, GEL_FIELD_P, f->p);
    for (int k = 0; k < ch->n; k++)
        gel1d_species_get(g, k, f->sp[k]);
    return GEL_OK;
}

gel_status gel_sim_fields(const gel_sim *s, gel_fields *f, gel_error *err)
{
    return s->film ? gel2d_fields(s->film, f, err) : column_fields(s->column, f, err);
}

size_t gel_sim_snapshot_size(const gel_sim *s)
{
    return s->film ? gel2d_snapshot_size(s->film) : gel1d_snapshot_size(s->column);
}

void gel_sim_snapshot_save(gel_sim *s, double *buf)
{
    if (s->film)
        gel2d_snapshot_save(s->film, buf);
    else
        gel1d_snapshot_save(s->column, buf);
}

void gel_sim_snapshot_load(gel_sim *s, const double *buf)
{
    if (s->film)
        gel2d_snapshot_load(s->film, buf);
    else
        gel1d_snapshot_load(s->column, buf);
}
