#include "sim.h"

#include <math.h>
#include <stdio.h>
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
    if (st == GEL_OK)
        st = gel_sim_check(s, err);  /* e.g. a grid so fine that the first state is NaN */
    if (st != GEL_OK) {
        gel_sim_free(&s);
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

void gel_sim_set_stop_flag(gel_sim *s, const volatile sig_atomic_t *flag)
{
    if (s->film)
        gel2d_set_stop_flag(s->film, flag);
    else
        gel1d_set_stop_flag(s->column, flag);
}

static gel_status check_outputs(const gel_outputs *o, gel_error *err);

gel_status gel_sim_advance(gel_sim *s, double t_out, gel_error *err)
{
    gel_status st = s->film ? gel2d_advance(s->film, t_out, err)
                            : gel1d_advance(s->column, t_out, err);
    if (st != GEL_OK)
        return st;
    /* Every accepted step has passed the solver's own state check (ode_problem.check);
     * here only the outputs the driver writes, since the whole-field check builds a field
     * snapshot (measured: 6 s of a 2D run's 8 s at 301 rows). */
    gel_outputs o;
    gel_sim_outputs(s, &o);
    return check_outputs(&o, err);
}

/* ---- validity of a state ---- */

/* Volume fractions undershoot zero near fronts: the 1D presets stay above -1e-8. The 2D
 * film's Fourier modes ring at fronts (pointwise -1e-3 on the tests' coarse grids), so there
 * the check is on each cell row's average over x, which ringing leaves alone. Below -1e-3
 * (0.1 % of the volume) a fraction is no state of the model. */
static const double NEGATIVE_FRACTION_TOL = 1e-3;

static gel_status check_outputs(const gel_outputs *o, gel_error *err)
{
    const double v[] = { o->t, o->h, o->bound_cu, o->bound_acid, o->cu_total, o->acid_total,
                         o->p_avg, o->c_interface, o->h_max, o->x_h_max };
    static const char *const name[] = { "t", "h", "bound_cu", "bound_acid", "cu_total",
                                        "acid_total", "p_avg", "c_interface", "h_max",
                                        "x_h_max" };
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        if (!isfinite(v[i]))
            return gel_fail(err, GEL_ENAN, o->t, "non-finite state: %s = %g", name[i], v[i]);
    if (!(o->h > 0))
        return gel_fail(err, GEL_EHEIGHT, o->t, "the gel collapsed: height h = %g <= 0 (outside "
                        "the model)", o->h);
    return GEL_OK;
}

/* The first non-finite value of a[0..n) or, if min_ok is finite, the first below it: its
 * index, or -1. */
static long first_bad(const double *a, size_t n, double min_ok)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(a[i]) || a[i] < min_ok)
            return (long)i;
    return -1;
}

static gel_status check_fields(const gel_fields *f, gel_error *err)
{
    size_t nx = (size_t)f->nx, n = (size_t)f->z.n, ng = (size_t)f->z.n_gel;
    const double *arr[] = { f->uz, f->ux, f->p, f->vx, f->vz };
    const size_t len[] = { (ng + 1) * nx, (ng + 1) * nx, ng * nx, n * nx, n * nx };
    static const char *const name[] = { "u_z", "u_x", "p", "v_x", "v_z" };
    for (size_t i = 0; i < sizeof arr / sizeof arr[0]; i++) {
        long k = first_bad(arr[i], len[i], -INFINITY);
        if (k >= 0)
            return gel_fail(err, GEL_ENAN, f->t, "non-finite state: %s = %g (cell %ld)", name[i],
                            arr[i][k], k);
    }
    for (int i = 0; i < f->chem->n; i++) {
        const double *a = f->sp[i];
        size_t rows = (size_t)gel_fields_species_rows(f, i);
        long k = first_bad(a, rows * nx, -INFINITY);
        if (k >= 0)
            return gel_fail(err, GEL_ENAN, f->t, "non-finite state: %s = %g (cell %ld)",
                            f->chem->sp[i].name, a[k], k);
        for (size_t r = 0; r < rows; r++) {
            double mean = 0;
            for (size_t ix = 0; ix < nx; ix++)
                mean += a[r * nx + ix] / (double)nx;
            if (mean < -NEGATIVE_FRACTION_TOL)
                return gel_fail(err, GEL_ENEGATIVE, f->t, "negative volume fraction %s = %.3g "
                                "(cell row %zu%s; tolerance %g): outside the model",
                                f->chem->sp[i].name, mean, r, nx > 1 ? ", averaged over x" : "",
                                NEGATIVE_FRACTION_TOL);
        }
    }
    return GEL_OK;
}

gel_status gel_sim_check(const gel_sim *s, gel_error *err)
{
    gel_outputs o;
    gel_fields f;
    gel_sim_outputs(s, &o);
    gel_status st = check_outputs(&o, err);
    if (st != GEL_OK || (st = gel_sim_fields(s, &f, err)) != GEL_OK)
        return st;
    st = check_fields(&f, err);
    gel_fields_free(&f);
    return st;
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
