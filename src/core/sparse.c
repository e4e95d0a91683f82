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
static const double RCOND_MIN = 1e-13;

static int pivots_still_good(sp_solver *s)
{
    if (!klu_rcond(s->symbolic, s->numeric, &s->common))
        return 0;
    return s->common.rcond > RCOND_MIN;
}

/* ---- sp_lu: the flat factors */

static void lu_free(sp_lu *f)
{
    int **ints[] = { &f->R, &f->P, &f->Q, &f->Ap, &f->Asrc, &f->Arow, &f->Fp, &f->Fsrc,
                     &f->Fi, &f->Lp, &f->Li, &f->Up, &f->Ui, &f->Sp, &f->Sto, &f->Sfrom };
    double **reals[] = { &f->Fx, &f->Lx, &f->Ux, &f->dinv, &f->Sx, &f->X, &f->W };
    for (size_t k = 0; k < sizeof ints / sizeof ints[0]; k++) {
        free(*ints[k]);
        *ints[k] = NULL;
    }
    for (size_t k = 0; k < sizeof reals / sizeof reals[0]; k++) {
        free(*reals[k]);
        *reals[k] = NULL;
    }
    f->n = 0;
}

static int *ints_of(size_t n) { return malloc(sizeof(int) * (n > 0 ? n : 1)); }
static double *reals_of(size_t n) { return calloc(n > 0 ? n : 1, sizeof(double)); }

/* Column j's off-diagonal entries of a factor in KLU's extraction (Xp, Xi) into (p, i),
 * rows ascending (insertion sort: a column holds a few). */
static int strip_diagonal(int n, const int *Xp, const int *Xi, int *p, int *i)
{
    int q = 0;
    for (int j = 0; j < n; j++) {
        p[j] = q;
        for (int r = Xp[j]; r < Xp[j + 1]; r++) {
            if (Xi[r] == j)
                continue;
            int at = q++;
            for (; at > p[j] && i[at - 1] > Xi[r]; at--)
                i[at] = i[at - 1];
            i[at] = Xi[r];
        }
    }
    p[n] = q;
    return q;
}

/* Each permuted column's entries of A, split into its block (A) and above it (F). */
static void lu_split_columns(sp_lu *f, const sp_pattern *pat, const int *pinv, const int *blk)
{
    int na = 0, nf = 0;
    for (int k = 0; k < f->n; k++) {
        f->Ap[k] = na, f->Fp[k] = nf;
        int j = f->Q[k];
        for (int q = pat->Ap[j]; q < pat->Ap[j + 1]; q++) {
            int row = pinv[pat->Ai[q]];
            if (blk[row] == blk[k])
                f->Asrc[na] = q, f->Arow[na++] = row;
            else
                f->Fsrc[nf] = q, f->Fi[nf++] = row;
        }
    }
    f->Ap[f->n] = na, f->Fp[f->n] = nf;
}

/* The solve's update streams (sp_lu's Sp ..): their order and sources; lu_refactor writes
 * the values. */
static void lu_streams(sp_lu *f)
{
    int q = 0;
    for (int b = 0; b < f->nblocks; b++) {
        int k1 = f->R[b], k2 = f->R[b + 1];
        f->Sp[3 * b] = q;
        for (int k = k1; k < k2; k++)
            for (int r = f->Lp[k]; r < f->Lp[k + 1]; r++)
                f->Sto[q] = f->Li[r], f->Sfrom[q++] = k;
        f->Sp[3 * b + 1] = q;
        for (int k = k2 - 1; k >= k1; k--)
            for (int r = f->Up[k]; r < f->Up[k + 1]; r++)
                f->Sto[q] = f->Ui[r], f->Sfrom[q++] = k;
        f->Sp[3 * b + 2] = q;
        for (int k = k1; k < k2; k++)
            for (int r = f->Fp[k]; r < f->Fp[k + 1]; r++)
                f->Sto[q] = f->Fi[r], f->Sfrom[q++] = k;
    }
    f->Sp[3 * f->nblocks] = q;
}

