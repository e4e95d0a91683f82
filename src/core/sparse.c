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
    int **ints[] = { &f->R, &f->P, &f->Q, &f->Lp, &f->Li, &f->Up, &f->Ui, &f->Asrc, &f->Apos,
                     &f->Fp, &f->Fsrc, &f->Fi, &f->Op, &f->Odst, &f->Ol, &f->Ou, &f->Zpos,
                     &f->Xi, &f->Gp, &f->Gcol, &f->Gsrc, &f->Hp, &f->Hcol, &f->Hsrc,
                     &f->Gnb_src, &f->Hnb_src };
    double **reals[] = { &f->V, &f->dinv, &f->Gx, &f->Hx, &f->Gnb, &f->Hnb, &f->W };
    for (size_t k = 0; k < sizeof ints / sizeof ints[0]; k++) {
        free(*ints[k]);
        *ints[k] = NULL;
    }
    for (size_t k = 0; k < sizeof reals / sizeof reals[0]; k++) {
        free(*reals[k]);
        *reals[k] = NULL;
    }
    f->Fx = NULL;
    f->n = 0;
}

static int *ints_of(size_t n) { return malloc(sizeof(int) * (n > 0 ? n : 1)); }
static double *reals_of(size_t n) { return calloc(n > 0 ? n : 1, sizeof(double)); }

/* Column j's off-diagonal entries of a factor in KLU's extraction (Xp, Xi) into (p, i),
 * rows ascending (insertion sort: a column holds a few). */
static void strip_diagonal(int n, const int *Xp, const int *Xi, int *p, int *i)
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
}

/* map[i] = the place in V of the factors' entry (i, j) for column j's rows, or -1 (set
 * back to -1 by lu_unmap). */
static void lu_map(const sp_lu *f, int j, int *map)
{
    int nU = f->Up[f->n];
    for (int r = f->Up[j]; r < f->Up[j + 1]; r++)
        map[f->Ui[r]] = r;
    map[j] = nU + j;
    for (int r = f->Lp[j]; r < f->Lp[j + 1]; r++)
        map[f->Li[r]] = nU + f->n + r;
}

static void lu_unmap(const sp_lu *f, int j, int *map)
{
    for (int r = f->Up[j]; r < f->Up[j + 1]; r++)
        map[f->Ui[r]] = -1;
    map[j] = -1;
    for (int r = f->Lp[j]; r < f->Lp[j + 1]; r++)
        map[f->Li[r]] = -1;
}

/* Each permuted column's entries of A: their places in V (its block) or in F (above it). */
static int lu_place_entries(sp_lu *f, const sp_pattern *pat, const int *pinv, const int *blk,
                            int *map)
{
    int na = 0, nf = 0, ok = 1;
    for (int k = 0; ok && k < f->n; k++) {
        f->Fp[k] = nf;
        lu_map(f, k, map);
        int j = f->Q[k];
        for (int q = pat->Ap[j]; q < pat->Ap[j + 1]; q++) {
            int row = pinv[pat->Ai[q]];
            if (blk[row] != blk[k]) {
                f->Fsrc[nf] = q, f->Fi[nf++] = row;
                continue;
            }
            f->Asrc[na] = q;
            ok = ok && (f->Apos[na++] = map[row]) >= 0;
        }
        lu_unmap(f, k, map);
    }
    f->Fp[f->n] = nf, f->nA = na;
    return ok;
}

/* The places in V that no entry of A sets (the fill): zeroed at each refactorization. */
static int lu_fill(sp_lu *f)
{
    char *set = calloc((size_t)f->nv, 1);
    f->Zpos = ints_of((size_t)f->nv);
    if (!set || !f->Zpos) {
        free(set);
        return 0;
    }
    for (int p = 0; p < f->nA; p++)
        set[f->Apos[p]] = 1;
    f->nZ = 0;
    for (int v = 0; v < f->nv; v++)
        if (!set[v])
            f->Zpos[f->nZ++] = v;
    free(set);
    return 1;
}

