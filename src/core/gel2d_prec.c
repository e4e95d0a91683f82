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
    for (int q = 0; q < s->nb; q++) { /* each unknown's lateral diffusivity (0: none) */
        int cell, k = species_at(s, q, &cell);
        int mobile = k >= 0 && k < s->ch->n_mobile;
        s->col_xi[q] = !mobile ? 0.0 : cell < s->ng ? s->co.xi_gel[k] : s->co.xi_sup[k];
    }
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

/* The block sweeps below are written for any block size n and called through
 * with_size(), which gives the compiler the default chemistry's 4 (and the supernatant's 2)
 * as constants: the factors were the largest share of the preconditioner's instructions with
 * n a variable. */
#define ALWAYS_INLINE static inline __attribute__((always_inline))

/* inv = A^-1 (n x n, row-major; A destroyed) by Gauss-Jordan with partial pivoting; 0 if A
 * is singular. */
ALWAYS_INLINE int invert(int n, double *A, double *inv)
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
        if (p != c)
            for (int j = 0; j < n; j++) {
                double t = A[c * n + j];
                A[c * n + j] = A[p * n + j], A[p * n + j] = t;
                t = inv[c * n + j];
                inv[c * n + j] = inv[p * n + j], inv[p * n + j] = t;
            }
        double d = 1.0 / A[c * n + c];
        for (int j = 0; j < n; j++)
            A[c * n + j] *= d, inv[c * n + j] *= d;
        for (int r = 0; r < n; r++) {
            if (r == c)
                continue;
            double f = A[r * n + c];
            for (int j = 0; j < n; j++)
                A[r * n + j] -= f * A[c * n + j], inv[r * n + j] -= f * inv[c * n + j];
        }
    }
    return 1;
}

/* The eliminated block of a cell with ns species: m - g l - g dR (n x n rows; dR NULL:
 * none) minus the link to the cell above (na species, its inverse above_inv; NULL at the
 * lid) through up and lo, inverted into inv. Transport links the nm mobile species only. */
ALWAYS_INLINE int eliminate(int n, int nm, int ns, int na, const double *m, const double *l,
                            const double *dR, double g, const double *up, const double *lo,
                            const double *above_inv, double *inv)
{
    double A[GEL_SPECIES_MAX * GEL_SPECIES_MAX];
    for (int r = 0; r < ns; r++)
        for (int c = 0; c < ns; c++)
            A[r * ns + c] = m[r * n + c] - g * l[r * n + c] - (dR ? g * dR[r * n + c] : 0.0);
    for (int r = 0; above_inv && r < nm; r++)
        for (int c = 0; c < nm; c++)
            A[r * ns + c] -= g * g * up[r] * above_inv[r * na + c] * lo[c];
    return invert(ns, A, inv);
}

/* The gel's blocks at point x, from the top cell (whose cell above is the supernatant's
 * lowest, eliminated already) down. */
ALWAYS_INLINE int factor_point(const gel2d *s, int n, int nm, double g, int x)
{
    int nn = n * n, ng = s->ng, bad = 0, sup = s->grid.n > ng;
    double *inv = s->col_ginv + (size_t)x * ng * nn;
    const double *dR = s->col_dR + (size_t)x * nn; /* cell i's at i nxp nn */
    for (int i = ng - 1; i >= 0; i--) {
        int top = i + 1 == ng;
        const double *above = !top ? inv + (size_t)(i + 1) * nn : sup ? s->col_sinv : NULL;
        bad |= !eliminate(n, nm, n, top ? nm : n, s->col_m + (size_t)i * nn,
                          s->col_l + (size_t)i * nn,
                          dR + (size_t)i * s->nxp * nn, g, s->col_up + (size_t)i * n,
                          s->col_lo + (size_t)(i + 1) * n, above, inv + (size_t)i * nn);
    }
    return bad;
}

/* The columns' factors at the Jacobian's state (s->col_dR, cell_jacobian) for gdt g. */
gel_status gel2d_columns_factor(gel2d *s, double g, gel_error *err)
{
    int n = s->ch->n, nn = n * n, N = s->grid.n, ng = s->ng, nm = s->ch->n_mobile, bad = 0;
    double t0 = gel_clock();
    for (int i = N - 1; i >= ng; i--) /* the supernatant: no reaction, the same at every x */
        bad |= !eliminate(n, nm, nm, nm, s->col_m + (size_t)i * nn,
                          s->col_l + (size_t)i * nn, NULL, g, s->col_up + (size_t)i * n,
                          s->col_lo + (size_t)(i + 1 < N ? i + 1 : i) * n,
                          i + 1 < N ? s->col_sinv + (size_t)(i + 1 - ng) * nn : NULL,
                          s->col_sinv + (size_t)(i - ng) * nn);
#pragma omp parallel for schedule(static) reduction(| : bad) num_threads(thread_tuner_threads(&s->tuner))
    for (int x = 0; x < distinct_points(s); x++)
        bad |= n == 4 && nm == 2 ? factor_point(s, 4, 2, g, x) : factor_point(s, n, nm, g, x);
    s->col_g = g;
    s->timing.columns += gel_clock() - t0;
    if (bad)
        return gel_fail(err, GEL_ESOLVE, NAN, "gel2d: a species column is singular");
    return GEL_OK;
}

