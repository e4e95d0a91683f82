/* gelview-bench: work-precision, convergence and stability of the integrators on the paper's
 * scenes. Shared types of the runner (run.c, cvode_run.c), the sweeps (sweep.c) and the
 * command (main.c). */
#ifndef BENCH_H
#define BENCH_H

#include <stdio.h>

#include "gel1d.h"
#include "gel_config.h"
#include "gel_stats.h"

/* What a run is integrated with: the core's solver (method chosen by the config) or CVODE. */
typedef enum { ENGINE_CORE, ENGINE_CVODE } bench_engine;

/* h at every output time (nx points per row in 2D, 1 in 1D) and the bound-copper total. */
typedef struct {
    int rows, nx;
    double dt_out;
    double *h;    /* h[k * nx + j] at t = k * dt_out */
    double *bcu;  /* integral of b over the gel (2D: mean over x) */
} bench_trace;

int bench_trace_alloc(bench_trace *tr, int rows, int nx, double dt_out);
void bench_trace_free(bench_trace *tr);

/* One run from t = 0 to cfg->run.t_end with outputs every dt_out. */
typedef struct {
    const gel_config *cfg;
    bench_engine engine;
    double dt_out;
    bench_trace *trace;   /* NULL: a timed run, which records nothing */
    int classify;         /* 1: also look for negative concentrations and oscillation */
    double wall_limit;    /* seconds; a run still going then stops as "timeout" (0: none) */
} bench_run_opts;

typedef struct {
    int ok;               /* 1: reached t_end with no failure */
    char fail[64];        /* failure class when !ok: blowup, negative, oscillation, newton,
                             solver, timeout, setup */
    double t_fail;
    gel_stats stats;      /* core counters, or CVODE's mapped onto them */
    long unknowns;
    double wall;
    double cpu;           /* CPU time of this process over the run: what the wall time is
                             on an idle machine (the runs are single-threaded) */
} bench_result;

double bench_cpu_seconds(void);

void bench_run(const bench_run_opts *o, bench_result *r);
/* The predicted explicit limits of cfg's grid: min over gel cells of dz^2 / (2 xi_a), and
 * 1 / (r phi_star). */
void bench_limits(const gel_config *cfg, double *diffusion, double *reaction);

/* CVODE (BDF 1-5, KLU) on the 1D column's finite volumes; 0 if built without SUNDIALS. */
int bench_have_cvode(void);
void bench_run_cvode(const bench_run_opts *o, bench_result *r);

/* Shared by both runners: the failure tests on one output row (blow-up always; oscillation
 * when osc is given), and the sign test against a species' scale. */
typedef struct {
    int alternations;     /* consecutive sign changes of dh so far */
    double last_dh;
} bench_osc;
const char *bench_check_row(const double *h, int nx, double h_prev, bench_osc *osc);
double bench_species_scale(const gel_config *cfg, gel_field f);
int bench_negative(const double *v, size_t n, double floor);

/* Command-line settings. */
typedef struct {
    const char *out_dir;
    const char *preset_dir;
    const char *gp_dir;
    const char *only_scene;  /* NULL: all */
    int quick;
    int fresh;               /* recompute the cached references */
    int charts_only;         /* redraw the charts from the CSVs already in out_dir */
    FILE *summary;           /* the closing table, printed when everything is done */
    int argc;                /* the command line, for the results' provenance records */
    char **argv;
} bench_settings;

#endif
