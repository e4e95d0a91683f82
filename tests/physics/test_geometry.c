/* The geometry seam (geometry.h, driver.h), proven by a toy geometry registered here: a
 * well-mixed tank of free copper c with dc/dt = -k c (k = 1e-4 r), whose "gel height" is
 * 1 + c, run through gel_sim as gelview runs the column and the film. It checks the exact
 * decay, the acid event (c back to its start at event.time), the stop flag, and that a
 * snapshot taken mid-run continues to the same bits in a new simulation. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "geometry.h"
#include "grid1d.h"
#include "sim.h"

static int failures;

#define CHECK(cond, ...)                  \
    do {                                  \
        if (!(cond)) {                    \
            printf("FAIL: " __VA_ARGS__); \
            printf("\n");                 \
            failures++;                   \
        }                                 \
    } while (0)

typedef struct {
    gel_config cfg;
    const gel_chemistry *ch;
    gel_grid1d grid;
    gel_driver drv;
    gel_stats stats;
    double k, gdt;
    gel_outputs out;
} tank;

static gel_status rhs(void *ctx, const double *y, double *f, gel_error *err)
{
    (void)err;
    f[0] = -((tank *)ctx)->k * y[0];
    return GEL_OK;
}

static gel_status setup(void *ctx, const double *y, int new_jac, double gdt, gel_stats *st,
                        gel_error *err)
{
    (void)y, (void)new_jac, (void)st, (void)err;
    ((tank *)ctx)->gdt = gdt;
    return GEL_OK;
}

static gel_status solve(void *ctx, const double *Y, double gdt, double *b, gel_stats *st,
                        gel_error *err)
{
    (void)Y, (void)st, (void)err;
    b[0] /= 1.0 + gdt * ((tank *)ctx)->k;  /* (1 - gdt J) x = b, J = -k */
    return GEL_OK;
}

static void outputs_changed(void *ctx)
{
    tank *t = ctx;
    double c = gel_driver_state(&t->drv)[0];
    t->out = (gel_outputs){ .t = t->drv.t_out, .h = 1.0 + c, .h_max = 1.0 + c, .p_avg = 0,
                            .cu_total = c, .c_interface = c };
}

static gel_status event(void *ctx, double *y, gel_error *err)
{
    (void)ctx, (void)err;
    y[0] = 1.0;  /* the event refills the tank */
    return GEL_OK;
}

static gel_status tank_create(const gel_config *cfg, const gel_chemistry *ch, void **out,
                              gel_error *err)
{
    tank *t = calloc(1, sizeof *t);
    if (!t)
        return gel_fail(err, GEL_ENOMEM, NAN, "tank: out of memory");
    *out = t;
    *t = (tank){ .cfg = *cfg, .ch = ch, .k = 1e-4 * cfg->model.r };
    const gel_driver_parts parts = { .ctx = t, .outputs_changed = outputs_changed, .event = event };
    ode_problem p = { .n = 1, .ctx = t, .rhs = rhs, .lin = { .ctx = t, .setup = setup,
                                                            .solve = solve } };
    ode_opts o = ode_opts_from(&cfg->solver);
    gel_status st = gel_grid1d_build(&cfg->grid, cfg->model.alpha, &t->grid, err);
    if (st == GEL_OK)
        st = gel_driver_init(&t->drv, &parts, 1, cfg->event.time, &t->stats, err);
    if (st == GEL_OK)
        st = ode_create(&p, &o, &t->stats, &t->drv.integ, err);
    if (st != GEL_OK)
        return st;
    const double c0 = 1.0;
    gel_driver_restart(&t->drv, &c0, 0.0);
    return GEL_OK;
}

static void tank_free(void **disc)
{
    tank *t = *disc;
    ode_free(&t->drv.integ);
    gel_driver_free(&t->drv);
    gel_grid1d_free(&t->grid);
    free(t);
    *disc = NULL;
}

static gel_driver *tank_driver(void *disc) { return &((tank *)disc)->drv; }
static const gel_config *tank_config(const void *disc) { return &((const tank *)disc)->cfg; }
static void tank_outputs(const void *disc, gel_outputs *o) { *o = ((const tank *)disc)->out; }
static void tank_heights(const void *disc, double *h) { h[0] = ((const tank *)disc)->out.h; }

static void tank_probe(void *disc, double t, gel_probe *p)
{
    tank *k = disc;
    double c = ode_interpolate_component(k->drv.integ, t, 0);
    *p = (gel_probe){ .t = t, .h = 1.0 + c, .dhdt = -k->k * c };
}

