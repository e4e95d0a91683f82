/* The 2D film's per-mode linear operators (gel2d_internal.h): transport, the Biot problem's
 * momentum and Darcy rows, the mass matrix, and the reaction pattern of the preconditioner,
 * each assembled as a stream of (row, col, value) whose rows and columns are the same for
 * every mode (a zero coefficient is still an entry) and whose values depend on k. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gel2d_internal.h"

/* ---- linear forms: the discrete stresses as lists of (unknown, coefficient) */
typedef struct {
    int n;
    int idx[16];
    double v[16];
} lform;

static void lf_add(lform *f, int idx, double v)
{
    f->idx[f->n] = idx;
    f->v[f->n++] = v;
}

static void lf_axpy(lform *dst, double a, const lform *src)
{
    for (int q = 0; q < src->n; q++)
        lf_add(dst, src->idx[q], a * src->v[q]);
}

static void emit_form(sp_sink *sk, int row, double scale, const lform *f)
{
    for (int q = 0; q < f->n; q++)
        sp_emit(sk, row, f->idx[q], scale * f->v[q]);
}

/* d/dz and the average over cell i of the unknown v (s->vux or s->vuz) on its two nodes. */
static lform node_diff(const gel2d *s, int i, int v)
{
    lform f = { 0 };
    double inv = 1.0 / s->grid.width[i];
    lf_add(&f, jg(s, i, v), inv);
    if (i > 0)
        lf_add(&f, jg(s, i - 1, v), -inv);
    return f;
}

static lform node_mean(const gel2d *s, int i, int v)
{
    lform f = { 0 };
    lf_add(&f, jg(s, i, v), 0.5);
    if (i > 0)
        lf_add(&f, jg(s, i - 1, v), 0.5);
    return f;
}

/* Volumetric strain e = d_x u_x + d_z u_z = -k U + d_z u_z in cell i (no U: d_z u_z). */
static lform strain(const gel2d *s, int i, double k)
{
    lform e = node_diff(s, i, s->vuz);
    if (s->vux >= 0) {
        lform ub = node_mean(s, i, s->vux);
        lf_axpy(&e, -k, &ub);
    }
    return e;
}

/* p' - s: the isotropic stress that the elastic strain balances. */
static lform pstar(const gel2d *s, int i)
{
    lform f = { 0 };
    lf_add(&f, jp(s, i), 1.0);
    for (int q = 0; q < s->co.n_stress; q++)
        lf_add(&f, jsp(s, i, s->co.stress_sp[q]), -s->co.stress_coef[q]);
    return f;
}

/* sigma_zz, sigma_xz / i and sigma_xx in cell i. */
static lform sigma_zz(const gel2d *s, int i, double k)
{
    lform f = { 0 }, dz = node_diff(s, i, s->vuz), e = strain(s, i, k), ps = pstar(s, i);
    lf_axpy(&f, 2 * s->mu, &dz);
    lf_axpy(&f, s->lam, &e);
    lf_axpy(&f, -1.0, &ps);
    return f;
}

static lform sigma_xz(const gel2d *s, int i, double k)
{
    lform f = { 0 }, dz = node_diff(s, i, s->vux), uz = node_mean(s, i, s->vuz);
    lf_axpy(&f, s->mu, &dz);
    lf_axpy(&f, s->mu * k, &uz);
    return f;
}

static lform sigma_xx(const gel2d *s, int i, double k)
{
    lform f = { 0 }, ub = node_mean(s, i, s->vux), e = strain(s, i, k), ps = pstar(s, i);
    lf_axpy(&f, -2 * s->mu * k, &ub);
    lf_axpy(&f, s->lam, &e);
    lf_axpy(&f, -1.0, &ps);
    return f;
}

/* Momentum balance on the dual cell of node j (between the centres of cells j-1 and j;
 * the top one is half a cell with a traction-free top face). */
static void emit_momentum(const gel2d *s, int j, double k, sp_sink *sk)
{
    int below = j - 1, top = j == s->ng;
    double W = s->col.W[j - 1];
    lform xz_b = sigma_xz(s, below, k), zz_b = sigma_zz(s, below, k), xx_b = sigma_xx(s, below, k);
    if (top) {
        emit_form(sk, jux(s, j), -1.0, &xz_b);
        emit_form(sk, jux(s, j), k * W, &xx_b);
        emit_form(sk, juz(s, j), -1.0, &zz_b);
        emit_form(sk, juz(s, j), -0.5 * k * W, &xz_b); /* sigma_xz falls to 0 at the top */
        return;
    }
    lform xz_a = sigma_xz(s, j, k), zz_a = sigma_zz(s, j, k), xx_a = sigma_xx(s, j, k);
    double tb = s->grid.width[below] / (2 * W), ta = s->grid.width[j] / (2 * W);
    emit_form(sk, jux(s, j), 1.0, &xz_a);
    emit_form(sk, jux(s, j), -1.0, &xz_b);
    emit_form(sk, jux(s, j), k * W * tb, &xx_b);
    emit_form(sk, jux(s, j), k * W * ta, &xx_a);
    emit_form(sk, juz(s, j), 1.0, &zz_a);
    emit_form(sk, juz(s, j), -1.0, &zz_b);
    emit_form(sk, juz(s, j), -k * W * tb, &xz_b);
    emit_form(sk, juz(s, j), -k * W * ta, &xz_a);
}

