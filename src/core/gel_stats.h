#ifndef GEL_STATS_H
#define GEL_STATS_H

/* Work counters since creation. */
typedef struct {
    long steps;            /* accepted steps */
    long rejected;         /* steps rejected by the error test */
    long newton_iters;     /* Newton iterations, all stages */
    long newton_fails;     /* stage solves that did not converge, or steps the model's
                              callbacks refused (GEL_RETRY): step retried */
    long jac_evals;        /* analytic Jacobian evaluations */
    long factorizations;   /* full numeric factorizations (klu_factor) */
    long refactorizations; /* numeric refactorizations with the old pivots (klu_refactor) */
    long rhs_evals;        /* right-hand side evaluations */
    long solves;           /* solves with the factored (preconditioning) matrices */
    long krylov_iters;     /* GMRES iterations (2D) */
    double dt;             /* last accepted step */
} gel_stats;

/* The counters as doubles, for checkpoints. */
enum { GEL_STATS_PACKED = 11 };
void gel_stats_pack(const gel_stats *st, double *buf);
void gel_stats_unpack(gel_stats *st, const double *buf);

#endif
