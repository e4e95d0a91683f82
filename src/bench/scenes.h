/* The scenes the benchmark sweeps, the methods it drives, and the rows it writes. */
#ifndef BENCH_SCENES_H
#define BENCH_SCENES_H

#include "bench.h"

enum { BENCH_LIST_MAX = 12 };
typedef struct {
    int n;
    double v[BENCH_LIST_MAX];
} bench_list;

typedef struct {
    const char *name;       /* preset file name, also the CSV's name */
    double t_end, dt_out;   /* of the benchmark (may be shorter than the preset's) */
    int nx;                 /* 2D: points in x of the tolerance and step sweeps */
    bench_list rtols;       /* adaptive methods */
    bench_list dts;         /* fixed-step methods: multiples or divisors of dt_out */
    bench_list cells;       /* gel cells (supernatant scaled alike), at conv_rtol */
    bench_list modes;       /* 2D: nx, at conv_rtol */
    double conv_rtol;
    double ref_cells;       /* reference: cells times this */
    int ref_nx;             /* 2D reference nx (a multiple of every swept nx) */
    double ref_rtol;
    int runs;               /* timed runs per point */
    double wall_limit;      /* s: a run that takes longer stops as "timeout" */
    int stab_nx;            /* 2D: nx of the stability probes */
    int stab_steps;         /* a probe runs to min(t_end, stab_steps * dt) */
    double stab_dt_max;
    const char *preset;     /* the preset's file name (NULL: name) */
    int finite;             /* model.mechanics = finite, the default method only, no probes */
} bench_scene;

typedef struct {
    const char *name;
    int code;               /* solver.method; -1: not the core's */
    bench_engine engine;
    int adaptive;           /* swept over rtol (else over fixed steps) */
    int fixed;
    double stab_dt0;        /* the stability probes start here (fixed-step methods) */
} bench_method;

typedef struct {
    char scene[32], method[32], sweep[8], setting[8], status[64];
    double value;
    int gel_cells, sup_cells, nx, runs;
    long unknowns;
    gel_stats stats;
    double median_s, median_cpu_s, err_h, err_bcu;
    double err_h_time;      /* 1D, base grid: against the same grid at the reference tolerance */
} bench_row;

const bench_method *bench_methods(int *n);
int bench_method_available(const bench_method *m, int dimension);
int bench_with_method(gel_config *cfg, const bench_method *m, double setting);
void bench_scale_cells(gel_config *cfg, double f);
void bench_errors(const bench_trace *run, const bench_trace *ref, double *eh, double *eb);
/* Creates DIR/NAME with header; with only_scene, the rows of the other scenes already there
 * are kept (a --scene run replaces its own rows of the shared tables). */
int bench_open_out(const char *dir, const char *name, FILE **f, const char *header,
                   const char *only_scene);

void bench_summary_header(FILE *f);
int bench_sweep_scene(const bench_settings *set, const bench_scene *sc, const gel_config *base,
                      const bench_trace *ref, FILE *orders);

/* The converged reference of a scene (cached in OUT/cache), after checking it against one
 * refinement level less; the check is written to ref_csv. */
int bench_reference(const bench_settings *set, const bench_scene *sc, const gel_config *base,
                    bench_trace *ref, FILE *ref_csv);

/* Largest stable fixed step of every fixed-step method, and how it fails beyond. */
void bench_stability(const bench_settings *set, const bench_scene *sc, const gel_config *base,
                     FILE *stab_csv);

#endif