/* Column j's updates, left-looking: for each U(k, j), k ascending, every L(i, k) U(k, j)
 * into (i, j). */
static int lu_ops(sp_lu *f, int *map)
{
    int n = f->n, nU = f->Up[n], o = 0, total = 0, ok = 1;
    for (int r = 0; r < nU; r++)
        total += f->Lp[f->Ui[r] + 1] - f->Lp[f->Ui[r]];
    f->Op = ints_of((size_t)n + 1), f->Odst = ints_of((size_t)total);
    f->Ol = ints_of((size_t)total), f->Ou = ints_of((size_t)total);
    ok = f->Op && f->Odst && f->Ol && f->Ou;
    for (int j = 0; ok && j < n; j++) {
        f->Op[j] = o;
        lu_map(f, j, map);
        for (int q = f->Up[j]; q < f->Up[j + 1]; q++) {
            int k = f->Ui[q];
            for (int r = f->Lp[k]; r < f->Lp[k + 1]; r++) {
                f->Odst[o] = map[f->Li[r]];
                f->Ol[o] = nU + n + r, f->Ou[o] = q;
                ok = ok && f->Odst[o++] >= 0;
            }
        }
        lu_unmap(f, j, map);
    }
    f->Op[n] = o;
    return ok;
}

/* Row counts (count[1 + row]) to row pointers p[0 .. n], and count[row] to each row's next
 * free place. */
static void rows_start(int n, int *count, int *p)
{
    for (int k = 0; k < n; k++)
        count[k + 1] += count[k];
    memcpy(p, count, sizeof(int) * ((size_t)n + 1));
}

/* One row form's arrays (n rows, nnz entries besides the neighbours), no neighbour yet
 * (nb_src -1), and the row counts zeroed; 0 if out of memory (lu_free frees the rest). */
static int rows_alloc(int n, int nnz, int **p, int **col, int **src, double **x, int **nb_src,
                      double **nb, int *count)
{
    *p = ints_of((size_t)n + 1), *col = ints_of((size_t)nnz), *src = ints_of((size_t)nnz);
    *x = reals_of((size_t)nnz), *nb_src = ints_of((size_t)n), *nb = reals_of((size_t)n);
    if (!*p || !*col || !*src || !*x || !*nb_src || !*nb)
        return 0;
    memset(count, 0, sizeof(int) * ((size_t)n + 1));
    for (int k = 0; k < n; k++)
        (*nb_src)[k] = -1;
    return 1;
}

/* The forward rows (sp_lu's Gp ..): each row's F entries, then its L entries but the one
 * next to the diagonal, columns ascending. */
static int lu_rows_forward(sp_lu *f, int *count)
{
    int n = f->n, nU = f->Up[n];
    if (!rows_alloc(n, f->Lp[n] + f->Fp[n], &f->Gp, &f->Gcol, &f->Gsrc, &f->Gx, &f->Gnb_src,
                    &f->Gnb, count))
        return 0;
    for (int r = 0; r < f->Fp[n]; r++)
        count[f->Fi[r] + 1]++;
    for (int j = 0; j < n; j++)
        for (int r = f->Lp[j]; r < f->Lp[j + 1]; r++)
            if (f->Li[r] == j + 1)
                f->Gnb_src[j + 1] = nU + n + r;
            else
                count[f->Li[r] + 1]++;
    rows_start(n, count, f->Gp);
    for (int j = 0; j < n; j++)
        for (int r = f->Fp[j]; r < f->Fp[j + 1]; r++) {
            int q = count[f->Fi[r]]++;
            f->Gcol[q] = f->Xi[j], f->Gsrc[q] = f->nv + r;
        }
    for (int j = 0; j < n; j++)
        for (int r = f->Lp[j]; r < f->Lp[j + 1]; r++) {
            if (f->Li[r] == j + 1)
                continue;
            int q = count[f->Li[r]]++;
            f->Gcol[q] = f->Xi[j], f->Gsrc[q] = nU + n + r;
        }
    return 1;
}