/* ---- the reduced film (model.lateral_mechanics = 0): each gel column has the 1D column's
 * uniaxial mechanics, u_x = 0 and d/dz sigma_zz = 0 with the strain d_z u_z alone (no
 * sigma_xz, no sigma_xx, no d_x u_x). The columns are then coupled only through what moves
 * between them: lateral diffusion of copper and acid (-xi k^2, emit_diffusion), lateral
 * seepage of solvent (Darcy's -k^2 p', kept in emit_darcy: q = -grad p' stays the 2D flow)
 * and the advection by that flow. For k = 0 every term is the full model's, so a uniform
 * front gives the same film (and the 1D column). No U unknowns (u_x = 0). */
static void emit_momentum_uniaxial(const gel2d *s, int j, sp_sink *sk)
{
    lform zz_b = sigma_zz(s, j - 1, 0.0);
    emit_form(sk, juz(s, j), -1.0, &zz_b);
    if (j < s->ng) {
        lform zz_a = sigma_zz(s, j, 0.0);
        emit_form(sk, juz(s, j), 1.0, &zz_a);
    }
}

/* The k that the gel's strain sees: none in the reduced film. */
static double strain_k(const gel2d *s, double k) { return s->cfg.model.lateral_mechanics ? k : 0.0; }

/* The top value p'(1) = sum of the stress terms of the mobile species at z = 1 (-nu c(1)
 * for the default chemistry), scaled by g, into row. */
static void emit_top_pressure(const gel2d *s, int row, double g, sp_sink *sk)
{
    for (int q = 0; q < s->co.n_stress; q++) {
        int sp = s->co.stress_sp[q];
        if (sp >= s->ch->n_mobile)
            continue;
        double c = s->co.stress_coef[q] * (s->cfg.model.interface_pressure ? 0.0 : 1.0);
        sp_emit(sk, row, jsp(s, s->ng - 1, sp), c * g * s->col.wL[sp]);
        sp_emit(sk, row, jsp(s, s->ng, sp), c * g * s->col.wR[sp]);
    }
}

/* lap p' in cell i: bottom impermeable, top p'(1) from the mobile species. */
static void emit_darcy(const gel2d *s, int i, double k, sp_sink *sk)
{
    int row = jp(s, i);
    double inv = 1.0 / s->grid.width[i];
    if (i > 0) {
        double g = inv / s->col.W[i - 1];
        sp_emit(sk, row, jp(s, i), -g);
        sp_emit(sk, row, jp(s, i - 1), g);
    }
    double g = inv / s->col.W[i];
    sp_emit(sk, row, jp(s, i), -g);
    if (i + 1 < s->ng)
        sp_emit(sk, row, jp(s, i + 1), g);
    else
        emit_top_pressure(s, row, g, sk);
    sp_emit(sk, row, jp(s, i), -k * k);
}

/* Every mobile species diffuses: -xi k^2 in x, finite volumes in z. */
static void emit_diffusion(const gel2d *s, double k, sp_sink *sk)
{
    const double *w = s->grid.width;
    int nm = s->ch->n_mobile;
    for (int j = 0; j + 1 < s->grid.n; j++)
        for (int q = 0; q < nm; q++) {
            int l = jsp(s, j, q), r = jsp(s, j + 1, q);
            sp_emit_exchange(sk, l, r, s->col.T[q][j], w[j], w[j + 1]);
        }
    for (int j = 0; j < s->grid.n; j++)
        for (int q = 0; q < nm; q++) {
            double xi = j < s->ng ? s->co.xi_gel[q] : s->co.xi_sup[q];
            sp_emit(sk, jsp(s, j, q), jsp(s, j, q), -xi * k * k);
        }
}

static void emit_linear(const gel2d *s, double k, sp_sink *sk)
{
    emit_diffusion(s, k, sk);
    for (int i = 0; i < s->ng; i++)
        emit_darcy(s, i, k, sk);
    for (int j = 1; j <= s->ng; j++) {
        if (s->cfg.model.lateral_mechanics)
            emit_momentum(s, j, k, sk);
        else
            emit_momentum_uniaxial(s, j, sk);
    }
}

