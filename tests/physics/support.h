/* Shared helpers of the physics tests: run the 1D column on a fixed output grid and check. */
#ifndef TEST_SUPPORT_H
#define TEST_SUPPORT_H

#include "derived.h"
#include "gel1d.h"

typedef struct {
    int n;              /* rows, t = k * dt for k < n */
    double dt;
    gel_outputs *row;
    gel_stats stats;
} series;

/* Runs cfg from 0 to t_end with outputs every dt; exits the test with a message on failure. */
/* The 1D reference: 4x the cells (the first supernatant cell 4x smaller) and 1000x tighter
 * tolerances than cfg. */
gel_config converged_config(const gel_config *cfg);

void run_series(const gel_config *cfg, double t_end, double dt, series *out);
void series_free(series *s);
/* Largest |h_a - h_b| over the common rows (same dt). */
double series_max_dh(const series *a, const series *b);

/* Solves a x = b in place by Gaussian elimination with partial pivoting (a: n x n,
 * row-major, destroyed; b: the solution on return). For small reference problems. */
void dense_solve(double *a, double *b, int n);

/* Records a failed check (printing what, got and the bound); returns the condition. */
int check(int ok, const char *what, double got, const char *bound);
/* Exit status for main: 0 when every check passed. */
int checks_result(void);
/* check(|got - want| <= tol), the bound printed as "want +- tol". */
void check_near(const char *what, double got, double want, double tol);
/* The derived quantities of cfg run from 0 to cfg->run.t_end (1D or 2D); a failure is a
 * failed check and zeros. */
derived_result run_derived(const gel_config *cfg);

#endif
