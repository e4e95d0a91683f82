#include "sparse.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    int col, row, k;
} entry;

/* Stable counting sort of in[0..total) into out by row (by_col 0) or column; count: n + 1
 * ints of scratch. */
static void counting_sort(const entry *in, entry *out, int total, int n, int by_col, int *count)
{
    memset(count, 0, sizeof(int) * (size_t)(n + 1));
    for (int j = 0; j < total; j++)
        count[(by_col ? in[j].col : in[j].row) + 1]++;
    for (int i = 0; i < n; i++)
        count[i + 1] += count[i];
    for (int j = 0; j < total; j++)
        out[count[by_col ? in[j].col : in[j].row]++] = in[j];
}

/* e in (column, row, k) order: by row, then stably by column, in two counting passes: a
 * comparison sort of a column's few thousand entries dominated gel1d_create. */
static gel_status sort_entries(entry *e, int total, int n)
{
    entry *tmp = malloc(sizeof(entry) * (size_t)(total > 0 ? total : 1));
    int *count = malloc(sizeof(int) * (size_t)(n + 1));
    if (!tmp || !count) {
        free(tmp);
        free(count);
        return GEL_ENOMEM;
    }
    counting_sort(e, tmp, total, n, 0, count);
    counting_sort(tmp, e, total, n, 1, count);
    free(tmp);
    free(count);
    return GEL_OK;
}

static gel_status pattern_alloc(sp_pattern *p, int n, int n_emit, int max_nnz)
{
    p->Ap = malloc(sizeof(int) * (size_t)(n + 1));
    p->Ai = malloc(sizeof(int) * (size_t)max_nnz);
    p->slot = malloc(sizeof(int) * (size_t)(n_emit > 0 ? n_emit : 1));
    p->diag = malloc(sizeof(int) * (size_t)n);
    return (p->Ap && p->Ai && p->slot && p->diag) ? GEL_OK : GEL_ENOMEM;
}

gel_status sp_pattern_build(sp_pattern *p, int n, int n_emit, const int *rows, const int *cols,
                            gel_error *err)
{
    int total = n_emit + n; /* contributions plus one explicit diagonal per row */
    entry *e = malloc(sizeof(entry) * (size_t)total);
    *p = (sp_pattern){ .n = n, .n_emit = n_emit };
    if (!e || pattern_alloc(p, n, n_emit, total) != GEL_OK) {
        free(e);
        sp_pattern_free(p);
        return gel_fail(err, GEL_ENOMEM, NAN, "sparse pattern: out of memory");
    }
    for (int k = 0; k < n_emit; k++)
        e[k] = (entry){ cols[k], rows[k], k };
    for (int i = 0; i < n; i++)
        e[n_emit + i] = (entry){ i, i, n_emit + i };
    if (sort_entries(e, total, n) != GEL_OK) {
        free(e);
        sp_pattern_free(p);
        return gel_fail(err, GEL_ENOMEM, NAN, "sparse pattern: out of memory");
    }
    int nnz = 0;
    memset(p->Ap, 0, sizeof(int) * (size_t)(n + 1));
    for (int j = 0; j < total; j++) {
        int fresh = j == 0 || e[j].col != e[j - 1].col || e[j].row != e[j - 1].row;
        if (fresh) {
            p->Ai[nnz] = e[j].row;
            p->Ap[e[j].col + 1]++;
            nnz++;
        }
        if (e[j].k < n_emit)
            p->slot[e[j].k] = nnz - 1;
        else
            p->diag[e[j].row] = nnz - 1;
    }
    for (int c = 0; c < n; c++)
        p->Ap[c + 1] += p->Ap[c];
    p->nnz = nnz;
    free(e);
    return GEL_OK;
}

void sp_pattern_free(sp_pattern *p)
{
    free(p->Ap);
    free(p->Ai);
    free(p->slot);
    free(p->diag);
    p->Ap = p->Ai = p->slot = p->diag = NULL;
}

/* KLU's status after a failed call, by what it means: out of memory is not a singular
 * matrix, and the user needs to know which. */
static gel_status klu_failed(const sp_solver *s, const char *call, gel_error *err)
{
    int status = s->common.status;
    if (status == KLU_OUT_OF_MEMORY || status == KLU_TOO_LARGE)
        return gel_fail(err, GEL_ENOMEM, NAN, "%s failed: out of memory (KLU status %d)", call,
                        status);
    if (status == KLU_SINGULAR || status == KLU_OK)
        return gel_fail(err, GEL_ESOLVE, NAN, "%s failed: matrix singular (KLU status %d)",
                        call, status);
    return gel_fail(err, GEL_ESOLVE, NAN, "%s failed (KLU status %d)", call, status);
}

gel_status sp_solver_init(sp_solver *s, const sp_pattern *pat, gel_error *err)
{
    memset(s, 0, sizeof *s);
    s->pat = pat;
    klu_defaults(&s->common);
    s->Ax = calloc((size_t)pat->nnz, sizeof(double));
    if (!s->Ax)
        return gel_fail(err, GEL_ENOMEM, NAN, "sparse solver: out of memory");
    s->symbolic = klu_analyze(pat->n, pat->Ap, pat->Ai, &s->common);
    if (!s->symbolic)
        return klu_failed(s, "klu_analyze", err);
    return GEL_OK;
}

/* Pivots of an earlier factorization can go bad as values change; a tiny reciprocal
 * condition estimate (cheap: from U's diagonal) triggers a fresh factorization. */
static int pivots_still_good(sp_solver *s)
{
    if (!klu_rcond(s->symbolic, s->numeric, &s->common))
        return 0;
    return s->common.rcond > 1e-13;
}

gel_status sp_solver_factor(sp_solver *s, int *full, gel_error *err)
{
    const sp_pattern *p = s->pat;
    if (s->numeric) {
        if (klu_refactor(p->Ap, p->Ai, s->Ax, s->symbolic, s->numeric, &s->common) &&
            pivots_still_good(s)) {
            *full = 0;
            return GEL_OK;
        }
        klu_free_numeric(&s->numeric, &s->common);
    }
    *full = 1;
    s->numeric = klu_factor(p->Ap, p->Ai, s->Ax, s->symbolic, &s->common);
    if (!s->numeric || s->common.status == KLU_SINGULAR)
        return klu_failed(s, "klu_factor", err);
    return GEL_OK;
}

gel_status sp_solver_solve(sp_solver *s, double *b, gel_error *err)
{
    return sp_solver_solve_many(s, b, 1, err);
}

gel_status sp_solver_solve_many(sp_solver *s, double *b, int nrhs, gel_error *err)
{
    if (!klu_solve(s->symbolic, s->numeric, s->pat->n, nrhs, b, &s->common))
        return klu_failed(s, "klu_solve", err);
    return GEL_OK;
}

void sp_solver_free(sp_solver *s)
{
    if (s->numeric)
        klu_free_numeric(&s->numeric, &s->common);
    if (s->symbolic)
        klu_free_symbolic(&s->symbolic, &s->common);
    free(s->Ax);
    s->Ax = NULL;
}

void sp_emit_exchange(sp_sink *sk, int l, int r, double T, double wl, double wr)
{
    sp_emit(sk, l, l, -T / wl);
    sp_emit(sk, l, r, T / wl);
    sp_emit(sk, r, r, -T / wr);
    sp_emit(sk, r, l, T / wr);
}