/* Mass matrix: identity on the species; the strain on the pressure rows; zero on the
 * (algebraic) momentum rows. */
static void emit_mass(const gel2d *s, double k, sp_sink *sk)
{
    for (int j = 0; j < s->grid.n; j++)
        for (int q = 0; q < s->ch->n_mobile; q++)
            sp_emit(sk, jsp(s, j, q), jsp(s, j, q), 1.0);
    for (int i = 0; i < s->ng; i++) {
        for (int q = s->ch->n_mobile; q < s->ch->n; q++)
            sp_emit(sk, jg(s, i, q), jg(s, i, q), 1.0);
        lform e = strain(s, i, strain_k(s, k));
        emit_form(sk, jp(s, i), 1.0, &e);
    }
}

/* Reaction Jacobian of one gel cell at the point values v[n], on the declared entries. */
static void emit_reaction(const gel2d *s, int i, const double *v, sp_sink *sk)
{
    int n = s->ch->n;
    double R[GEL_SPECIES_MAX], dR[GEL_SPECIES_MAX * GEL_SPECIES_MAX] = { 0 };
    if (v)
        s->ch->react(s->ch, &s->cfg.model, v, R, dR);
    for (int q = 0; q < s->n_dr; q++) {
        int r = s->rate_sp[s->dr_row[q]], c = s->dr_col[q];
        sp_emit(sk, jg(s, i, r), jg(s, i, c), dR[r * n + c]);
    }
}

void gel2d_emit_reactions(const gel2d *s, const double *mean, sp_sink *sk)
{
    for (int i = 0; i < s->ng; i++)
        emit_reaction(s, i, mean ? mean + s->ch->n * i : NULL, sk);
}

/* ---- operators: build the (row, col) lists once and the values of every mode */

typedef void (*emitter)(const gel2d *s, double k, sp_sink *sk);

/* The entries do not depend on k (a zero coefficient is still an entry). */
static int count_emissions(const gel2d *s, emitter e)
{
    sp_sink sk = { 0 };
    e(s, 1.0, &sk);
    return sk.k;
}

/* The operators' values for every mode (again after parameters changed). */
static void fill_values(const gel2d *s, emitter e, int n, double *vals)
{
    for (int m = 0; m < s->nm; m++) {
        sp_sink v = { .vals = vals + (size_t)m * n };
        e(s, kx(s, m), &v);
    }
}

static gel_status record(const gel2d *s, emitter e, int *n, int **rows, int **cols, double **vals,
                         gel_error *err)
{
    *n = count_emissions(s, e);
    *rows = malloc(sizeof(int) * (size_t)*n);
    *cols = malloc(sizeof(int) * (size_t)*n);
    *vals = malloc(sizeof(double) * (size_t)*n * (size_t)s->nm);
    if (*n == 0 || !*rows || !*cols || !*vals)
        return gel_fail(err, GEL_ENOMEM, NAN, "gel2d: out of memory");
    sp_sink sk = { .rows = *rows, .cols = *cols };
    e(s, 0.0, &sk);
    fill_values(s, e, *n, *vals);
    return GEL_OK;
}

static void emit_all(const gel2d *s, double k, sp_sink *sk)
{
    emit_mass(s, k, sk);
    emit_linear(s, k, sk);
    gel2d_emit_reactions(s, NULL, sk);
}

gel_status gel2d_build_operators(gel2d *s, gel_error *err)
{
    gel_status st = record(s, emit_linear, &s->nL, &s->Lr, &s->Lc, &s->Lv, err);
    if (st == GEL_OK)
        st = record(s, emit_mass, &s->nM, &s->Mr, &s->Mc, &s->Mv, err);
    if (st != GEL_OK)
        return st;
    s->nR = s->n_dr * s->ng;
    int total = count_emissions(s, emit_all);
    int *rows = malloc(sizeof(int) * (size_t)total), *cols = malloc(sizeof(int) * (size_t)total);
    s->Rv = calloc((size_t)s->nR, sizeof(double));
    if (!rows || !cols || !s->Rv) {
        free(rows);
        free(cols);
        return gel_fail(err, GEL_ENOMEM, NAN, "gel2d: out of memory");
    }
    sp_sink sk = { .rows = rows, .cols = cols };
    emit_all(s, 0.0, &sk);
    st = sp_pattern_build(&s->pat, s->nb, total, rows, cols, err);
    free(rows);
    free(cols);
    return st;
}

void gel2d_refill_operators(gel2d *s)
{
    fill_values(s, emit_linear, s->nL, s->Lv);
    fill_values(s, emit_mass, s->nM, s->Mv);
}
