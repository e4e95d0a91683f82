/* Benchmark of the 1D solver (not a pass/fail test): the strong-acid preset to t = 12 at its
 * own resolution. Prints the median wall time of 5 runs in-process and of 5 whole gelview
 * processes, the work counters, the error max |h - h_fine| against a run on a 4x refined grid
 * with 1000x tighter tolerances, and a work-precision table over tolerances and grids.
 * --set KEY=VALUE changes the preset (model.mechanics=finite: the finite column on the same
 * scene); --runs N makes only N runs and prints their median and counters (--runs 1 for
 * callgrind, more for paired timings by a script).
 * usage: bench_1d PRESET [GELVIEW] [--set KEY=VALUE]... [--runs N] */
#include <math.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "bench_util.h"
#include "gel1d.h"
#include "preset.h"
#include "support.h"

extern char **environ;

enum { RUNS = 5 };

/* This process's CPU time: on a shared machine the wall time of a run also holds the time
 * other processes had the core. */
static double cpu_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double last_cpu; /* the last run's CPU time */

/* One run to t_end with outputs every output_dt; h per output row into h (may be NULL). */
static double run(const gel_config *cfg, double *h, gel_stats *stats)
{
    gel1d *s;
    gel_error err;
    int rows = (int)llround(cfg->run.t_end / cfg->run.output_dt);
    double t0 = bench_seconds(), c0 = cpu_seconds();
    if (gel1d_create(cfg, &s, &err) != GEL_OK) {
        fprintf(stderr, "bench: %s\n", err.msg);
        exit(1);
    }
    for (int k = 0; k <= rows; k++) {
        gel_outputs o;
        if (gel1d_advance(s, k * cfg->run.output_dt, &err) != GEL_OK) {
            fprintf(stderr, "bench: failed at t = %g: %s\n", err.t, err.msg);
            exit(1);
        }
        gel1d_outputs_get(s, &o);
        if (h)
            h[k] = o.h;
    }
    double wall = bench_seconds() - t0;
    last_cpu = cpu_seconds() - c0;
    if (stats)
        *stats = *gel1d_stats(s);
    gel1d_free(&s);
    return wall;
}

static double max_diff(const double *a, const double *b, int n)
{
    double m = 0;
    for (int k = 0; k < n; k++)
        m = fmax(m, fabs(a[k] - b[k]));
    return m;
}

static double process_median(const char *gelview, const char *preset_path)
{
    double w[RUNS];
    /* A regular file: gelview refuses devices as outputs (see README, faults). */
    char csv[] = "/tmp/gelview-bench-XXXXXX";
    int fd = mkstemp(csv);
    if (fd < 0)
        return NAN;
    close(fd);
    char *argv[] = { (char *)gelview, "--headless", (char *)preset_path, "--csv", csv,
                     "--quiet", NULL };
    for (int r = 0; r < RUNS; r++) {
        pid_t pid;
        int status;
        double t0 = bench_seconds();
        if (posix_spawn(&pid, gelview, NULL, NULL, argv, environ) != 0 ||
            waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
            unlink(csv);
            return NAN;
        }
        w[r] = bench_seconds() - t0;
    }
    unlink(csv);
    return bench_median(w, RUNS);
}

/* Work-precision: wall time against error for tolerances and grids around the preset's. */
static void work_precision(const gel_config *cfg, const double *h_fine, int rows)
{
    static const double tols[] = { 1e-3, 1e-4, 1e-5, 1e-6 };
    static const int scale[] = { 1, 2, 4 }; /* grid size over half the preset's */
    double *h = malloc(sizeof *h * (size_t)(rows + 1));
    printf("\nwork-precision (median of %d; error against the same fine run)\n", RUNS);
    printf("  %-10s %-8s %10s %8s %10s\n", "cells", "rtol", "ms", "steps", "max|dh|");
    for (size_t g = 0; h && g < sizeof scale / sizeof scale[0]; g++) {
        for (size_t t = 0; t < sizeof tols / sizeof tols[0]; t++) {
            gel_config c = *cfg;
            c.grid.gel_cells = cfg->grid.gel_cells * scale[g] / 2;
            c.grid.sup_cells = cfg->grid.sup_cells * scale[g] / 2;
            c.grid.sup_first = cfg->grid.sup_first * 2 / scale[g];
            c.solver.rtol = tols[t];
            c.solver.atol = tols[t] * 1e-4;
            double w[RUNS];
            gel_stats st;
            for (int r = 0; r < RUNS; r++)
                w[r] = run(&c, h, &st);
            printf("  %3d+%-6d %-8.0e %10.2f %8ld %10.2e\n", c.grid.gel_cells, c.grid.sup_cells,
                   tols[t], 1e3 * bench_median(w, RUNS), st.steps, max_diff(h, h_fine, rows + 1));
        }
    }
    free(h);
}