/* The stream's values from the factors. */
static void lu_stream_values(sp_lu *f)
{
    for (int b = 0; b < f->nblocks; b++) {
        int k1 = f->R[b], k2 = f->R[b + 1], q = f->Sp[3 * b];
        for (int r = f->Lp[k1]; r < f->Lp[k2]; r++)
            f->Sx[q++] = f->Lx[r];
        for (int k = k2 - 1; k >= k1; k--)
            for (int r = f->Up[k]; r < f->Up[k + 1]; r++)
                f->Sx[q++] = f->Ux[r] * f->dinv[k];
        for (int r = f->Fp[k1]; r < f->Fp[k2]; r++)
            f->Sx[q++] = f->Fx[r];
    }
}

/* The flat factors' structure from KLU's factorization (its values come with lu_refactor). */
static int lu_build(sp_lu *f, const sp_pattern *pat, klu_symbolic *S, klu_numeric *N,
                    klu_common *c)
{
    size_t n = (size_t)pat->n, lnz = (size_t)N->lnz, unz = (size_t)N->unz;
    int *Lp = ints_of(n + 1), *Li = ints_of(lnz), *Up = ints_of(n + 1), *Ui = ints_of(unz);
    int *pinv = ints_of(n), *blk = ints_of(n);
    double *Lx = reals_of(lnz), *Ux = reals_of(unz);
    *f = (sp_lu){ .n = pat->n, .nblocks = S->nblocks, .R = ints_of((size_t)S->nblocks + 1),
                  .P = ints_of(n), .Q = ints_of(n), .Ap = ints_of(n + 1),
                  .Asrc = ints_of((size_t)pat->nnz), .Arow = ints_of((size_t)pat->nnz),
                  .Fp = ints_of(n + 1), .Fsrc = ints_of((size_t)pat->nnz),
                  .Fi = ints_of((size_t)pat->nnz), .Lp = ints_of(n + 1), .Li = ints_of(lnz),
                  .Up = ints_of(n + 1), .Ui = ints_of(unz), .Fx = reals_of((size_t)pat->nnz),
                  .Lx = reals_of(lnz), .Ux = reals_of(unz), .dinv = reals_of(n),
                  .X = reals_of(n), .W = reals_of(n) };
    int ok = Lp && Li && Up && Ui && pinv && blk && Lx && Ux && f->R && f->P && f->Q &&
             f->Ap && f->Asrc && f->Arow && f->Fp && f->Fsrc && f->Fi && f->Lp && f->Li &&
             f->Up && f->Ui && f->Fx && f->Lx && f->Ux && f->dinv && f->X && f->W &&
             klu_extract(N, S, Lp, Li, Lx, Up, Ui, Ux, NULL, NULL, NULL, f->P, f->Q, NULL,
                         f->R, c);
    if (ok) {
        for (int k = 0; k < f->n; k++)
            pinv[f->P[k]] = k;
        for (int b = 0; b < f->nblocks; b++)
            for (int k = f->R[b]; k < f->R[b + 1]; k++)
                blk[k] = b;
        strip_diagonal(f->n, Lp, Li, f->Lp, f->Li);
        strip_diagonal(f->n, Up, Ui, f->Up, f->Ui);
        lu_split_columns(f, pat, pinv, blk);
        size_t ns = (size_t)f->Lp[f->n] + (size_t)f->Up[f->n] + (size_t)f->Fp[f->n];
        f->Sp = ints_of(3 * (size_t)f->nblocks + 1);
        f->Sto = ints_of(ns), f->Sfrom = ints_of(ns), f->Sx = reals_of(ns);
        ok = f->Sp && f->Sto && f->Sfrom && f->Sx;
    }
    if (ok) {
        lu_streams(f);
    } else {
        lu_free(f);
    }
    free(Lp), free(Li), free(Up), free(Ui), free(pinv), free(blk), free(Lx), free(Ux);
    return ok;
}

/* Left-looking LU of Ax on the fixed pattern, as klu_refactor; returns 0 when the pivots
 * went bad (KLU's estimate: the smallest over the largest |U_kk|). */
