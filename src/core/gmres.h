/* Restarted GMRES with right preconditioning, for the Newton steps of the 2D solver:
 * A x = b with A applied matrix-free and P^-1 a per-mode direct solve. */
#ifndef GMRES_H
#define GMRES_H

#include "gel_error.h"

typedef struct {
    int n, restart;
    double *V;            /* (restart + 1) Krylov vectors of length n */
    double *H;            /* Hessenberg matrix, (restart + 1) x restart */
    double *cs, *sn, *g, *y, *w, *x;
} gmres_work;

typedef struct {
    void *ctx;
    void (*apply)(void *ctx, const double *x, double *Ax);     /* Ax = A x */
    gel_status (*precondition)(void *ctx, double *x, gel_error *err); /* x = P^-1 x */
    int threads; /* of the vector sweeps (0: one); the results do not depend on it */
} gmres_operator;

gel_status gmres_alloc(gmres_work *w, int n, int restart, gel_error *err);
void gmres_free(gmres_work *w);

/* Solves A x = b from x = 0 until ||b - A x|| <= rtol ||b|| or max_iters iterations; b is
 * overwritten with x. *iters gets the iterations taken. Not converging within max_iters is an
 * error (GEL_ESOLVE, with the residual reached), and so is a non-finite residual (GEL_ENAN):
 * max_iters bounds the work of one solve, so a degenerate state fails instead of spinning. */
gel_status gmres_solve(gmres_work *w, const gmres_operator *op, double *b, double rtol,
                       int max_iters, int *iters, gel_error *err);

#endif
