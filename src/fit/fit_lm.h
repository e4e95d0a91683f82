/* Weighted least squares of a measured curve (fit_data.h) by MINPACK's Levenberg-Marquardt
 * (lmder): residuals (model - data) / sigma at the data's times from an adaptive run, the
 * Jacobian by central differences of runs that replay that run's step sequence (smooth in
 * the parameters; never two adaptive runs), bounds honoured through x = lo + (hi - lo)
 * (1 + sin u) / 2. The covariance is (J^T J)^-1 at the result (MINPACK's qrfac and covar),
 * scaled by chi2 / dof when a series has no sigma column. */
#ifndef FIT_LM_H
#define FIT_LM_H

#include <stdio.h>

#include "fit_eval.h"
#include "model_choice.h"

typedef struct {
    double x[FIT_MAX_FREE], stderr_[FIT_MAX_FREE], ci95[FIT_MAX_FREE][2];
    double corr[FIT_MAX_FREE][FIT_MAX_FREE];
    int unidentifiable[FIT_MAX_FREE];
    char why[FIT_MAX_FREE][160];     /* why a parameter is flagged ("" if not) */
    double chi2;
    long dof, evaluations, jacobians;
    int converged, info;
    char message[200];
    double *residual[FIT_SERIES];    /* at the data's times, weighted (free: fit_result_free) */
    double *model[FIT_SERIES];
} fit_result;

typedef struct {
    int threads;                     /* runs at once (0: every core) */
    FILE *progress;                  /* one line per iteration (NULL: none) */
} fit_opts;

/* IO_OK with *r (a run that fails at the start point: IO_EFAIL with its reason). */
io_status fit_least_squares(const fit_spec *s, const fit_data *d, const fit_opts *o,
                            fit_result *r, io_error *err);
void fit_result_free(fit_result *r);

/* The Jacobian d(model)/dx (unweighted; m rows of the data's residual order, column-major)
 * at x by central differences through x's replayed steps, relative step rel: for tests. */
io_status fit_jacobian(const fit_problem *p, const double *x, double rel, int threads,
                       double *jac, io_error *err);

#endif
