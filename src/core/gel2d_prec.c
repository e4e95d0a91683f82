/* The film's species columns (gel2d_internal.h): M - gdt (D_z + R(x)) on the species of every
 * x point's column, D_z the vertical transport (mode 0's species rows) and R the reaction
 * Jacobian at that point, solved block-tridiagonally in z.
 *
 * The species rows of the Newton matrix hold no mechanics, so the species are a system of
 * their own: per-mode transport plus point-wise reactions. The per-mode factors see only the
 * x-mean reaction, which the front's stiff, x-concentrated reaction defeats; a column sees
 * the reaction where it is and all the vertical transport, and misses only the lateral
 * transport, which the per-mode solve that follows it restores (gel2d.c).
 *
 * The elimination runs from the lid down: the supernatant has no reaction, so its part is the
 * same for every x and runs in mode space (a linear x-independent map commutes with the
 * transform); only the gel's species go to the 3nx/2 points and back. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gel2d_internal.h"

static int n_sp(const gel2d *s, int cell) { return cell < s->ng ? s->ch->n : s->ch->n_mobile; }

/* The cell and species of unknown idx of a mode part; -1 for a mechanics unknown. */
static int species_at(const gel2d *s, int idx, int *cell)
{
    int gel = s->nf * s->ng;
    if (idx < gel) {
        *cell = idx / s->nf;
        return idx % s->nf < s->ch->n ? idx % s->nf : -1;
    }
    *cell = s->ng + (idx - gel) / s->ch->n_mobile;
    return (idx - gel) % s->ch->n_mobile;
}

/* Mode 0's M and L on the species: each cell's own block and its links to the cells below
 * and above (transport links a species to itself only). */
void gel2d_columns_refill(gel2d *s)
{
    int n = s->ch->n, N = s->grid.n;
    memset(s->col_m, 0, sizeof(double) * (size_t)(N * n * n));
    memset(s->col_l, 0, sizeof(double) * (size_t)(N * n * n));
    memset(s->col_lo, 0, sizeof(double) * (size_t)(N * n));
    memset(s->col_up, 0, sizeof(double) * (size_t)(N * n));
    for (int q = 0; q < s->nM; q++) {
        int ci, cj, ki = species_at(s, s->Mr[q], &ci), kj = species_at(s, s->Mc[q], &cj);
        if (ki >= 0 && kj >= 0 && ci == cj)
            s->col_m[(ci * n + ki) * n + kj] += s->Mv[q];
    }
    for (int q = 0; q < s->nL; q++) {
        int ci, cj, ki = species_at(s, s->Lr[q], &ci), kj = species_at(s, s->Lc[q], &cj);
        if (ki < 0 || kj < 0)
            continue;
        if (ci == cj)
            s->col_l[(ci * n + ki) * n + kj] += s->Lv[q];
        else if (cj == ci - 1 && ki == kj)
            s->col_lo[ci * n + ki] += s->Lv[q];
        else if (cj == ci + 1 && ki == kj)
            s->col_up[ci * n + ki] += s->Lv[q];
    }
}

/* inv = A^-1 (n x n, row-major; A destroyed) by Gauss-Jordan with partial pivoting; 0 if A
 * is singular. */
static int invert(int n, double *A, double *inv)
{
    for (int r = 0; r < n; r++)
        for (int c = 0; c < n; c++)
            inv[r * n + c] = r == c;
    for (int c = 0; c < n; c++) {
        int p = c;
        for (int r = c + 1; r < n; r++)
            if (fabs(A[r * n + c]) > fabs(A[p * n + c]))
                p = r;
        if (A[p * n + c] == 0)
            return 0;
        for (int j = 0; j < n && p != c; j++) {
            double t = A[c * n + j];
            A[c * n + j] = A[p * n + j], A[p * n + j] = t;
            t = inv[c * n + j];
            inv[c * n + j] = inv[p * n + j], inv[p * n + j] = t;
        }
        double d = 1.0 / A[c * n + c];
        for (int j = 0; j < n; j++)
            A[c * n + j] *= d, inv[c * n + j] *= d;
        for (int r = 0; r < n; r++) {
            double f = A[r * n + c];
            for (int j = 0; j < n && r != c; j++)
                A[r * n + j] -= f * A[c * n + j], inv[r * n + j] -= f * inv[c * n + j];
        }
    }
    return 1;
}

/* The eliminated block of cell i: (M - g L)_ii - g dR (dR NULL: none) minus the link to the
 * cell above through that cell's inverse above_inv (NULL at the lid), inverted into inv. */