/* The tank as a column one point wide: every cell holds the tank's copper. */
static gel_status tank_fields(const void *disc, gel_fields *f, gel_error *err)
{
    const tank *t = disc;
    gel_status st = gel_fields_alloc(f, 1, 1.0, &t->grid, t->ch, err);
    if (st != GEL_OK)
        return st;
    f->t = t->out.t;
    for (int i = 0; i < t->grid.n; i++)
        f->sp[GEL_SP_C][i] = t->out.cu_total;
    return GEL_OK;
}

static void tank_limits(const void *disc, gel_explicit_limits *lim)
{
    *lim = (gel_explicit_limits){ .diffusion = INFINITY, .reaction = 2.0 / ((const tank *)disc)->k };
}

static gel_status tank_reconfigure(void *disc, const gel_config *cfg, gel_error *err)
{
    (void)err;
    tank *t = disc;
    t->cfg = *cfg;
    t->k = 1e-4 * cfg->model.r;
    gel_driver_restart(&t->drv, gel_driver_state(&t->drv), t->drv.t_out);
    return GEL_OK;
}

static const gel_geometry TANK = {
    .name = "tank", .dimension = 1, .create = tank_create, .free = tank_free,
    .driver = tank_driver, .config = tank_config, .outputs = tank_outputs,
    .heights = tank_heights, .fields = tank_fields, .probe = tank_probe,
    .explicit_limits = tank_limits, .reconfigure = tank_reconfigure,
};

static gel_sim *make(const gel_config *cfg)
{
    gel_sim *s = NULL;
    gel_error err;
    if (gel_sim_create_with(&TANK, cfg, gel_chemistry_default(), &s, &err) != GEL_OK)
        printf("FAIL: create: %s\n", err.msg), failures++;
    return s;
}

static double c_at(gel_sim *s, double t)
{
    gel_error err;
    gel_outputs o;
    if (gel_sim_advance(s, t, &err) != GEL_OK) {
        printf("FAIL: advance to %g: %s\n", t, err.msg);
        failures++;
        return NAN;
    }
    gel_sim_outputs(s, &o);
    return o.h - 1.0;
}

int main(void)
{
    gel_config cfg;
    gel_config_defaults(&cfg);
    cfg.solver.rtol = 1e-8;
    cfg.solver.atol = 1e-12;
    cfg.event.time = 1.5;
    cfg.run.t_end = 3;
    double k = 1e-4 * cfg.model.r;

    gel_sim *s = make(&cfg);
    if (!s)
        return 1;
    CHECK(gel_sim_geometry(s) == &TANK && gel_sim_unknowns(s) == 1, "the sim runs the toy");
    double c1 = c_at(s, 1.0);
    CHECK(fabs(c1 - exp(-k)) < 1e-6, "c(1) = %.9g, exact %.9g", c1, exp(-k));
    double c2 = c_at(s, 2.0);
    CHECK(fabs(c2 - exp(-0.5 * k)) < 1e-6, "after the event at 1.5: c(2) = %.9g, exact %.9g", c2,
          exp(-0.5 * k));

    /* a snapshot at t = 2 continues to t = 3 in a new simulation to the same bits */
    size_t n = gel_sim_snapshot_size(s);
    double *snap = malloc(sizeof(double) * n);
    gel_sim_snapshot_save(s, snap);
    double c3 = c_at(s, 3.0);
    gel_sim *r = make(&cfg);
    gel_sim_snapshot_load(r, snap);
    CHECK(gel_sim_time(r) == 2.0, "the loaded snapshot is at t = %g, not 2", gel_sim_time(r));
    double c3r = c_at(r, 3.0);
    CHECK(c3r == c3, "resumed c(3) = %.17g, uninterrupted %.17g", c3r, c3);
    CHECK(gel_sim_stats(r)->steps == gel_sim_stats(s)->steps, "steps %ld against %ld",
          gel_sim_stats(r)->steps, gel_sim_stats(s)->steps);

    /* a set stop flag ends an advance between two steps, at the integrator's time */
    volatile sig_atomic_t stop = 0;
    gel_sim *q = make(&cfg);
    gel_error err;
    gel_sim_set_stop_flag(q, &stop);
    c_at(q, 0.01);
    stop = 1;
    gel_status st = gel_sim_advance(q, 1.0, &err);
    CHECK(st == GEL_EINTR && gel_sim_time(q) > 0.01 && gel_sim_time(q) < 1.0,
          "stop: status %d at t = %g", st, gel_sim_time(q));

    gel_sim_free(&s);
    gel_sim_free(&r);
    gel_sim_free(&q);
    free(snap);
    if (failures)
        return 1;
    printf("geometry seam: a toy tank through gel_sim: exact decay, event, snapshot, stop\n");
    return 0;
}
