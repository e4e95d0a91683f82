#include "gel_stats.h"

/* Every counter is packed: a field added to gel_stats must be added here too. */
_Static_assert(sizeof(gel_stats) == (GEL_STATS_PACKED - 1) * sizeof(long) + sizeof(double),
               "GEL_STATS_PACKED counts gel_stats' fields: the longs, then dt");
enum { N_COUNTERS = GEL_STATS_PACKED - 1 };

void gel_stats_pack(const gel_stats *st, double *b)
{
    const long *v[] = { &st->steps, &st->rejected, &st->newton_iters, &st->newton_fails,
                        &st->jac_evals, &st->factorizations, &st->refactorizations,
                        &st->rhs_evals, &st->solves, &st->krylov_iters };
    _Static_assert(sizeof v / sizeof v[0] == N_COUNTERS, "every counter packed");
    for (int i = 0; i < N_COUNTERS; i++)
        b[i] = (double)*v[i];
    b[N_COUNTERS] = st->dt;
}

void gel_stats_unpack(gel_stats *st, const double *b)
{
    long *v[] = { &st->steps, &st->rejected, &st->newton_iters, &st->newton_fails,
                  &st->jac_evals, &st->factorizations, &st->refactorizations, &st->rhs_evals,
                  &st->solves, &st->krylov_iters };
    _Static_assert(sizeof v / sizeof v[0] == N_COUNTERS, "every counter unpacked");
    for (int i = 0; i < N_COUNTERS; i++)
        *v[i] = (long)b[i];
    st->dt = b[N_COUNTERS];
}