static int eliminate(const gel2d *s, int i, double g, const double *dR, const double *above_inv,
                     double *inv)
{
    int n = s->ch->n, ns = n_sp(s, i), na = i + 1 < s->grid.n ? n_sp(s, i + 1) : 0;
    double A[GEL_SPECIES_MAX * GEL_SPECIES_MAX];
    const double *m = s->col_m + (size_t)i * n * n, *l = s->col_l + (size_t)i * n * n;
    for (int r = 0; r < ns; r++)
        for (int c = 0; c < ns; c++)
            A[r * ns + c] = m[r * n + c] - g * l[r * n + c] - (dR ? g * dR[r * n + c] : 0.0);
    const double *up = s->col_up + (size_t)i * n, *lo = s->col_lo + (size_t)(i + 1) * n;
    for (int r = 0; above_inv && r < na; r++)
        for (int c = 0; c < na; c++)
            A[r * ns + c] -= g * g * up[r] * above_inv[r * na + c] * lo[c];
    return invert(ns, A, inv);
}

/* The columns' factors at the Jacobian's state (s->col_dR, cell_jacobian) for gdt g. */
gel_status gel2d_columns_factor(gel2d *s, double g, gel_error *err)
{
    int n = s->ch->n, nn = n * n, N = s->grid.n, ng = s->ng, bad = 0;
    double t0 = gel_clock();
    for (int i = N - 1; i >= ng; i--)
        bad |= !eliminate(s, i, g, NULL, i + 1 < N ? s->col_sinv + (size_t)(i + 1 - ng) * nn : NULL,
                          s->col_sinv + (size_t)(i - ng) * nn);
#pragma omp parallel for schedule(static) reduction(| : bad) num_threads(thread_tuner_threads(&s->tuner))
    for (int x = 0; x < s->nxp; x++) {
        double *inv = s->col_ginv + (size_t)x * ng * nn;
        const double *dR = s->col_dR + (size_t)x * ng * nn;
        for (int i = ng - 1; i >= 0; i--) {
            const double *above = i + 1 < ng ? inv + (size_t)(i + 1) * nn
                                  : N > ng   ? s->col_sinv : NULL;
            bad |= !eliminate(s, i, g, dR + (size_t)i * nn, above, inv + (size_t)i * nn);
        }
    }
    s->col_g = g;
    s->timing.columns += gel_clock() - t0;
    if (bad)
        return gel_fail(err, GEL_ESOLVE, NAN, "gel2d: a species column is singular");
    return GEL_OK;
}

/* out = base + inv (r + g w o y) over the ns species of one cell, the link (w o y) on its
 * first nl (r, base: NULL for zero). */
static void block_step(int ns, int nl, const double *inv, const double *r, double g,
                       const double *w, const double *y, const double *base, double *out)
{
    double b[GEL_SPECIES_MAX];
    for (int k = 0; k < ns; k++)
        b[k] = (r ? r[k] : 0.0) + (k < nl ? g * w[k] * y[k] : 0.0);
    for (int k = 0; k < ns; k++) {
        double a = base ? base[k] : 0.0;
        for (int j = 0; j < ns; j++)
            a += inv[k * ns + j] * b[j];
        out[k] = a;
    }
}

/* One mode part's supernatant, from the lid down: y_i into o, then the gel's top cell's
 * right-hand side in rg (the cell's species). */
static void supernatant_down(const gel2d *s, const double *r, double *o, double *rg)
{
    int n = s->ch->n, nm = s->ch->n_mobile, nn = n * n, ng = s->ng, N = s->grid.n;
    double g = s->col_g, zero[GEL_SPECIES_MAX] = { 0 };
    for (int i = N - 1; i >= ng; i--) {
        const double *above = i + 1 < N ? o + jsp(s, i + 1, 0) : zero;
        block_step(nm, nm, s->col_sinv + (size_t)(i - ng) * nn, r + jsp(s, i, 0), g,
                   s->col_up + (size_t)i * n, above, NULL, o + jsp(s, i, 0));
    }
    for (int k = 0; k < n; k++)
        rg[k] = r[jsp(s, ng - 1, k)] +
                (k < nm && N > ng ? g * s->col_up[(ng - 1) * n + k] * o[jsp(s, ng, k)] : 0.0);
}

/* One mode part's supernatant from the gel up: x_i = y_i + g inv (lo o x_{i-1}). */
static void supernatant_up(const gel2d *s, double *o)
{
    int n = s->ch->n, nm = s->ch->n_mobile, nn = n * n;
    for (int i = s->ng; i < s->grid.n; i++) {
        double y[GEL_SPECIES_MAX];
        memcpy(y, o + jsp(s, i, 0), sizeof(double) * (size_t)nm);
        block_step(nm, nm, s->col_sinv + (size_t)(i - s->ng) * nn, NULL, s->col_g,
                   s->col_lo + (size_t)i * n, o + jsp(s, i - 1, 0), y, o + jsp(s, i, 0));
    }
}