/* out = base + inv (r + g w o y) over the ns species of one cell, the link (w o y) on its
 * first nl (r, base: NULL for zero). */
ALWAYS_INLINE void block_step(int ns, int nl, const double *inv, const double *r, double g,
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

/* One mode part's supernatant (nm species a cell), from the lid down: y_i into o, then the
 * gel's top cell's right-hand side in rg (the cell's species). */
ALWAYS_INLINE void supernatant_down(const gel2d *s, int nm, const double *r, double *o,
                                    double *rg)
{
    int n = s->ch->n, nn = n * n, ng = s->ng, N = s->grid.n, at = s->nf * ng;
    double g = s->col_g, zero[GEL_SPECIES_MAX] = { 0 };
    for (int i = N - 1; i >= ng; i--) {
        int q = at + nm * (i - ng);
        block_step(nm, nm, s->col_sinv + (size_t)(i - ng) * nn, r + q, g,
                   s->col_up + (size_t)i * n, i + 1 < N ? o + q + nm : zero, NULL, o + q);
    }
    for (int k = 0; k < n; k++)
        rg[k] = r[jsp(s, ng - 1, k)] +
                (k < nm && N > ng ? g * s->col_up[(ng - 1) * n + k] * o[at + k] : 0.0);
}

/* One mode part's supernatant from the gel up: x_i = y_i + g inv (lo o x_{i-1}). */
ALWAYS_INLINE void supernatant_up(const gel2d *s, int nm, double *o)
{
    int n = s->ch->n, nn = n * n, at = s->nf * s->ng;
    for (int i = s->ng; i < s->grid.n; i++) {
        int q = at + nm * (i - s->ng);
        const double *below = i == s->ng ? o + jsp(s, i - 1, 0) : o + q - nm;
        double y[GEL_SPECIES_MAX];
        memcpy(y, o + q, sizeof(double) * (size_t)nm);
        block_step(nm, nm, s->col_sinv + (size_t)(i - s->ng) * nn, NULL, s->col_g,
                   s->col_lo + (size_t)i * n, below, y, o + q);
    }
}

/* The gel's species on the points, a column's values together: point x, cell i, species k. */
#define PT(x, i) (s->col_phys + ((size_t)(x) * s->ng + (size_t)(i)) * (size_t)s->ch->n)

/* The gel's column at point x, in place on its lines: down (y), then up (x). */
ALWAYS_INLINE void gel_point_column(const gel2d *s, int n, int x)
{
    int nn = n * n, ng = s->ng;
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

/* Cell i's species of the mode parts r (the top cell's from top, n per part) to its lines:
 * zero-padded spectra, then FFTW's new-array execute on the cell's lines (as in gel2d.c). */
static void cell_out(gel2d *s, const double *r, const double *top, int i)
{
    int half = nh(s), n = s->ch->n;
    for (int f = 0; f < n; f++) {
        fftw_complex *L = s->col_spec + (size_t)(f * s->ng + i) * half;
        int idx = jg(s, i, f);
        for (int m = 0; m < s->nm && i + 1 < s->ng; m++)
            L[m] = mode_coef(s, r, (size_t)s->nb, m, idx);
        for (int m = 0; m < s->nm && i + 1 == s->ng; m++)
            L[m] = mode_coef(s, top, (size_t)n, m, f);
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
            if (s->np > 1)
                part(s, o, m, 1)[idx] = scale * cimag(L[m]);
        }
    }
}

void gel2d_columns_solve(gel2d *s, const double *r, double *o)
{
    int parts = s->np * s->nm, nt = thread_tuner_threads(&s->tuner), nm = s->ch->n_mobile;
    double *top = s->col_rhs; /* per part: the gel's top cell with the supernatant folded in */
    int n = s->ch->n;
    double t0 = gel_clock();
#pragma omp parallel for schedule(static) num_threads(nt)
    for (int p = 0; p < parts; p++) {
        size_t at = (size_t)p * s->nb;
        for (int i = 0; i < s->ng; i++) /* the mechanics rows (the species are all written) */
            memset(o + at + jg(s, i, n), 0, sizeof(double) * (size_t)(s->nf - n));
        if (nm == 2)
            supernatant_down(s, 2, r + at, o + at, top + (size_t)p * n);
        else
            supernatant_down(s, nm, r + at, o + at, top + (size_t)p * n);
    }
#pragma omp parallel for schedule(static) num_threads(nt)
    for (int i = 0; i < s->ng; i++)
        cell_out(s, r, top, i);
#pragma omp parallel for schedule(static) num_threads(nt)
    for (int x = 0; x < distinct_points(s); x++)
        if (n == 4)
            gel_point_column(s, 4, x);
        else
            gel_point_column(s, n, x);
    mirror_points(s, s->col_phys, (size_t)(s->ng * n), (size_t)(s->ng * n));
#pragma omp parallel for schedule(static) num_threads(nt)
    for (int i = 0; i < s->ng; i++)
        cell_back(s, i, o);
#pragma omp parallel for schedule(static) num_threads(nt)
    for (int p = 0; p < parts; p++)
        if (nm == 2)
            supernatant_up(s, 2, o + (size_t)p * s->nb);
        else
            supernatant_up(s, nm, o + (size_t)p * s->nb);
    s->timing.columns += gel_clock() - t0;
}

static gel_status species_links(gel2d *s, gel_error *err);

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
    s->col_rhs = malloc(sizeof(double) * (size_t)(s->np * s->nm * n));
    s->col_z = malloc(sizeof(double) * (size_t)s->n);
    s->col_xi = malloc(sizeof(double) * (size_t)s->nb);
    s->col_r = malloc(sizeof(double) * (size_t)s->n);
    s->col_spec = fftw_malloc(sizeof(fftw_complex) * (size_t)(n * ng) * (size_t)half);
    s->col_phys = fftw_malloc(sizeof(double) * (size_t)(n * ng) * (size_t)np);
    if (!s->col_m || !s->col_l || !s->col_lo || !s->col_up || !s->col_sinv || !s->col_dR ||
        !s->col_ginv || !s->col_rhs || !s->col_spec || !s->col_phys || !s->col_z || !s->col_r ||
        !s->col_xi)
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
    return species_links(s, err);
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
    free(s->col_xi), free(s->lat_rp), free(s->lat_p);
}

