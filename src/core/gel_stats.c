#include "gel_stats.h"

void gel_stats_pack(const gel_stats *st, double *b)
{
    const long *v[] = { &st->steps, &st->rejected, &st->newton_iters, &st->newton_fails,
                        &st->jac_evals, &st->factorizations, &st->refactorizations,
                        &st->rhs_evals, &st->solves, &st->krylov_iters };
    for (int i = 0; i < 10; i++)
        b[i] = (double)*v[i];
    b[10] = st->dt;
}

void gel_stats_unpack(gel_stats *st, const double *b)
{
    long *v[] = { &st->steps, &st->rejected, &st->newton_iters, &st->newton_fails,
                  &st->jac_evals, &st->factorizations, &st->refactorizations, &st->rhs_evals,
                  &st->solves, &st->krylov_iters };
    for (int i = 0; i < 10; i++)
        *v[i] = (long)b[i];
    st->dt = b[10];
}