/* The backward rows (sp_lu's Hp ..): each row's U entries but the one next to the
 * diagonal, columns descending. */
static int lu_rows_backward(sp_lu *f, int *count)
{
    int n = f->n, nU = f->Up[n];
    if (!rows_alloc(n, nU, &f->Hp, &f->Hcol, &f->Hsrc, &f->Hx, &f->Hnb_src, &f->Hnb, count))
        return 0;
    for (int j = 0; j < n; j++)
        for (int r = f->Up[j]; r < f->Up[j + 1]; r++)
            if (f->Ui[r] == j - 1)
                f->Hnb_src[j - 1] = r;
            else
                count[f->Ui[r] + 1]++;
    rows_start(n, count, f->Hp);
    for (int j = n - 1; j >= 0; j--)
        for (int r = f->Up[j]; r < f->Up[j + 1]; r++) {
            if (f->Ui[r] == j - 1)
                continue;
            int q = count[f->Ui[r]]++;
            f->Hcol[q] = f->Xi[j], f->Hsrc[q] = r;
        }
    return 1;
}

/* The solve's rows and where they work: in b itself when the row and column permutations
 * agree (no copies), else in W. */
static int lu_rows(sp_lu *f)
{
    int n = f->n, same = 1;
    for (int k = 0; k < n; k++)
        same = same && f->P[k] == f->Q[k];
    f->inplace = same;
    f->Xi = ints_of((size_t)n);
    int *count = ints_of((size_t)n + 1);
    int ok = f->Xi && count;
    for (int k = 0; ok && k < n; k++)
        f->Xi[k] = same ? f->P[k] : k;
    ok = ok && lu_rows_forward(f, count) && lu_rows_backward(f, count);
    free(count);
    return ok;
}

/* The rows' values from the factors. */
static void lu_row_values(sp_lu *f)
{
    const double *V = f->V;
    for (int q = 0; q < f->Gp[f->n]; q++)
        f->Gx[q] = V[f->Gsrc[q]];
    for (int k = 0; k < f->n; k++) {
        f->Gnb[k] = f->Gnb_src[k] >= 0 ? V[f->Gnb_src[k]] : 0.0;
        f->Hnb[k] = f->Hnb_src[k] >= 0 ? V[f->Hnb_src[k]] * f->dinv[k] : 0.0;
        for (int q = f->Hp[k]; q < f->Hp[k + 1]; q++)
            f->Hx[q] = V[f->Hsrc[q]] * f->dinv[k];
    }
}

/* The factors' patterns, permutations and blocks from KLU's factorization. */
static int lu_extract(sp_lu *f, const sp_pattern *pat, klu_symbolic *S, klu_numeric *N,
                      klu_common *c)
{
    size_t n = (size_t)pat->n, lnz = (size_t)N->lnz, unz = (size_t)N->unz;
    int *Lp = ints_of(n + 1), *Li = ints_of(lnz), *Up = ints_of(n + 1), *Ui = ints_of(unz);
    double *Lx = reals_of(lnz), *Ux = reals_of(unz);
    f->R = ints_of((size_t)S->nblocks + 1), f->P = ints_of(n), f->Q = ints_of(n);
    f->Lp = ints_of(n + 1), f->Li = ints_of(lnz), f->Up = ints_of(n + 1), f->Ui = ints_of(unz);
    int ok = Lp && Li && Up && Ui && Lx && Ux && f->R && f->P && f->Q && f->Lp && f->Li &&
             f->Up && f->Ui &&
             klu_extract(N, S, Lp, Li, Lx, Up, Ui, Ux, NULL, NULL, NULL, f->P, f->Q, NULL, f->R, c);
    if (ok) {
        strip_diagonal(f->n, Lp, Li, f->Lp, f->Li);
        strip_diagonal(f->n, Up, Ui, f->Up, f->Ui);
    }
    free(Lp), free(Li), free(Up), free(Ui), free(Lx), free(Ux);
    return ok;
}

/* The flat factors' structure (its values come with lu_refactor); 0 if it cannot be had
 * (memory), and the caller keeps KLU's. */