/* The preset with the --set overrides among argv[2..]; *gelview, *runs from the others. */
static void load_or_die(int argc, char **argv, gel_config *cfg, const char **gelview, int *runs)
{
    preset_error err;
    preset *p = malloc(sizeof *p);
    io_status st = p ? preset_init(p, &err) : IO_EFAIL;
    if (st == IO_OK)
        st = preset_load(p, argv[1], &err);
    for (int a = 2; st == IO_OK && a < argc; a++) {
        if (!strcmp(argv[a], "--set") && a + 1 < argc)
            st = preset_apply_override(p, argv[++a], &err);
        else if (!strcmp(argv[a], "--runs") && a + 1 < argc)
            *runs = atoi(argv[++a]);
        else
            *gelview = argv[a];
    }
    if (st == IO_OK)
        st = preset_check(p, &err);
    if (st != IO_OK) {
        fprintf(stderr, "%s\n", p ? err.msg : "out of memory");
        exit(2);
    }
    *cfg = p->cfg;
    free(p);
}

static void print_counters(const gel_stats *st)
{
    printf("  steps %ld (rejected %ld), Newton iterations %ld (failed stage solves %ld)\n", st->steps,
           st->rejected, st->newton_iters, st->newton_fails);
    printf("  Jacobians %ld, factorizations %ld full + %ld refactor, solves %ld, f evals %ld\n",
           st->jac_evals, st->factorizations, st->refactorizations, st->solves, st->rhs_evals);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: bench_1d PRESET [GELVIEW] [--set KEY=VALUE]... [--runs N]\n");
        return 2;
    }
    gel_config cfg;
    const char *gelview = NULL;
    int runs = 0;
    load_or_die(argc, argv, &cfg, &gelview, &runs);
    cfg.run.t_end = 12.0;
    int rows = (int)llround(cfg.run.t_end / cfg.run.output_dt);
    gel_stats st;
    if (runs > 0) {
        double *t = malloc(sizeof *t * (size_t)runs), *c = malloc(sizeof *c * (size_t)runs);
        for (int r = 0; t && c && r < runs; r++)
            t[r] = run(&cfg, NULL, &st), c[r] = last_cpu;
        if (t && c)
            printf("median of %d runs in-process: %.3f ms wall, %.3f ms CPU\n", runs,
                   1e3 * bench_median(t, runs), 1e3 * bench_median(c, runs));
        print_counters(&st);
        free(t);
        free(c);
        return 0;
    }
    double *h = malloc(sizeof *h * (size_t)(rows + 1)), *hf = malloc(sizeof *hf * (size_t)(rows + 1));
    if (!h || !hf)
        return 1;
    gel_config fine = converged_config(&cfg);
    run(&fine, hf, NULL);
    double w[RUNS];
    for (int r = 0; r < RUNS; r++)
        w[r] = run(&cfg, h, &st);
    printf("strong acid 1D, %d+%d cells, rtol %g, atol %g, to t = %g with %d output rows\n",
           cfg.grid.gel_cells, cfg.grid.sup_cells, cfg.solver.rtol, cfg.solver.atol, cfg.run.t_end, rows + 1);
    printf("  median wall time in-process : %.2f ms (%d runs)\n", 1e3 * bench_median(w, RUNS), RUNS);
    if (gelview)
        printf("  median whole gelview process: %.2f ms (%d runs, CSV to a file in /tmp)\n",
               1e3 * process_median(gelview, argv[1]), RUNS);
    print_counters(&st);
    printf("  max |h - h_fine| = %.2e (fine: %d+%d cells, rtol %g)\n", max_diff(h, hf, rows + 1),
           fine.grid.gel_cells, fine.grid.sup_cells, fine.solver.rtol);
    work_precision(&cfg, hf, rows);
    free(h);
    free(hf);
    return 0;
}
