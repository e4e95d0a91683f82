#include "sim.h"

#include <math.h>
#include <stdlib.h>

struct gel_sim {
    int dimension;
    gel1d *column;   /* dimension 1 */
};

gel_status gel_sim_create(const gel_config *cfg, gel_sim **out, gel_error *err)
{
    *out = NULL;
    if (cfg->dimension != 1)
        return gel_fail(err, GEL_EINVAL, NAN, "scene.dimension = %d: the 2D film solver is not "
                        "available yet", cfg->dimension);
    gel_sim *s = calloc(1, sizeof *s);
    if (!s)
        return gel_fail(err, GEL_ENOMEM, NAN, "sim: out of memory");
    s->dimension = cfg->dimension;
    gel_status st = gel1d_create(cfg, &s->column, err);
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
    free(*ps);
    *ps = NULL;
}

gel_status gel_sim_advance(gel_sim *s, double t_out, gel_error *err)
{
    return gel1d_advance(s->column, t_out, err);
}

double gel_sim_time(const gel_sim *s) { return gel1d_time(s->column); }
void gel_sim_outputs(const gel_sim *s, gel_outputs *out) { gel1d_outputs_get(s->column, out); }
const gel_stats *gel_sim_stats(const gel_sim *s) { return gel1d_stats(s->column); }
const gel_config *gel_sim_config(const gel_sim *s) { return gel1d_config(s->column); }
int gel_sim_dimension(const gel_sim *s) { return s->dimension; }

gel_status gel_sim_reconfigure(gel_sim *s, const gel_config *cfg, gel_error *err)
{
    return gel1d_reconfigure(s->column, cfg, err);
}

const gel1d *gel_sim_column(const gel_sim *s) { return s->column; }

gel_status gel_sim_fields2d(const gel_sim *s, gel_fields2d *f, gel_error *err)
{
    (void)f;
    return gel_fail(err, GEL_EINVAL, gel_sim_time(s), "a 1D column has no 2D fields");
}