static int lu_build(sp_lu *f, const sp_pattern *pat, klu_symbolic *S, klu_numeric *N,
                    klu_common *c)
{
    size_t n = (size_t)pat->n, nnz = (size_t)pat->nnz;
    *f = (sp_lu){ .n = pat->n, .nblocks = S->nblocks };
    int *pinv = ints_of(n), *blk = ints_of(n), *map = ints_of(n);
    int ok = pinv && blk && map && lu_extract(f, pat, S, N, c);
    if (ok) {
        f->nv = f->Up[f->n] + f->n + f->Lp[f->n];
        f->Asrc = ints_of(nnz), f->Apos = ints_of(nnz), f->Fp = ints_of(n + 1);
        f->Fsrc = ints_of(nnz), f->Fi = ints_of(nnz);
        f->V = reals_of((size_t)f->nv + nnz), f->dinv = reals_of(n), f->W = reals_of(2 * n);
        ok = f->Asrc && f->Apos && f->Fp && f->Fsrc && f->Fi && f->V && f->dinv && f->W;
        f->Fx = f->V ? f->V + f->nv : NULL;
    }
    for (int k = 0; ok && k < f->n; k++)
        pinv[f->P[k]] = k, map[k] = -1;
    for (int b = 0; ok && b < f->nblocks; b++)
        for (int k = f->R[b]; k < f->R[b + 1]; k++)
            blk[k] = b;
    ok = ok && lu_place_entries(f, pat, pinv, blk, map) && lu_fill(f) && lu_ops(f, map) &&
         lu_rows(f);
    if (!ok)
        lu_free(f);
    free(pinv), free(blk), free(map);
    return ok;
}

/* LU of Ax on the fixed pattern, left-looking; returns 0 when the pivots went bad (KLU's
 * estimate: the smallest over the largest |U_kk|). */
static int lu_refactor(sp_lu *f, const double *Ax)
{
    double *V = f->V, *Lx = f->V + f->Up[f->n] + f->n, *diag = f->V + f->Up[f->n];
    double dmin = INFINITY, dmax = 0;
    for (int z = 0; z < f->nZ; z++)
        V[f->Zpos[z]] = 0.0;
    for (int p = 0; p < f->nA; p++)
        V[f->Apos[p]] = Ax[f->Asrc[p]];
    for (int j = 0; j < f->n; j++) {
        for (int o = f->Op[j]; o < f->Op[j + 1]; o++)
            V[f->Odst[o]] -= V[f->Ol[o]] * V[f->Ou[o]];
        double d = diag[j], inv = 1.0 / d, a = fabs(d);
        /* as fmin and fmax (a NaN is passed over), without their calls */
        dmin = a < dmin ? a : dmin, dmax = a > dmax ? a : dmax;
        f->dinv[j] = inv;
        for (int r = f->Lp[j]; r < f->Lp[j + 1]; r++)
            Lx[r] *= inv;
    }
    for (int p = 0; p < f->Fp[f->n]; p++)
        f->Fx[p] = Ax[f->Fsrc[p]];
    lu_row_values(f);
    return dmax > 0 && dmin / dmax > RCOND_MIN; /* false for NaN too */
}

/* Block rows k1 .. k2: forward through their F and L entries, then backward through U's.
 * A row's neighbour term comes last, so the chain from row to row is one multiply and one
 * subtraction (a 0 * inf where a neighbour is absent only meets a solution already not
 * finite). */
static void lu_solve_block(const sp_lu *f, int k1, int k2, double *X)
{
    const int *Xi = f->Xi, *Gp = f->Gp, *Gcol = f->Gcol, *Hp = f->Hp, *Hcol = f->Hcol;
    const double *Gx = f->Gx, *Hx = f->Hx, *Gnb = f->Gnb, *Hnb = f->Hnb, *dinv = f->dinv;
    double nb = 0.0;
    for (int k = k1; k < k2; k++) {
        double x = X[Xi[k]];
        for (int q = Gp[k]; q < Gp[k + 1]; q++)
            x -= Gx[q] * X[Gcol[q]];
        nb = x - Gnb[k] * nb;
        X[Xi[k]] = nb;
    }
    nb = 0.0;
    for (int k = k2 - 1; k >= k1; k--) {
        double x = X[Xi[k]] * dinv[k];
        for (int q = Hp[k]; q < Hp[k + 1]; q++)
            x -= Hx[q] * X[Hcol[q]];
        nb = x - Hnb[k] * nb;
        X[Xi[k]] = nb;
    }
}

