#include "gmres.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

gel_status gmres_alloc(gmres_work *w, int n, int restart, gel_error *err)
{
    size_t m = (size_t)restart;
    memset(w, 0, sizeof *w);
    if (restart < 1 || restart > GMRES_MAX_RESTART)
        return gel_fail(err, GEL_EINVAL, NAN, "gmres: restart %d outside 1..%d", restart,
                        GMRES_MAX_RESTART);
    w->n = n;
    w->restart = restart;
    w->V = malloc(sizeof(double) * (m + 1) * (size_t)n);
    w->Z = malloc(sizeof(double) * m * (size_t)n);
    w->H = calloc((m + 1) * m, sizeof(double));
    w->cs = malloc(sizeof(double) * m);
    w->sn = malloc(sizeof(double) * m);
    w->g = malloc(sizeof(double) * (m + 1));
    w->y = malloc(sizeof(double) * m);
    w->x = malloc(sizeof(double) * (size_t)n);
    if (!w->V || !w->Z || !w->H || !w->cs || !w->sn || !w->g || !w->y || !w->x) {
        gmres_free(w);
        return gel_fail(err, GEL_ENOMEM, NAN, "gmres: out of memory");
    }
    return GEL_OK;
}

void gmres_free(gmres_work *w)
{
    free(w->V);
    free(w->Z);
    free(w->H);
    free(w->cs);
    free(w->sn);
    free(w->g);
    free(w->y);
    free(w->x);
    memset(w, 0, sizeof *w);
}

/* The sweeps run over CHUNKS fixed pieces of the vectors, in parallel; a dot product sums
 * the pieces' partial sums in order, so the result does not depend on the thread count
 * (within a piece the SIMD lanes' order is fixed by the build). */
enum { CHUNKS = 16 };

static int sweep_threads(const gmres_operator *op)
{
    return op->threads ? op->threads(op->ctx) : 1;
}

static int chunk_start(int n, int c) { return (int)((long)n * c / CHUNKS); }

static double sum_parts(const double *part)
{
    double s = 0;
    for (int c = 0; c < CHUNKS; c++)
        s += part[c];
    return s;
}

static double dot(const gmres_operator *op, const double *a, const double *b, int n)
{
    double part[CHUNKS];
#pragma omp parallel for schedule(static) num_threads(sweep_threads(op))
    for (int c = 0; c < CHUNKS; c++) {
        double s = 0;
#pragma omp simd reduction(+ : s)
        for (int q = chunk_start(n, c); q < chunk_start(n, c + 1); q++)
            s += a[q] * b[q];
        part[c] = s;
    }
    return sum_parts(part);
}

/* Up to four vectors at a time: one load of v's piece serves four of them. */
enum { BLOCK = 4 };

/* part[i] = V_i . v over [q0, q1) for the vectors i0 .. i0 + nv - 1 (nv <= BLOCK). */
static void dots_block(const gmres_work *w, int i0, int nv, const double *v, int q0, int q1,
                       double *part)
{
    const double *a = w->V + (size_t)i0 * w->n, *b = a + (nv > 1 ? w->n : 0);
    const double *c = a + (nv > 2 ? 2 * (size_t)w->n : 0), *d = a + (nv > 3 ? 3 * (size_t)w->n : 0);
    double sa = 0, sb = 0, sc = 0, sd = 0;
#pragma omp simd reduction(+ : sa, sb, sc, sd)
    for (int q = q0; q < q1; q++) {
        sa += a[q] * v[q];
        sb += b[q] * v[q];
        sc += c[q] * v[q];
        sd += d[q] * v[q];
    }
    double all[BLOCK] = { sa, sb, sc, sd };
    for (int k = 0; k < nv; k++)
        part[i0 + k] = all[k];
}

/* h_i = V_i . v for i <= j, in one sweep over v (a piece of v stays in cache while the
 * vectors pass). */