static int lu_refactor(sp_lu *f, const double *Ax)
{
    double *X = f->X, dmin = INFINITY, dmax = 0;
    for (int k = 0; k < f->n; k++) {
        for (int p = f->Ap[k]; p < f->Ap[k + 1]; p++)
            X[f->Arow[p]] = Ax[f->Asrc[p]];
        for (int q = f->Up[k]; q < f->Up[k + 1]; q++) {
            int j = f->Ui[q];
            double u = X[j];
            X[j] = 0.0;
            f->Ux[q] = u;
            for (int r = f->Lp[j]; r < f->Lp[j + 1]; r++)
                X[f->Li[r]] -= f->Lx[r] * u;
        }
        double d = X[k], inv = 1.0 / d;
        X[k] = 0.0;
        dmin = fmin(dmin, fabs(d)), dmax = fmax(dmax, fabs(d));
        f->dinv[k] = inv;
        for (int r = f->Lp[k]; r < f->Lp[k + 1]; r++) {
            f->Lx[r] = X[f->Li[r]] * inv;
            X[f->Li[r]] = 0.0;
        }
    }
    for (int p = 0; p < f->Fp[f->n]; p++)
        f->Fx[p] = Ax[f->Fsrc[p]];
    lu_stream_values(f);
    return dmax > 0 && dmin / dmax > RCOND_MIN; /* false for NaN too */
}

/* X[to] -= val X[from] over stream entries q0 .. q1. */
static void lu_updates(const sp_lu *f, int q0, int q1, double *X)
{
    const int *to = f->Sto, *from = f->Sfrom;
    const double *v = f->Sx;
    for (int q = q0; q < q1; q++)
        X[to[q]] -= v[q] * X[from[q]];
}

/* One block's solve in the permuted order, then its columns' share of the blocks above. */
static void lu_solve_block(const sp_lu *f, int b, double *X)
{
    const int *S = f->Sp + 3 * b;
    lu_updates(f, S[0], S[1], X);
    lu_updates(f, S[1], S[2], X);
    for (int k = f->R[b]; k < f->R[b + 1]; k++)
        X[k] *= f->dinv[k];
    lu_updates(f, S[2], S[3], X);
}

static void lu_solve(const sp_lu *f, double *b)
{
    double *X = f->W;
    for (int k = 0; k < f->n; k++)
        X[k] = b[f->P[k]];
    for (int blk = f->nblocks - 1; blk >= 0; blk--)
        lu_solve_block(f, blk, X);
    for (int k = 0; k < f->n; k++)
        b[f->Q[k]] = X[k];
}

/* ---- the solver */

/* KLU's factorization with new pivots, and the flat factors on them when asked for. */
static gel_status factor_fresh(sp_solver *s, gel_error *err)
{
    const sp_pattern *p = s->pat;
    lu_free(&s->lu);
    if (s->numeric)
        klu_free_numeric(&s->numeric, &s->common);
    s->numeric = klu_factor(p->Ap, p->Ai, s->Ax, s->symbolic, &s->common);
    if (!s->numeric || s->common.status == KLU_SINGULAR)
        return klu_failed(s, "klu_factor", err);
    if (!s->flat)
        return GEL_OK;
    if (!lu_build(&s->lu, p, s->symbolic, s->numeric, &s->common))
        return gel_fail(err, GEL_ENOMEM, NAN, "sparse solver: out of memory");
    lu_refactor(&s->lu, s->Ax); /* KLU's own pivots: accepted as klu_factor's are */
    return GEL_OK;
}

gel_status sp_solver_factor(sp_solver *s, int *full, gel_error *err)
{
    const sp_pattern *p = s->pat;
    *full = 0;
    if (s->lu.n && lu_refactor(&s->lu, s->Ax))
        return GEL_OK;
    if (!s->lu.n && s->numeric &&
        klu_refactor(p->Ap, p->Ai, s->Ax, s->symbolic, s->numeric, &s->common) &&
        pivots_still_good(s))
        return GEL_OK;
    *full = 1;
    return factor_fresh(s, err);
}

gel_status sp_solver_solve(sp_solver *s, double *b, gel_error *err)
{
    return sp_solver_solve_many(s, b, 1, err);
}

gel_status sp_solver_solve_many(sp_solver *s, double *b, int nrhs, gel_error *err)
{
    if (s->lu.n) {
        for (int r = 0; r < nrhs; r++)
            lu_solve(&s->lu, b + (size_t)r * (size_t)s->lu.n);
        return GEL_OK;
    }
    if (!klu_solve(s->symbolic, s->numeric, s->pat->n, nrhs, b, &s->common))
        return klu_failed(s, "klu_solve", err);
    return GEL_OK;
}

void sp_solver_free(sp_solver *s)
{
    lu_free(&s->lu);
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