static void lu_solve(const sp_lu *f, double *b)
{
    double *X = f->inplace ? b : f->W;
    for (int k = 0; !f->inplace && k < f->n; k++)
        X[k] = b[f->P[k]];
    for (int blk = f->nblocks - 1; blk >= 0; blk--)
        lu_solve_block(f, f->R[blk], f->R[blk + 1], X);
    for (int k = 0; !f->inplace && k < f->n; k++)
        b[f->Q[k]] = X[k];
}

/* The same for two right-hand sides at once: each entry's index and value are read once for
 * both (the film solves a mode's real and imaginary parts together). */
static void lu_solve_block2(const sp_lu *f, int k1, int k2, double *X0, double *X1)
{
    const int *Xi = f->Xi, *Gp = f->Gp, *Gcol = f->Gcol, *Hp = f->Hp, *Hcol = f->Hcol;
    const double *Gx = f->Gx, *Hx = f->Hx, *Gnb = f->Gnb, *Hnb = f->Hnb, *dinv = f->dinv;
    double nb0 = 0.0, nb1 = 0.0;
    for (int k = k1; k < k2; k++) {
        double x0 = X0[Xi[k]], x1 = X1[Xi[k]];
        for (int q = Gp[k]; q < Gp[k + 1]; q++)
            x0 -= Gx[q] * X0[Gcol[q]], x1 -= Gx[q] * X1[Gcol[q]];
        nb0 = x0 - Gnb[k] * nb0, nb1 = x1 - Gnb[k] * nb1;
        X0[Xi[k]] = nb0, X1[Xi[k]] = nb1;
    }
    nb0 = nb1 = 0.0;
    for (int k = k2 - 1; k >= k1; k--) {
        double x0 = X0[Xi[k]] * dinv[k], x1 = X1[Xi[k]] * dinv[k];
        for (int q = Hp[k]; q < Hp[k + 1]; q++)
            x0 -= Hx[q] * X0[Hcol[q]], x1 -= Hx[q] * X1[Hcol[q]];
        nb0 = x0 - Hnb[k] * nb0, nb1 = x1 - Hnb[k] * nb1;
        X0[Xi[k]] = nb0, X1[Xi[k]] = nb1;
    }
}

static void lu_solve2(const sp_lu *f, double *b0, double *b1)
{
    size_t n = (size_t)f->n;
    double *X0 = f->inplace ? b0 : f->W, *X1 = f->inplace ? b1 : f->W + n;
    for (size_t k = 0; !f->inplace && k < n; k++)
        X0[k] = b0[f->P[k]], X1[k] = b1[f->P[k]];
    for (int blk = f->nblocks - 1; blk >= 0; blk--)
        lu_solve_block2(f, f->R[blk], f->R[blk + 1], X0, X1);
    for (size_t k = 0; !f->inplace && k < n; k++)
        b0[f->Q[k]] = X0[k], b1[f->Q[k]] = X1[k];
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
    /* Without the flat factors (memory) KLU's serve. KLU's own pivots are accepted as
     * klu_factor's are. */
    if (s->flat && lu_build(&s->lu, p, s->symbolic, s->numeric, &s->common))
        lu_refactor(&s->lu, s->Ax);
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
        size_t n = (size_t)s->lu.n;
        int r = 0;
        for (; r + 1 < nrhs; r += 2)
            lu_solve2(&s->lu, b + r * n, b + (r + 1) * n);
        if (r < nrhs)
            lu_solve(&s->lu, b + r * n);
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
