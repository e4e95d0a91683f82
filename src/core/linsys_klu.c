#include "linsys_klu.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

gel_status linsys_klu_init(linsys_klu *ls, const sp_pattern *pattern, void *ctx,
                           gel_status (*jac)(void *, const double *, double *, gel_error *),
                           gel_error *err)
{
    memset(ls, 0, sizeof *ls);
    ls->pattern = pattern;
    ls->ctx = ctx;
    ls->jac = jac;
    ls->contrib = calloc((size_t)(pattern->n_emit > 0 ? pattern->n_emit : 1), sizeof(double));
    if (!ls->contrib)
        return gel_fail(err, GEL_ENOMEM, NAN, "linear solver: out of memory");
    gel_status st = sp_solver_init(&ls->lin, pattern, err);
    /* No row scaling: the column's matrices are I - gdt J with a unit diagonal, already
     * balanced; scaling cost time and left the accuracy test's errors as they were. */
    ls->lin.common.scale = -1;
    ls->lin.flat = 1;
    return st;
}

void linsys_klu_free(linsys_klu *ls)
{
    free(ls->contrib);
    ls->contrib = NULL;
    sp_solver_free(&ls->lin);
}

static gel_status setup(void *ctx, const double *y, int new_jac, double gdt, gel_stats *st,
                        gel_error *err)
{
    linsys_klu *ls = ctx;
    const sp_pattern *p = ls->pattern;
    if (new_jac) {
        gel_status r = ls->jac(ls->ctx, y, ls->contrib, err);
        if (r > 0 && err) /* J at the step's start or a fixed step's iterate: no retry */
            err->code = GEL_EDOMAIN;
        if (r != GEL_OK)
            return r > 0 ? GEL_EDOMAIN : r;
        st->jac_evals++;
    }
    double *Ax = ls->lin.Ax;
    memset(Ax, 0, sizeof(double) * (size_t)p->nnz);
    for (int k = 0; k < p->n_emit; k++)
        Ax[p->slot[k]] -= gdt * ls->contrib[k];
    for (int q = 0; q < ls->n_elim; q++) /* -A, not -gdt A */
        Ax[p->slot[ls->elim_k[q]]] += (gdt - 1.0) * ls->contrib[ls->elim_k[q]];
    for (int i = 0; i < p->n; i++)
        Ax[p->diag[i]] += 1.0;
    int full = 0;
    gel_status s = sp_solver_factor(&ls->lin, &full, err);
    if (s == GEL_OK && full)
        st->factorizations++;
    else if (s == GEL_OK)
        st->refactorizations++;
    return s;
}

static gel_status solve(void *ctx, const double *Y, double gdt, double *b, gel_stats *st,
                        gel_error *err)
{
    (void)Y;
    (void)gdt;
    linsys_klu *ls = ctx;
    st->solves++;
    for (int q = 0; q < ls->n_elim; q++) /* (I - A) b: A's columns are rows it leaves alone */
        b[ls->elim_row[q]] -= ls->contrib[ls->elim_k[q]] * b[ls->elim_col[q]];
    return sp_solver_solve(&ls->lin, b, err);
}

void linsys_klu_eliminate(linsys_klu *ls, int n, const int *k, const int *row, const int *col)
{
    ls->n_elim = n;
    ls->elim_k = k, ls->elim_row = row, ls->elim_col = col;
}

ode_linsys linsys_klu_view(linsys_klu *ls)
{
    return (ode_linsys){ .ctx = ls, .setup = setup, .solve = solve };
}
