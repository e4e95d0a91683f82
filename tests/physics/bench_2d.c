/* Benchmark of the 2D film (not a pass/fail test): a preset (presets/strong_acid) to t = 12
 * at its own resolution, outputs every run.output_dt as the command line does. Prints paired
 * runs, alternating one thread and the automatic choice (gel2d's thread tuner over all the
 * cores), first on the machine as it is ("idle") and then with a competing busy process (a
 * spinning child, killed afterwards): the median wall time of 5 pairs each, the work
 * counters, and where the time goes (transforms, linear solves, reactions, the rest).
 * --once: one run with the threads as OMP_NUM_THREADS says, and its counters (for callgrind).
 * usage: bench_2d PRESET [--once] */
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "bench_util.h"
#include "gel2d.h"
#include "preset.h"

enum { RUNS = 5 };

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

/* A process that keeps one core busy until killed. */
static pid_t start_spinner(void)
{
    pid_t pid = fork();
    if (pid == 0) {
        volatile unsigned long n = 0;
        for (;;)
            n++;
    }
    return pid;
}

static void stop_spinner(pid_t pid)
{
    if (pid > 0) {
        kill(pid, SIGKILL);
        waitpid(pid, NULL, 0);
    }
}

static void set_threads(int n)
{
#ifdef _OPENMP
    omp_set_num_threads(n);
#else
    (void)n;
#endif
}

/* RUNS pairs alternating one thread and all cores; prints both medians, returns the
 * automatic choice's median run in *best. */
static void paired(const gel_config *cfg, const char *label, int cores, result *best)
{
    result r[2][RUNS];
    double w[2][RUNS];
    for (int i = 0; i < RUNS; i++)
        for (int c = 0; c < 2; c++) {
            set_threads(c ? cores : 1);
            r[c][i] = run(cfg);
            w[c][i] = r[c][i].wall;
        }
    for (int c = 0; c < 2; c++) {
        double med = bench_median(w[c], RUNS);
        printf("  %-5s %-10s median %.2f s (", label, c ? "auto" : "1 thread", med);
        for (int i = 0; i < RUNS; i++)
            printf("%s%.2f", i ? " " : "", w[c][i]);
        printf(" s)\n");
        for (int i = 0; c && i < RUNS; i++) /* bench_median sorts w: match the runs' own times */
            if (r[c][i].wall == med)
                *best = r[c][i];
    }
}

int main(int argc, char **argv)
{
    gel_config cfg;
    preset_error perr;
    if (argc < 2 || preset_config_load(argv[1], &cfg, &perr) != IO_OK) {
        fprintf(stderr, "%s\n", argc < 2 ? "usage: bench_2d PRESET [--once]" : perr.msg);
        return 2;
    }
    cfg.run.t_end = 12.0;
    if (argc > 2 && strcmp(argv[2], "--once") == 0) {
        result r = run(&cfg);
        printf("%.2f s: steps %ld, Newton %ld, GMRES %ld\n", r.wall, r.stats.steps,
               r.stats.newton_iters, r.stats.krylov_iters);
        return 0;
    }
    int cores = (int)sysconf(_SC_NPROCESSORS_ONLN);
    const char *policy = getenv("OMP_WAIT_POLICY");
    const char *spins = getenv("GOMP_SPINCOUNT"); /* gelview sets 10000 (src/main.c) */
    printf("2D film %s: nx = %d (%d modes), %d+%d cells, rtol %g, to t = 12; auto: up to %d "
           "threads, OMP_WAIT_POLICY %s, GOMP_SPINCOUNT %s\n", argv[1], cfg.grid.nx,
           cfg.grid.nx / 2, cfg.grid.gel_cells, cfg.grid.sup_cells, cfg.solver.rtol, cores,
           policy ? policy : "unset", spins ? spins : "unset (libgomp spins 300000 rounds)");
    result x = { 0 }, busy;
    paired(&cfg, "idle", cores, &x);
    pid_t spinner = start_spinner();
    paired(&cfg, "busy", cores, &busy);
    stop_spinner(spinner);
    double other = x.wall - x.timing.transforms - x.timing.linear - x.timing.reactions -
                   x.timing.columns;
    printf("  steps %ld (rejected %ld), Newton %ld, GMRES %ld, mode factorizations %ld + %ld refactor\n",
           x.stats.steps, x.stats.rejected, x.stats.newton_iters, x.stats.krylov_iters,
           x.stats.factorizations, x.stats.refactorizations);
    printf("  breakdown of the idle auto median run (%.2f s): advection transforms %.2f s, "
           "per-mode solves and products %.2f s, reactions with their transforms %.2f s, "
           "species columns %.2f s, other (Krylov vectors, integrator) %.2f s\n",
           x.wall, x.timing.transforms, x.timing.linear, x.timing.reactions, x.timing.columns,
           other);
    printf("  centre-band peak h = %.5f at t = %.2f\n", x.h_peak, x.t_peak);
    return 0;
}