/* r = v - A z for z = the columns' solve of v, up to its truncation to the modes: on the
 * species rows the lateral diffusion that the columns left out (-gdt xi k^2 z, with the
 * reactions' rows exact), on the mechanics rows v - (M - gdt L_k) z by the rows' products.
 * Both parts of mode m at once: they share the rows' values and indices. */
static void lateral_mode(const gel2d *s, int m, const double *z, const double *v, double *r)
{
    double f = -s->col_g * kx(s, m) * kx(s, m);
    const double *val = s->nlv + (size_t)m * s->pat.nnz, *xi = s->col_xi;
    size_t nb = (size_t)s->nb, at = part_index(s, m, 0) * nb;
    const double *z0 = z + at, *z1 = z0 + nb, *v0 = v + at, *v1 = v0 + nb;
    double *r0 = r + at, *r1 = r0 + nb;
    int n = s->ch->n, two = s->np > 1;
    for (size_t q = 0; q < nb; q++) /* the mechanics rows' zeros are overwritten below */
        r0[q] = f * xi[q] * z0[q];
    for (size_t q = 0; two && q < nb; q++)
        r1[q] = f * xi[q] * z1[q];
    int per = s->nf - n; /* the mechanics rows of a gel cell */
    for (int i = 0; i < s->ng; i++)
        for (int k = 0; k < per; k++) {
            int row = jg(s, i, n + k), at = i * per + k;
            double a0 = 0, a1 = 0;
            for (int q = s->lat_rp[at]; q < s->lat_rp[at + 1]; q++) {
                int p = s->lat_p[q], c = s->nl_ci[p];
                a0 += val[p] * z0[c];
                a1 += two ? val[p] * z1[c] : 0.0;
            }
            r0[row] = v0[row] - a0;
            if (two)
                r1[row] = v1[row] - a1;
        }
}

/* The mechanics rows' entries in species columns (z of the columns has no mechanics). */
static gel_status species_links(gel2d *s, gel_error *err)
{
    int n = s->ch->n, per = s->nf - n, rows = s->ng * per, count = 0, cell;
    s->lat_rp = malloc(sizeof(int) * (size_t)(rows + 1));
    s->lat_p = malloc(sizeof(int) * (size_t)s->pat.nnz);
    if (!s->lat_rp || !s->lat_p)
        return gel_fail(err, GEL_ENOMEM, NAN, "gel2d: out of memory");
    for (int at = 0; at < rows; at++) {
        int row = jg(s, at / per, n + at % per);
        s->lat_rp[at] = count;
        for (int p = s->nl_rp[row]; p < s->nl_rp[row + 1]; p++)
            if (species_at(s, s->nl_ci[p], &cell) >= 0)
                s->lat_p[count++] = p;
    }
    s->lat_rp[rows] = count;
    return GEL_OK;
}

void gel2d_columns_lateral(gel2d *s, const double *v, const double *z, double *r)
{
    double t0 = gel_clock();
#pragma omp parallel for schedule(static) num_threads(thread_tuner_threads(&s->tuner))
    for (int m = 0; m < s->nm; m++)
        lateral_mode(s, m, z, v, r);
    s->timing.columns += gel_clock() - t0;
}
