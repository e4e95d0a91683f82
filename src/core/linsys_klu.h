/* The stage matrix I - gdt J of an ODE with an analytic sparse Jacobian: KLU analyses the
 * pattern once and chooses the pivots; each setup refactors on them when it can, in the flat
 * factors of sparse.h (KLU's own refactorization and solve cost about twice as much on the
 * column's nearly tridiagonal blocks). The column's band is narrow but sparse inside: banded
 * and block-tridiagonal solves, which store the whole band, were no faster
 * (docs/benchmarks.md). */
#ifndef LINSYS_KLU_H
#define LINSYS_KLU_H

#include "ode.h"
#include "sparse.h"

typedef struct {
    const sp_pattern *pattern;
    void *ctx;
    /* Writes the Jacobian's contributions, in the order the pattern was built from; a
     * failure (a state outside the model's domain) in err. */
    gel_status (*jac)(void *ctx, const double *y, double *contrib, gel_error *err);
    double *contrib;   /* contributions at the last evaluation */
    sp_solver lin;
    /* J = (I + A) J0 (linsys_klu_eliminate): contributions elim_k[q] are A's entries, at
     * row elim_row[q], column elim_col[q]; the rest are J0's. */
    int n_elim;
    const int *elim_k, *elim_row, *elim_col;
} linsys_klu;

gel_status linsys_klu_init(linsys_klu *ls, const sp_pattern *pattern, void *ctx,
                           gel_status (*jac)(void *, const double *, double *, gel_error *),
                           gel_error *err);
void linsys_klu_free(linsys_klu *ls);
/* The Jacobian as J = (I + A) J0 with A^2 = 0 (A's columns are rows of J0 that A leaves
 * alone): the matrix factored is (I - A)(I - gdt J) = I - A - gdt J0, whose factors lack
 * the fill of A J0 (rows that copy a multiple of another row), and each right-hand side is
 * multiplied by I - A before the solve. The arrays are the caller's and must outlive ls. */
void linsys_klu_eliminate(linsys_klu *ls, int n, const int *k, const int *row, const int *col);
/* The ode_linsys view of it, for ode_problem.lin. */
ode_linsys linsys_klu_view(linsys_klu *ls);

#endif