static void project(const gmres_work *w, const gmres_operator *op, int j, const double *v,
                    double *h)
{
    int n = w->n;
    double part[CHUNKS][GMRES_MAX_RESTART + 1];
#pragma omp parallel for schedule(static) num_threads(sweep_threads(op))
    for (int c = 0; c < CHUNKS; c++)
        for (int i = 0; i <= j; i += BLOCK)
            dots_block(w, i, j + 1 - i < BLOCK ? j + 1 - i : BLOCK, v, chunk_start(n, c),
                       chunk_start(n, c + 1), part[c]);
    for (int i = 0; i <= j; i++) {
        h[i] = 0;
        for (int c = 0; c < CHUNKS; c++)
            h[i] += part[c][i];
    }
}

/* v -= sum of h_i V_i over the vectors i0 .. i0 + nv - 1 (nv <= BLOCK), on [q0, q1). */
static void subtract_block(const gmres_work *w, int i0, int nv, const double *h, double *v,
                           int q0, int q1)
{
    const double *a = w->V + (size_t)i0 * w->n, *b = a + (nv > 1 ? w->n : 0);
    const double *c = a + (nv > 2 ? 2 * (size_t)w->n : 0), *d = a + (nv > 3 ? 3 * (size_t)w->n : 0);
    double ha = h[i0], hb = nv > 1 ? h[i0 + 1] : 0, hc = nv > 2 ? h[i0 + 2] : 0;
    double hd = nv > 3 ? h[i0 + 3] : 0;
#pragma omp simd
    for (int q = q0; q < q1; q++)
        v[q] -= ((ha * a[q] + hb * b[q]) + (hc * c[q] + hd * d[q]));
}

/* v -= sum of h_i V_i over i <= j; returns |v|^2. */
static double subtract(const gmres_work *w, const gmres_operator *op, int j, double *v,
                       const double *h)
{
    int n = w->n;
    double part[CHUNKS];
#pragma omp parallel for schedule(static) num_threads(sweep_threads(op))
    for (int c = 0; c < CHUNKS; c++) {
        int q0 = chunk_start(n, c), q1 = chunk_start(n, c + 1);
        for (int i = 0; i <= j; i += BLOCK)
            subtract_block(w, i, j + 1 - i < BLOCK ? j + 1 - i : BLOCK, h, v, q0, q1);
        double s = 0;
#pragma omp simd reduction(+ : s)
        for (int q = q0; q < q1; q++)
            s += v[q] * v[q];
        part[c] = s;
    }
    return sum_parts(part);
}

#define H_(i, j) w->H[(size_t)(i) * (size_t)w->restart + (size_t)(j)]

/* Classical Gram-Schmidt of v = V_{j+1} (in place) against V_0..V_j: two sweeps over the
 * vectors, each one parallel loop, instead of modified Gram-Schmidt's j + 2 (PETSc's GMRES
 * does the same by default): the same Krylov iteration counts and h as modified
 * Gram-Schmidt's, fewer parallel loops (docs/benchmarks.md "Measurements behind the code").
 * A second pass when most of v cancelled (the Daniel-Gragg-Kaufman-Stewart test) was tried:
 * with this preconditioner nearly every step cancels, so it cost work for nothing. Returns
 * |v|. */
static double orthogonalize(gmres_work *w, const gmres_operator *op, int j, double *v)
{
    double h[GMRES_MAX_RESTART + 1];
    project(w, op, j, v, h);
    double after = subtract(w, op, j, v, h);
    for (int i = 0; i <= j; i++)
        H_(i, j) = h[i];
    return sqrt(fmax(after, 0.0));
}

/* The new Krylov vector orthonormalized, then the Givens rotations; returns the new residual
 * estimate |g_{j+1}|. */
static double arnoldi_step(gmres_work *w, const gmres_operator *op, int j)
{
    int n = w->n;
    double *v = w->V + (size_t)(j + 1) * n;
    double hn = orthogonalize(w, op, j, v);
    H_(j + 1, j) = hn;
    if (hn > 0)
#pragma omp parallel for schedule(static) num_threads(sweep_threads(op))
        for (int q = 0; q < n; q++)
            v[q] /= hn;
    for (int i = 0; i < j; i++) {
        double a = H_(i, j), b = H_(i + 1, j);
        H_(i, j) = w->cs[i] * a + w->sn[i] * b;
        H_(i + 1, j) = -w->sn[i] * a + w->cs[i] * b;
    }
    double a = H_(j, j), b = H_(j + 1, j), r = hypot(a, b);
    w->cs[j] = r > 0 ? a / r : 1;
    w->sn[j] = r > 0 ? b / r : 0;
    H_(j, j) = r;
    H_(j + 1, j) = 0;
    w->g[j + 1] = -w->sn[j] * w->g[j];
    w->g[j] = w->cs[j] * w->g[j];
    return fabs(w->g[j + 1]);
}

