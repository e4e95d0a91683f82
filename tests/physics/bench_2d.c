/* Benchmark of the 2D film (not a pass/fail test): a preset (presets/strong_acid) to t = 12
 * at its own resolution, outputs every run.output_dt as the command line does. Prints the
 * median wall time of 3 runs (each takes seconds), the work counters and where the time
 * goes (transforms, linear solves, reactions, the rest).  usage: bench_2d PRESET */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "bench_util.h"
#include "gel2d.h"
#include "preset.h"

enum { RUNS = 3 };

typedef struct {
    double wall;
    gel_stats stats;
    gel2d_timing timing;
    double h_peak, t_peak;
} result;

static result run(const gel_config *cfg)
{
    result r = { 0 };
    gel2d *s;
    gel_error err;
    double t0 = bench_seconds();
    if (gel2d_create(cfg, &s, &err) != GEL_OK) {
        fprintf(stderr, "bench: %s\n", err.msg);
        exit(1);
    }
    int rows = (int)llround(cfg->run.t_end / cfg->run.output_dt);
    for (int k = 1; k <= rows; k++) {
        gel_outputs o;
        if (gel2d_advance(s, k * cfg->run.output_dt, &err) != GEL_OK) {
            fprintf(stderr, "bench: failed at t = %g: %s\n", err.t, err.msg);
            exit(1);
        }
        gel2d_outputs_get(s, &o);
        if (o.h > r.h_peak) {
            r.h_peak = o.h;
            r.t_peak = o.t;
        }
    }
    r.wall = bench_seconds() - t0;
    r.stats = *gel2d_stats(s);
    r.timing = *gel2d_timing_get(s);
    gel2d_free(&s);
    return r;
}

int main(int argc, char **argv)
{
    preset p;
    preset_error perr;
    if (argc < 2 || preset_init(&p, &perr) || preset_load(&p, argv[1], &perr) || preset_check(&p, &perr)) {
        fprintf(stderr, "%s\n", argc < 2 ? "usage: bench_2d PRESET" : perr.msg);
        return 2;
    }
    p.cfg.run.t_end = 12.0;
    result r[RUNS];
    double w[RUNS];
    for (int i = 0; i < RUNS; i++) {
        r[i] = run(&p.cfg);
        w[i] = r[i].wall;
    }
    double med = bench_median(w, RUNS);
    const result *x = &r[0]; /* the breakdown of the median run */
    for (int i = 0; i < RUNS; i++)
        if (r[i].wall == med)
            x = &r[i];
    double other = x->wall - x->timing.transforms - x->timing.linear - x->timing.reactions;
    printf("2D film %s: nx = %d (%d modes), %d+%d cells, rtol %g, to t = 12\n", argv[1], p.cfg.grid.nx,
           p.cfg.grid.nx / 2, p.cfg.grid.gel_cells, p.cfg.grid.sup_cells, p.cfg.solver.rtol);
    printf("  median wall time: %.2f s (%d runs:", med, RUNS);
    for (int i = 0; i < RUNS; i++)
        printf(" %.2f", r[i].wall);
    printf(" s)\n");
    printf("  steps %ld (rejected %ld), Newton %ld, GMRES %ld, mode factorizations %ld + %ld refactor\n",
           x->stats.steps, x->stats.rejected, x->stats.newton_iters, x->stats.krylov_iters,
           x->stats.factorizations, x->stats.refactorizations);
    printf("  breakdown of the median run (%.2f s): transforms %.2f s, linear solves %.2f s, reactions %.2f s, other %.2f s\n",
           x->wall, x->timing.transforms, x->timing.linear, x->timing.reactions, other);
    printf("  centre-band peak h = %.5f at t = %.2f\n", x->h_peak, x->t_peak);
    return 0;
}
