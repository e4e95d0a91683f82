/* Restarted GMRES with right preconditioning, for the Newton steps of the 2D solver:
 * A x = b with A applied matrix-free and P^-1 a per-mode direct solve. The preconditioned
 * vectors Z = P^-1 V are kept (as in flexible GMRES), so the solution x = Z y needs no
 * further preconditioner solve. */
#ifndef GMRES_H
#define GMRES_H

#include "gel_error.h"

enum { GMRES_MAX_RESTART = 64 }; /* the orthogonalization's per-step scratch is on the stack */

typedef struct {
    int n, restart;
    double *V;            /* (restart + 1) Krylov vectors of length n */
    double *Z;            /* restart preconditioned vectors P^-1 V_j */
    double *H;            /* Hessenberg matrix, (restart + 1) x restart */
    double *cs, *sn, *g, *y, *x;
} gmres_work;

typedef struct {
    void *ctx;
    void (*apply)(void *ctx, const double *x, double *Ax);     /* Ax = A x */
    /* z = P^-1 v and Az = A z, in one call so that an operator made of blocks can take
     * each block's solve and product together */
    gel_status (*precondition_apply)(void *ctx, const double *v, double *z, double *Az,
                                     gel_error *err);
    /* threads of the vector sweeps, asked before each (NULL: one); the results do not
     * depend on it */
    int (*threads)(void *ctx);
} gmres_operator;

/* restart: 1 .. GMRES_MAX_RESTART. */
gel_status gmres_alloc(gmres_work *w, int n, int restart, gel_error *err);
void gmres_free(gmres_work *w);

/* Solves A x = b from x = 0 until ||b - A x|| <= rtol ||b|| or max_iters iterations; b is
 * overwritten with x. *iters gets the iterations taken. Not converging within max_iters is an
 * error (GEL_ESOLVE, with the residual reached), and so is a non-finite residual (GEL_ENAN):
 * max_iters bounds the work of one solve, so a degenerate state fails instead of spinning. */
gel_status gmres_solve(gmres_work *w, const gmres_operator *op, double *b, double rtol,
                       int max_iters, int *iters, gel_error *err);

#endif
