/* The stability map: every fixed-step method on every scene, with the step doubled from
 * the method's starting step until a run fails (or the largest step is reached). A probe
 * runs from t = 0 to min(t_end, stab_steps * dt) with an output after every step, and is
 * classified by the first failure: blowup, negative, oscillation, newton or solver. */
#include <math.h>
#include <stdlib.h>

#include "bench.h"
#include "scenes.h"

typedef struct {
    double stable, failed, t_fail;
    char why[64];
} probe_result;

static int probe(const bench_scene *sc, const gel_config *c, double dt, probe_result *p)
{
    gel_config run = *c;
    long steps = lround(fmin(sc->t_end, sc->stab_steps * dt) / dt);
    run.run.t_end = (double)(steps > 0 ? steps : 1) * dt;
    bench_trace tr;
    if (bench_trace_alloc(&tr, (int)steps + 1, c->dimension == 2 ? c->grid.nx : 1, dt) != 0)
        return -1;
    bench_run_opts o = { .cfg = &run, .engine = ENGINE_CORE, .dt_out = dt, .trace = &tr,
                         .classify = 1, .wall_limit = sc->wall_limit };
    bench_result r;
    bench_run(&o, &r);
    bench_trace_free(&tr);
    if (r.ok) {
        p->stable = dt;
        return 0;
    }
    p->failed = dt;
    p->t_fail = r.t_fail;
    snprintf(p->why, sizeof p->why, "%s", r.fail);
    return 1;
}

static void map_method(const bench_scene *sc, const gel_config *base, const bench_method *m,
                       FILE *csv)
{
    gel_config c = *base;
    if (c.dimension == 2)
        c.grid.nx = sc->stab_nx;
    probe_result p = { .stable = NAN, .failed = NAN, .t_fail = NAN, .why = "none" };
    for (double dt = m->stab_dt0; dt <= sc->stab_dt_max * (1 + 1e-9); dt *= 2) {
        gel_config d = c;
        if (bench_with_method(&d, m, dt) != 0 || probe(sc, &d, dt, &p) != 0)
            break;
    }
    double lim_diff, lim_react;
    bench_limits(&c, &lim_diff, &lim_react);
    fprintf(csv, "%s,%s,%d,%d,%d,%.4g,%.4g,%.4g,%s,%.4g,%.4e,%.4e\n", sc->name, m->name,
            c.grid.gel_cells, c.dimension == 2 ? c.grid.nx : 1, sc->stab_steps, m->stab_dt0,
            p.stable, p.failed, p.why, p.t_fail, lim_diff, lim_react);
    fflush(csv);
    printf("  %-15s largest stable dt %-9.3g then %-11s at dt %-9.3g (t = %.3g); predicted "
           "explicit limits: diffusion %.2e, reaction %.2e\n", m->name, p.stable, p.why, p.failed,
           p.t_fail, lim_diff, lim_react);
}

void bench_stability(const bench_settings *set, const bench_scene *sc, const gel_config *base,
                     FILE *csv)
{
    (void)set;
    int n;
    const bench_method *ms = bench_methods(&n);
    printf("%s: stability map (step doubled until a probe of up to %d steps fails)\n", sc->name,
           sc->stab_steps);
    for (int i = 0; i < n; i++)
        if (ms[i].fixed && ms[i].engine == ENGINE_CORE && bench_method_available(&ms[i], base->dimension))
            map_method(sc, base, &ms[i], csv);
}