/* The gel's species on the points, a column's values together: point x, cell i, species k. */
#define PT(x, i) (s->col_phys + ((size_t)(x) * s->ng + (size_t)(i)) * (size_t)s->ch->n)

/* The gel's column at point x, in place on its lines: down (y), then up (x). */
static void gel_point_column(const gel2d *s, int x)
{
    int n = s->ch->n, nn = n * n, ng = s->ng;
    const double *inv = s->col_ginv + (size_t)x * ng * nn;
    double v[GEL_SPECIES_MAX], w[GEL_SPECIES_MAX], prev[GEL_SPECIES_MAX] = { 0 };
    (void)v;
    for (int i = ng - 1; i >= 0; i--) { /* prev: y of the cell above */
        block_step(n, i + 1 < ng ? n : 0, inv + (size_t)i * nn, PT(x, i), s->col_g,
                   s->col_up + (size_t)i * n, prev, NULL, w);
        memcpy(PT(x, i), w, sizeof(double) * (size_t)n);
        memcpy(prev, w, sizeof(double) * (size_t)n);
    }
    for (int i = 1; i < ng; i++) { /* prev: x of the cell below */
        memcpy(v, PT(x, i), sizeof(double) * (size_t)n);
        block_step(n, n, inv + (size_t)i * nn, NULL, s->col_g, s->col_lo + (size_t)i * n,
                   PT(x, i - 1), v, PT(x, i));
    }
}

/* Cell i's species of the mode parts r (the top cell's from top, n per part) to its lines (zero-padded spectra, FFTW's new-array
 * execute on the cell's lines as in gel2d.c). */
static void cell_out(gel2d *s, const double *r, const double *top, int i)
{
    int half = nh(s), n = s->ch->n;
    for (int f = 0; f < n; f++) {
        fftw_complex *L = s->col_spec + (size_t)(f * s->ng + i) * half;
        int idx = jg(s, i, f);
        for (int m = 0; m < s->nm && i + 1 < s->ng; m++)
            L[m] = r[(size_t)(2 * m) * s->nb + idx] + I * r[(size_t)(2 * m + 1) * s->nb + idx];
        for (int m = 0; m < s->nm && i + 1 == s->ng; m++)
            L[m] = top[(size_t)(2 * m) * n + f] + I * top[(size_t)(2 * m + 1) * n + f];
        for (int m = s->nm; m < half; m++)
            L[m] = 0;
    }
    fftw_execute_dft_c2r(s->col_c2r, s->col_spec + (size_t)i * half, PT(0, i));
}

/* Cell i's lines back into its species of the mode parts o. */
static void cell_back(gel2d *s, int i, double *o)
{
    int half = nh(s);
    double scale = 1.0 / s->nxp;
    fftw_execute_dft_r2c(s->col_r2c, PT(0, i), s->col_spec + (size_t)i * half);
    for (int f = 0; f < s->ch->n; f++) {
        const fftw_complex *L = s->col_spec + (size_t)(f * s->ng + i) * half;
        int idx = jg(s, i, f);
        for (int m = 0; m < s->nm; m++) {
            part(s, o, m, 0)[idx] = scale * creal(L[m]);
            part(s, o, m, 1)[idx] = scale * cimag(L[m]);
        }
    }
}

void gel2d_columns_solve(gel2d *s, const double *r, double *o)
{
    int parts = 2 * s->nm, nt = thread_tuner_threads(&s->tuner);
    double *top = s->col_rhs; /* per part: the gel's top cell with the supernatant folded in */
    int n = s->ch->n;
    double t0 = gel_clock();
#pragma omp parallel for schedule(static) num_threads(nt)
    for (int p = 0; p < parts; p++) {
        size_t at = (size_t)p * s->nb;
        memset(o + at, 0, sizeof(double) * (size_t)s->nb);
        supernatant_down(s, r + at, o + at, top + (size_t)p * n);
    }
#pragma omp parallel for schedule(static) num_threads(nt)
    for (int i = 0; i < s->ng; i++)
        cell_out(s, r, top, i);
#pragma omp parallel for schedule(static) num_threads(nt)
    for (int x = 0; x < s->nxp; x++)
        gel_point_column(s, x);
#pragma omp parallel for schedule(static) num_threads(nt)
    for (int i = 0; i < s->ng; i++)
        cell_back(s, i, o);
#pragma omp parallel for schedule(static) num_threads(nt)
    for (int p = 0; p < parts; p++)
        supernatant_up(s, o + (size_t)p * s->nb);
    s->timing.columns += gel_clock() - t0;
}

