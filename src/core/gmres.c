#include "gmres.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

gel_status gmres_alloc(gmres_work *w, int n, int restart, gel_error *err)
{
    size_t m = (size_t)restart;
    memset(w, 0, sizeof *w);
    w->n = n;
    w->restart = restart;
    w->V = malloc(sizeof(double) * (m + 1) * (size_t)n);
    w->H = calloc((m + 1) * m, sizeof(double));
    w->cs = malloc(sizeof(double) * m);
    w->sn = malloc(sizeof(double) * m);
    w->g = malloc(sizeof(double) * (m + 1));
    w->y = malloc(sizeof(double) * m);
    w->w = malloc(sizeof(double) * (size_t)n);
    w->x = malloc(sizeof(double) * (size_t)n);
    if (!w->V || !w->H || !w->cs || !w->sn || !w->g || !w->y || !w->w || !w->x) {
        gmres_free(w);
        return gel_fail(err, GEL_ENOMEM, NAN, "gmres: out of memory");
    }
    return GEL_OK;
}

void gmres_free(gmres_work *w)
{
    free(w->V);
    free(w->H);
    free(w->cs);
    free(w->sn);
    free(w->g);
    free(w->y);
    free(w->w);
    free(w->x);
    memset(w, 0, sizeof *w);
}

/* The sweeps run over CHUNKS fixed pieces of the vectors, in parallel; a dot product sums
 * the pieces' partial sums in order, so the result does not depend on the thread count
 * (within a piece the SIMD lanes' order is fixed by the build). */
enum { CHUNKS = 16 };

static int chunk_start(int n, int c) { return (int)((long)n * c / CHUNKS); }

static double sum_parts(const double *part)
{
    double s = 0;
    for (int c = 0; c < CHUNKS; c++)
        s += part[c];
    return s;
}

/* v -= h vi, then returns v . next (next may be v). */
static double sweep(const gmres_operator *op, int n, double *v, const double *vi, double h,
                    const double *next)
{
    double part[CHUNKS];
#pragma omp parallel for schedule(static) num_threads(op->threads > 0 ? op->threads : 1)
    for (int c = 0; c < CHUNKS; c++) {
        double s = 0;
#pragma omp simd reduction(+ : s)
        for (int q = chunk_start(n, c); q < chunk_start(n, c + 1); q++) {
            v[q] -= h * vi[q];
            s += v[q] * next[q];
        }
        part[c] = s;
    }
    return sum_parts(part);
}

static double dot(const gmres_operator *op, const double *a, const double *b, int n)
{
    double part[CHUNKS];
#pragma omp parallel for schedule(static) num_threads(op->threads > 0 ? op->threads : 1)
    for (int c = 0; c < CHUNKS; c++) {
        double s = 0;
#pragma omp simd reduction(+ : s)
        for (int q = chunk_start(n, c); q < chunk_start(n, c + 1); q++)
            s += a[q] * b[q];
        part[c] = s;
    }
    return sum_parts(part);
}

#define H_(i, j) w->H[(size_t)(i) * (size_t)w->restart + (size_t)(j)]

/* Modified Gram-Schmidt of v = V_{j+1} (in place) against V_0..V_j, then the Givens
 * rotations; returns the new residual estimate |g_{j+1}|. Each pass subtracts one
 * projection and accumulates the next dot product (the last pass: |v|^2) in the same loop:
 * the arithmetic of the textbook two-pass form, with half the sweeps over memory. */
static double arnoldi_step(gmres_work *w, const gmres_operator *op, int j)
{
    int n = w->n;
    double *v = w->V + (size_t)(j + 1) * n;
    H_(0, j) = dot(op, v, w->V, n);
    for (int i = 0; i <= j; i++) {
        const double *vi = w->V + (size_t)i * n;
        double s = sweep(op, n, v, vi, H_(i, j), i < j ? vi + n : v);
        if (i < j)
            H_(i + 1, j) = s;
        else
            H_(j + 1, j) = sqrt(s);
    }
    double hn = H_(j + 1, j);
    if (hn > 0)
#pragma omp parallel for schedule(static) num_threads(op->threads > 0 ? op->threads : 1)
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

/* x += P^-1 (V y) for the j + 1 vectors of this cycle. */
static gel_status update_solution(gmres_work *w, const gmres_operator *op, int j, double *x,
                                  gel_error *err)
{
    int n = w->n;
    for (int i = j; i >= 0; i--) {
        double s = w->g[i];
        for (int q = i + 1; q <= j; q++)
            s -= H_(i, q) * w->y[q];
        w->y[i] = s / H_(i, i);
    }
#pragma omp parallel for schedule(static) num_threads(op->threads > 0 ? op->threads : 1)
    for (int q = 0; q < n; q++) { /* one sweep, the vectors' order per entry */
        double s = 0;
        for (int i = 0; i <= j; i++)
            s += w->y[i] * w->V[(size_t)i * n + q];
        w->w[q] = s;
    }
    gel_status st = op->precondition(op->ctx, w->w, err);
    for (int q = 0; st == GEL_OK && q < n; q++)
        x[q] += w->w[q];
    return st;
}

gel_status gmres_solve(gmres_work *w, const gmres_operator *op, double *b, double rtol,
                       int max_iters, int *iters, gel_error *err)
{
    int n = w->n, total = 0;
    double *r0 = w->V, *xs = w->x, bnorm = sqrt(dot(op, b, b, n));
    gel_status st = GEL_OK;
    memset(xs, 0, sizeof(double) * (size_t)n);
    memcpy(r0, b, sizeof(double) * (size_t)n);
    double beta = bnorm;
    while (st == GEL_OK && beta > rtol * bnorm && total < max_iters) {
        for (int q = 0; q < n; q++)
            w->V[q] = r0[q] / beta;
        memset(w->g, 0, sizeof(double) * (size_t)(w->restart + 1));
        w->g[0] = beta;
        int j = 0;
        for (;; j++) {
            memcpy(w->w, w->V + (size_t)j * n, sizeof(double) * (size_t)n);
            if ((st = op->precondition(op->ctx, w->w, err)) != GEL_OK)
                break;
            op->apply(op->ctx, w->w, w->V + (size_t)(j + 1) * n);
            double res = arnoldi_step(w, op, j);
            total++;
            if (res <= rtol * bnorm || j + 1 == w->restart || total >= max_iters)
                break;
        }
        if (st != GEL_OK || (st = update_solution(w, op, j, xs, err)) != GEL_OK)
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
    if (beta > rtol * bnorm)
        return gel_fail(err, GEL_ESOLVE, NAN, "gmres: no convergence in %d iterations "
                        "(residual %.3g of the right-hand side, wanted %.3g)", total,
                        beta / bnorm, rtol);
    memcpy(b, xs, sizeof(double) * (size_t)n);
    return GEL_OK;
}
