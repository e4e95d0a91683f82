#include "sim.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "geometry.h"

/* A geometry's discretization; every call goes through its table. */
struct gel_sim {
    const gel_geometry *geo;
    void *disc;
    gel_derived *track;  /* fed every accepted step, or NULL */
    gel_status track_st; /* its first failure (out of memory), reported by the next advance */
    gel_error track_err;
    gel_step_hook user_hook; /* gel_sim_on_step's */
    void *user_ctx;
};

gel_status gel_sim_create(const gel_config *cfg, gel_sim **out, gel_error *err)
{
    return gel_sim_create_chem(cfg, gel_chemistry_default(), out, err);
}

gel_status gel_sim_create_chem(const gel_config *cfg, const gel_chemistry *ch, gel_sim **out,
                               gel_error *err)
{
    const gel_geometry *geo = gel_geometry_for(cfg);
    if (!geo)
        return gel_fail(err, GEL_EINVAL, NAN, "scene.geometry = %d names no geometry",
                        cfg->dimension);
    return gel_sim_create_with(geo, cfg, ch, out, err);
}

gel_status gel_sim_create_with(const gel_geometry *geo, const gel_config *cfg,
                               const gel_chemistry *ch, gel_sim **out, gel_error *err)
{
    *out = NULL;
    gel_sim *s = calloc(1, sizeof *s);
    if (!s)
        return gel_fail(err, GEL_ENOMEM, NAN, "sim: out of memory");
    s->geo = geo;
    gel_status st = geo->create(cfg, ch, &s->disc, err);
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
    if ((*ps)->disc)
        (*ps)->geo->free(&(*ps)->disc);
    free(*ps);
    *ps = NULL;
}

static gel_driver *driver(const gel_sim *s) { return s->geo->driver(s->disc); }

void gel_sim_set_stop_flag(gel_sim *s, const volatile sig_atomic_t *flag)
{
    driver(s)->stop = flag;
}

static gel_status check_outputs(const gel_outputs *o, gel_error *err);

static void probe(void *ctx, double t, gel_probe *p)
{
    gel_sim *s = ctx;
    s->geo->probe(s->disc, t, p);
}

static void on_step(void *ctx, double t0, double t1)
{
    gel_sim *s = ctx;
    if (s->track && s->track_st == GEL_OK)
        s->track_st = gel_derived_step(s->track, t0, t1, probe, s, &s->track_err);
    if (s->user_hook)
        s->user_hook(s->user_ctx, t0, t1);
}

static void set_hook(gel_sim *s)
{
    driver(s)->hook = s->track || s->user_hook ? on_step : NULL;
    driver(s)->hook_ctx = s;
}

void gel_sim_on_step(gel_sim *s, gel_step_hook fn, void *ctx)
{
    s->user_hook = fn;
    s->user_ctx = ctx;
    set_hook(s);
}

void gel_sim_set_step_times(gel_sim *s, const double *t, size_t n)
{
    ode_set_step_times(driver(s)->integ, t, n);
}

gel_status gel_sim_track(gel_sim *s, gel_derived *d, gel_error *err)
{
    s->track = d;
    s->track_st = GEL_OK;
    set_hook(s);
    double t = gel_sim_time(s);
    return d ? gel_derived_step(d, t, t, probe, s, err) : GEL_OK;
}

gel_status gel_sim_advance(gel_sim *s, double t_out, gel_error *err)
{
    gel_status st = gel_driver_advance(driver(s), t_out, err);
    if (st == GEL_OK && s->track_st != GEL_OK) {
        *err = s->track_err;
        st = s->track_st;
    }
    if (st != GEL_OK)
        return st;
    /* Every accepted step has passed the solver's own state check (ode_problem.check);
     * here only the outputs the driver writes, since the whole-field check builds a field
     * snapshot, which at every row would cost most of a 2D run. */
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
                         o->p_avg, o->c_interface, o->h_max, o->x_h_max, o->qz_interface };
    static const char *const name[] = { "t", "h", "bound_cu", "bound_acid", "cu_total",
                                        "acid_total", "p_avg", "c_interface", "h_max",
                                        "x_h_max", "qz_interface" };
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

double gel_sim_time(const gel_sim *s) { return driver(s)->t_out; }

void gel_sim_outputs(const gel_sim *s, gel_outputs *out) { s->geo->outputs(s->disc, out); }

const gel_stats *gel_sim_stats(const gel_sim *s) { return driver(s)->stats; }

const gel_config *gel_sim_config(const gel_sim *s) { return s->geo->config(s->disc); }

int gel_sim_dimension(const gel_sim *s) { return s->geo->dimension; }

const gel_geometry *gel_sim_geometry(const gel_sim *s) { return s->geo; }

int gel_sim_unknowns(const gel_sim *s) { return driver(s)->n; }

void gel_sim_heights(const gel_sim *s, double *h) { s->geo->heights(s->disc, h); }

void gel_sim_explicit_limits(const gel_sim *s, gel_explicit_limits *lim)
{
    s->geo->explicit_limits(s->disc, lim);
}

gel_status gel_sim_reconfigure(gel_sim *s, const gel_config *cfg, gel_error *err)
{
    return s->geo->reconfigure(s->disc, cfg, err);
}

gel_status gel_sim_fields(const gel_sim *s, gel_fields *f, gel_error *err)
{
    return s->geo->fields(s->disc, f, err);
}

size_t gel_sim_snapshot_size(const gel_sim *s) { return gel_driver_snapshot_size(driver(s)); }

void gel_sim_snapshot_save(gel_sim *s, double *buf) { gel_driver_snapshot_save(driver(s), buf); }

void gel_sim_snapshot_load(gel_sim *s, const double *buf)
{
    gel_driver_snapshot_load(driver(s), buf);
}