/* x += Z y = P^-1 (V y) for the j + 1 vectors of this cycle. */
static void update_solution(gmres_work *w, const gmres_operator *op, int j)
{
    int n = w->n;
    for (int i = j; i >= 0; i--) {
        double s = w->g[i];
        for (int q = i + 1; q <= j; q++)
            s -= H_(i, q) * w->y[q];
        w->y[i] = s / H_(i, i);
    }
#pragma omp parallel for schedule(static) num_threads(sweep_threads(op))
    for (int q = 0; q < n; q++) { /* one sweep, the vectors' order per entry */
        double s = 0;
        for (int i = 0; i <= j; i++)
            s += w->y[i] * w->Z[(size_t)i * n + q];
        w->x[q] += s;
    }
}

/* One cycle of at most restart iterations from r0 = V_0 beta into xs; *converged when the
 * residual estimate reached rtol ||b||. With right preconditioning the estimate |g_{j+1}| is
 * the true residual's norm up to rounding, so a converged cycle needs no residual product. */
static gel_status cycle(gmres_work *w, const gmres_operator *op, double beta, double goal,
                        int max_iters, int *total, int *converged, gel_error *err)
{
    int n = w->n, j = 0;
    for (int q = 0; q < n; q++) /* V_0 holds the residual r0 */
        w->V[q] /= beta;
    memset(w->g, 0, sizeof(double) * (size_t)(w->restart + 1));
    w->g[0] = beta;
    for (;; j++) {
        gel_status st = op->precondition_apply(op->ctx, w->V + (size_t)j * n, w->Z + (size_t)j * n,
                                               w->V + (size_t)(j + 1) * n, err);
        if (st != GEL_OK)
            return st;
        double res = arnoldi_step(w, op, j);
        ++*total;
        *converged = res <= goal;
        if (*converged || j + 1 == w->restart || *total >= max_iters)
            break;
    }
    update_solution(w, op, j);
    return GEL_OK;
}

gel_status gmres_solve(gmres_work *w, const gmres_operator *op, double *b, double rtol,
                       int max_iters, int *iters, gel_error *err)
{
    int n = w->n, total = 0, converged = 0;
    double *r0 = w->V, *xs = w->x, bnorm = sqrt(dot(op, b, b, n));
    gel_status st = GEL_OK;
    memset(xs, 0, sizeof(double) * (size_t)n);
    memcpy(r0, b, sizeof(double) * (size_t)n);
    double beta = bnorm;
    while (st == GEL_OK && beta > rtol * bnorm && total < max_iters) {
        st = cycle(w, op, beta, rtol * bnorm, max_iters, &total, &converged, err);
        if (st != GEL_OK || converged)
            break;
        op->apply(op->ctx, xs, r0); /* true residual for the restart */
        for (int q = 0; q < n; q++)
            r0[q] = b[q] - r0[q];
        beta = sqrt(dot(op, r0, r0, n));
    }
    *iters = total;
    if (st != GEL_OK)
        return st;
    /* Unconverged: a bad state (e.g. a degenerate grid) would otherwise cost the Newton
     * iteration max_iters per solve, step after rejected step, for minutes. */
    if (!isfinite(beta))
        return gel_fail(err, GEL_ENAN, NAN, "gmres: non-finite residual (%s right-hand side)",
                        isfinite(bnorm) ? "finite" : "non-finite");
    if (!converged && beta > rtol * bnorm)
        return gel_fail(err, GEL_ESOLVE, NAN, "gmres: no convergence in %d iterations "
                        "(residual %.3g of the right-hand side, wanted %.3g)", total,
                        beta / bnorm, rtol);
    memcpy(b, xs, sizeof(double) * (size_t)n);
    return GEL_OK;
}