gel_status gel2d_columns_build(gel2d *s, gel_error *err)
{
    int n = s->ch->n, nn = n * n, N = s->grid.n, ng = s->ng, half = nh(s), np = s->nxp;
    s->col_m = malloc(sizeof(double) * (size_t)(N * nn));
    s->col_l = malloc(sizeof(double) * (size_t)(N * nn));
    s->col_lo = malloc(sizeof(double) * (size_t)(N * n));
    s->col_up = malloc(sizeof(double) * (size_t)(N * n));
    s->col_sinv = malloc(sizeof(double) * (size_t)((N - ng + 1) * nn));
    s->col_dR = malloc(sizeof(double) * (size_t)np * ng * nn);
    s->col_ginv = malloc(sizeof(double) * (size_t)np * ng * nn);
    s->col_rhs = malloc(sizeof(double) * (size_t)(2 * s->nm * n));
    s->col_z = malloc(sizeof(double) * (size_t)s->n);
    s->col_r = malloc(sizeof(double) * (size_t)s->n);
    s->col_spec = fftw_malloc(sizeof(fftw_complex) * (size_t)(n * ng) * (size_t)half);
    s->col_phys = fftw_malloc(sizeof(double) * (size_t)(n * ng) * (size_t)np);
    if (!s->col_m || !s->col_l || !s->col_lo || !s->col_up || !s->col_sinv || !s->col_dR ||
        !s->col_ginv || !s->col_rhs || !s->col_spec || !s->col_phys || !s->col_z || !s->col_r)
        return gel_fail(err, GEL_ENOMEM, NAN, "gel2d: out of memory");
    /* a cell's n lines, executed on each cell's (which need not keep the plan's alignment) */
    unsigned flags = FFTW_ESTIMATE | FFTW_UNALIGNED;
    s->col_c2r = fftw_plan_many_dft_c2r(1, &np, n, s->col_spec, NULL, 1, ng * half, s->col_phys,
                                        NULL, ng * n, 1, flags);
    s->col_r2c = fftw_plan_many_dft_r2c(1, &np, n, s->col_phys, NULL, ng * n, 1, s->col_spec,
                                        NULL, 1, ng * half, flags);
    if (!s->col_c2r || !s->col_r2c)
        return gel_fail(err, GEL_ENOMEM, NAN, "gel2d: FFTW planning failed");
    gel2d_columns_refill(s);
    return GEL_OK;
}

void gel2d_columns_free(gel2d *s)
{
    if (s->col_c2r)
        fftw_destroy_plan(s->col_c2r);
    if (s->col_r2c)
        fftw_destroy_plan(s->col_r2c);
    fftw_free(s->col_spec);
    fftw_free(s->col_phys);
    free(s->col_m), free(s->col_l), free(s->col_lo), free(s->col_up), free(s->col_sinv);
    free(s->col_dR), free(s->col_ginv), free(s->col_rhs), free(s->col_z), free(s->col_r);
}

/* r = v - A z for z = the columns' solve of v, up to its truncation to the modes: on the
 * species rows the lateral diffusion that the columns left out (-gdt xi k^2 z, with the
 * reactions' rows exact), on the mechanics rows v - (M - gdt L_k) z by the rows' products. */
static void lateral_part(const gel2d *s, int m, const double *zp, const double *vp, double *rp)
{
    double g = s->col_g, k2 = kx(s, m) * kx(s, m);
    const double *val = s->nlv + (size_t)m * s->pat.nnz;
    int n = s->ch->n;
    for (int i = 0; i < s->grid.n; i++)
        for (int k = 0; k < n_sp(s, i); k++) {
            double xi = k >= s->ch->n_mobile ? 0.0 : i < s->ng ? s->co.xi_gel[k] : s->co.xi_sup[k];
            rp[jsp(s, i, k)] = -g * xi * k2 * zp[jsp(s, i, k)];
        }
    for (int i = 0; i < s->ng; i++)
        for (int row = jg(s, i, n); row < jg(s, i, s->nf); row++) {
            double a = 0;
            for (int p = s->nl_rp[row]; p < s->nl_rp[row + 1]; p++)
                a += val[p] * zp[s->nl_ci[p]];
            rp[row] = vp[row] - a;
        }
}

void gel2d_columns_lateral(gel2d *s, const double *v, const double *z, double *r)
{
    double t0 = gel_clock();
#pragma omp parallel for schedule(static) num_threads(thread_tuner_threads(&s->tuner))
    for (int p = 0; p < 2 * s->nm; p++) {
        size_t at = (size_t)p * s->nb;
        lateral_part(s, p / 2, z + at, v + at, r + at);
    }
    s->timing.columns += gel_clock() - t0;
}
