/* The periodic 2D film (model.md "Equations").
 *
 * x: Fourier modes k_m = 2 pi m / Lambda, m = 0 .. nx/2 - 1 (the Nyquist mode is dropped:
 * it has no well-defined derivative). A field is f(x) = sum over m of f_m e^{i k x} + c.c.
 * z: the 1D column's finite volumes (column.h) in every mode.
 *
 * Phase trick: with u_x = i U (U the stored coefficient), every linear operator of the
 * model is real for each k, so the real and imaginary parts of a mode evolve under the same
 * real matrix: one factorization per mode serves both (two right-hand sides).
 *
 * Gel mechanics, per mode, the full linear Biot problem (quasi-static, index-1 DAE):
 *   momentum (algebraic):  d/dz sigma_xz + d/dx sigma_xx = 0,  d/dz sigma_zz + d/dx sigma_xz = 0
 *   mass (differential):   d/dt (div u) = lap p'      (div q = 0, q = -grad p + du/dt)
 * with sigma = m (grad u + grad u^T) + I (l div u - p' + s), s = gamma b + chi beta - nu c,
 * p' = p + K phi_p^2 / 2. u on the gel's faces ("nodes"), p' and the chemistry in cells.
 * Substrate: u = 0, dp/dz = 0. Top: sigma . n = 0 and p'(1) = -nu c(1). The supernatant's
 * traction on the gel (viscous stress and P, relative size 1/Pi = 4e-9) is neglected: the gel
 * sees a traction-free top (model.md). For k = 0 these equations are exactly the 1D column's
 * (whose u equation is their time integral), so a uniform front reproduces gel1d.
 *
 * Transport: c and a diffuse in both domains (-xi k^2 in x, finite volumes in z) and are
 * advected by the lab-frame flow (q in the gel, the closed-form Stokes flow above: stokes.h);
 * reactions and advective fluxes are evaluated in physical space on 3nx/2 points (quadratic
 * products de-aliased by the 3/2 rule).
 *
 * Time: the ESDIRK integrator with the mass matrix; each Newton step is solved by GMRES on
 * the exact Jacobian (linear part per mode + reaction Jacobian in physical space),
 * preconditioned per mode by KLU factors of M - gdt (L_k + R), R the x-averaged reaction
 * Jacobian: exact for a uniform front, close for the weakly perturbed one. */
#include "gel2d.h"

#include <complex.h>
#include <fftw3.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "column.h"
#include "esdirk.h"
#include "gmres.h"
#include "sparse.h"
#include "stokes.h"

enum { NF_GEL = 7, NF_SUP = 2 };          /* unknowns per gel cell / supernatant cell */
enum { VC, VA, VB, VE, VP, VUX, VUZ };    /* offsets in a gel cell (E: bound acid beta) */
enum { N_CHEM = 4 };                      /* c, a, b, beta: the fields reactions see */
enum { GMRES_RESTART = 30 };
/* Inexact Newton could stop GMRES at 1e-3, but the early stop leaks rounding-level
 * asymmetry into the odd modes, which then grows to ~atol (measured: mirror asymmetry 5e-9
 * at 1e-3, 1e-12 at 1e-6, at the same run time: fewer Newton iterations make up for it). */
static const double GMRES_RTOL = 1e-6;
static const double BAND = 1e-4;          /* half-width of the centre band, in Lambda */

typedef struct {
    int k;
    int *rows, *cols;
    double *vals;
} sink;

struct gel2d {
    gel_config cfg;
    gel_grid1d grid;
    gel_column col;
    int ng, ns, nb;      /* gel cells, supernatant cells, unknowns per mode part */
    int nx, nm, nxp;     /* physical points, modes, padded points */
    int n;               /* all unknowns: 2 nm nb (real and imaginary part of each mode) */
    double mu, lam;      /* m and l of model.md from the Poisson ratio, 2m + l = 1 */
    /* per-mode linear operator L and mass M, as (row, col) lists shared by all modes and
     * values per mode */
    int nL, nM, nR;
    int *Lr, *Lc, *Mr, *Mc;
    double *Lv, *Mv;     /* nm x nL, nm x nM */
    double *Rv;          /* nR: x-averaged reaction Jacobian (same for every mode) */
    sp_pattern pat;      /* of M - gdt (L + R): emissions M, then L, then R */
    sp_solver *prec;     /* one per mode */
    double gdt_prec;
    /* physical space */
    fftw_plan c2r, r2c;  /* N_CHEM ng lines, padded */
    fftw_complex *spec;
    double *phys, *Yphys;
    gmres_work gm;
    double gdt_solve;
    const double *Y_solve;
    unsigned char *mask;
    ode_integrator integ;
    gel_stats stats;
    double t_out;
    double *y_out, *y_work;
    double *trig_cos, *trig_sin; /* cos, sin of k_m x_j, nm x nx: the fields' synthesis */
    int event_pending;
    gel_outputs out;
    gel2d_timing timing;
    /* advection by the flow of the last accepted step (see advection()) */
    int adv_on;
    fftw_plan adv_c2r, adv_r2c;  /* n lines of every cell, padded */
    fftw_complex *adv_spec;
    double *adv_vx, *adv_vz;     /* physical V_x at cell centres, V_z at inner faces */
    double *adv_c, *adv_flux;
};

/* ---- indices in a mode part */
static int jc(const gel2d *s, int cell) { return cell < s->ng ? NF_GEL * cell + VC : NF_GEL * s->ng + NF_SUP * (cell - s->ng); }
static int ja(const gel2d *s, int cell) { return jc(s, cell) + 1; }
static int jg(int cell, int v) { return NF_GEL * cell + v; }           /* gel cell unknown */
static int jux(int node) { return NF_GEL * (node - 1) + VUX; }          /* node >= 1 */
static int juz(int node) { return NF_GEL * (node - 1) + VUZ; }
static double kx(const gel2d *s, int m) { return 2.0 * 3.14159265358979323846 * m / s->cfg.model.Lambda; }
static double *part(const gel2d *s, double *y, int m, int im) { return y + (size_t)(2 * m + im) * s->nb; }

static void advection(const gel2d *s, const double *y, double *f);
static void update_flow(gel2d *s);

static void emit(sink *sk, int row, int col, double v)
{
    if (sk->rows) {
        sk->rows[sk->k] = row;
        sk->cols[sk->k] = col;
    } else if (sk->vals) {
        sk->vals[sk->k] = v;
    }
    sk->k++; /* with neither, the sink only counts */
}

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

static void emit_form(sink *sk, int row, double scale, const lform *f)
{
    for (int q = 0; q < f->n; q++)
        emit(sk, row, f->idx[q], scale * f->v[q]);
}

/* d/dz and the average over cell i of the unknown v (VUX or VUZ) on its two nodes. */
static lform node_diff(const gel2d *s, int i, int v)
{
    lform f = { 0 };
    double inv = 1.0 / s->grid.width[i];
    lf_add(&f, NF_GEL * i + v, inv);
    if (i > 0)
        lf_add(&f, NF_GEL * (i - 1) + v, -inv);
    return f;
}

static lform node_mean(int i, int v)
{
    lform f = { 0 };
    lf_add(&f, NF_GEL * i + v, 0.5);
    if (i > 0)
        lf_add(&f, NF_GEL * (i - 1) + v, 0.5);
    return f;
}

/* Volumetric strain e = d_x u_x + d_z u_z = -k U + d_z u_z in cell i. */
static lform strain(const gel2d *s, int i, double k)
{
    lform e = node_diff(s, i, VUZ), ub = node_mean(i, VUX);
    lf_axpy(&e, -k, &ub);
    return e;
}

/* p' - s: the isotropic stress that the elastic strain balances. */
static lform pstar(const gel2d *s, int i)
{
    const gel_model *m = &s->cfg.model;
    lform f = { 0 };
    lf_add(&f, jg(i, VP), 1.0);
    lf_add(&f, jg(i, VB), -m->gamma);
    lf_add(&f, jg(i, VE), -m->chi);
    lf_add(&f, jg(i, VC), m->nu);
    return f;
}

/* sigma_zz, sigma_xz / i and sigma_xx in cell i. */
static lform sigma_zz(const gel2d *s, int i, double k)
{
    lform f = { 0 }, dz = node_diff(s, i, VUZ), e = strain(s, i, k), ps = pstar(s, i);
    lf_axpy(&f, 2 * s->mu, &dz);
    lf_axpy(&f, s->lam, &e);
    lf_axpy(&f, -1.0, &ps);
    return f;
}

static lform sigma_xz(const gel2d *s, int i, double k)
{
    lform f = { 0 }, dz = node_diff(s, i, VUX), uz = node_mean(i, VUZ);
    lf_axpy(&f, s->mu, &dz);
    lf_axpy(&f, s->mu * k, &uz);
    return f;
}

static lform sigma_xx(const gel2d *s, int i, double k)
{
    lform f = { 0 }, ub = node_mean(i, VUX), e = strain(s, i, k), ps = pstar(s, i);
    lf_axpy(&f, -2 * s->mu * k, &ub);
    lf_axpy(&f, s->lam, &e);
    lf_axpy(&f, -1.0, &ps);
    return f;
}

/* Momentum balance on the dual cell of node j (between the centres of cells j-1 and j;
 * the top one is half a cell with a traction-free top face). */
static void emit_momentum(const gel2d *s, int j, double k, sink *sk)
{
    int below = j - 1, top = j == s->ng;
    double W = s->col.W[j - 1];
    lform xz_b = sigma_xz(s, below, k), zz_b = sigma_zz(s, below, k), xx_b = sigma_xx(s, below, k);
    if (top) {
        emit_form(sk, jux(j), -1.0, &xz_b);
        emit_form(sk, jux(j), k * W, &xx_b);
        emit_form(sk, juz(j), -1.0, &zz_b);
        emit_form(sk, juz(j), -0.5 * k * W, &xz_b); /* sigma_xz falls to 0 at the top */
        return;
    }
    lform xz_a = sigma_xz(s, j, k), zz_a = sigma_zz(s, j, k), xx_a = sigma_xx(s, j, k);
    double tb = s->grid.width[below] / (2 * W), ta = s->grid.width[j] / (2 * W);
    emit_form(sk, jux(j), 1.0, &xz_a);
    emit_form(sk, jux(j), -1.0, &xz_b);
    emit_form(sk, jux(j), k * W * tb, &xx_b);
    emit_form(sk, jux(j), k * W * ta, &xx_a);
    emit_form(sk, juz(j), 1.0, &zz_a);
    emit_form(sk, juz(j), -1.0, &zz_b);
    emit_form(sk, juz(j), -k * W * tb, &xz_b);
    emit_form(sk, juz(j), -k * W * ta, &xz_a);
}

/* lap p' in cell i: bottom impermeable, top p'(1) = -nu c(1). */
static void emit_darcy(const gel2d *s, int i, double k, sink *sk)
{
    int row = jg(i, VP);
    double inv = 1.0 / s->grid.width[i];
    if (i > 0) {
        double g = inv / s->col.W[i - 1];
        emit(sk, row, jg(i, VP), -g);
        emit(sk, row, jg(i - 1, VP), g);
    }
    double g = inv / s->col.W[i];
    emit(sk, row, jg(i, VP), -g);
    if (i + 1 < s->ng) {
        emit(sk, row, jg(i + 1, VP), g);
    } else {
        double nu = s->cfg.model.nu;
        emit(sk, row, jc(s, s->ng - 1), -nu * g * s->col.wL);
        emit(sk, row, jc(s, s->ng), -nu * g * s->col.wR);
    }
    emit(sk, row, jg(i, VP), -k * k);
}

static void emit_diffusion(const gel2d *s, double k, sink *sk)
{
    const double *w = s->grid.width;
    const gel_model *m = &s->cfg.model;
    for (int j = 0; j + 1 < s->grid.n; j++) {
        int l[2] = { jc(s, j), ja(s, j) }, r[2] = { jc(s, j + 1), ja(s, j + 1) };
        double T[2] = { s->col.Tc[j], s->col.Ta[j] };
        for (int q = 0; q < 2; q++) {
            emit(sk, l[q], l[q], -T[q] / w[j]);
            emit(sk, l[q], r[q], T[q] / w[j]);
            emit(sk, r[q], r[q], -T[q] / w[j + 1]);
            emit(sk, r[q], l[q], T[q] / w[j + 1]);
        }
    }
    for (int j = 0; j < s->grid.n; j++) {
        int gel = j < s->ng;
        emit(sk, jc(s, j), jc(s, j), -(gel ? m->xi_c : m->xi_c_sup) * k * k);
        emit(sk, ja(s, j), ja(s, j), -(gel ? m->xi_a : m->xi_a_sup) * k * k);
    }
}

static void emit_linear(const gel2d *s, double k, sink *sk)
{
    emit_diffusion(s, k, sk);
    for (int i = 0; i < s->ng; i++)
        emit_darcy(s, i, k, sk);
    for (int j = 1; j <= s->ng; j++)
        emit_momentum(s, j, k, sk);
}

/* Mass matrix: identity on c, a, b, beta; the strain on the pressure rows; zero on the
 * (algebraic) momentum rows. */
static void emit_mass(const gel2d *s, double k, sink *sk)
{
    for (int j = 0; j < s->grid.n; j++) {
        emit(sk, jc(s, j), jc(s, j), 1.0);
        emit(sk, ja(s, j), ja(s, j), 1.0);
    }
    for (int i = 0; i < s->ng; i++) {
        emit(sk, jg(i, VB), jg(i, VB), 1.0);
        emit(sk, jg(i, VE), jg(i, VE), 1.0);
        lform e = strain(s, i, k);
        emit_form(sk, jg(i, VP), 1.0, &e);
    }
}

/* Reaction Jacobian of one gel cell, from point values (c, a, b, beta); order fixed. */
static void emit_reaction(const gel2d *s, int i, const double v[N_CHEM], sink *sk)
{
    const gel_model *m = &s->cfg.model;
    double r = m->r, c = v[0], a = v[1], b = v[2], be = v[3];
    int C = jg(i, VC), A = jg(i, VA), B = jg(i, VB), E = jg(i, VE);
    int cols[4] = { C, A, B, E };
    double dR[4] = { -r * (m->phi_star - 2 * b - be), r * b, r * (a + 2 * c), r * c };
    for (int q = 0; q < 4; q++) {
        emit(sk, C, cols[q], dR[q]);
        emit(sk, B, cols[q], -dR[q]);
    }
    double dRa_a = r * (m->phi_star - be), dRa_be = -r * a;
    emit(sk, A, A, -dRa_a);
    emit(sk, A, E, -dRa_be);
    emit(sk, E, A, dRa_a);
    emit(sk, E, E, dRa_be);
}

static void emit_reactions(const gel2d *s, const double *mean, sink *sk)
{
    double zero[N_CHEM] = { 0 };
    for (int i = 0; i < s->ng; i++)
        emit_reaction(s, i, mean ? mean + N_CHEM * i : zero, sk);
}

/* ---- operators: build the (row, col) lists once and the values of every mode */

typedef void (*emitter)(const gel2d *s, double k, sink *sk);

/* The entries do not depend on k (a zero coefficient is still an entry). */
static int count_emissions(const gel2d *s, emitter e)
{
    sink sk = { 0 };
    e(s, 1.0, &sk);
    return sk.k;
}

/* The operators' values for every mode (again after parameters changed). */
static void fill_values(const gel2d *s, emitter e, int n, double *vals)
{
    for (int m = 0; m < s->nm; m++) {
        sink v = { .vals = vals + (size_t)m * n };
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
    sink sk = { .rows = *rows, .cols = *cols };
    e(s, 0.0, &sk);
    fill_values(s, e, *n, *vals);
    return GEL_OK;
}

/* ---- physical space: the chemistry fields of the gel cells on the padded x grid */

static int nh(const gel2d *s) { return s->nxp / 2 + 1; }

/* Zero-padded spectra of the N_CHEM fields of y (line f * ng + i) into s->spec. */
static void gather_chem(const gel2d *s, const double *y)
{
    for (int f = 0; f < N_CHEM; f++)
        for (int i = 0; i < s->ng; i++) {
            fftw_complex *L = s->spec + (size_t)(f * s->ng + i) * nh(s);
            int idx = jg(i, f);
            for (int m = 0; m < s->nm; m++)
                L[m] = y[(size_t)(2 * m) * s->nb + idx] + I * y[(size_t)(2 * m + 1) * s->nb + idx];
            for (int m = s->nm; m < nh(s); m++)
                L[m] = 0;
        }
}

static double clock_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void to_physical(const gel2d *s, const double *y, double *phys)
{
    double t0 = clock_now();
    gather_chem(s, y);
    fftw_execute_dft_c2r(s->c2r, s->spec, phys);
    ((gel2d *)s)->timing.transforms += clock_now() - t0; /* statistics only */
}

/* Adds the transforms of the physical lines R (copper release, 0..ng-1) and Ra (acid
 * binding, ng..2ng-1) to the c, a, b, beta rows of f, scaled by 1/nxp. */
static void add_reaction_spectra(const gel2d *s, double *R, double *f)
{
    double t0 = clock_now();
    fftw_execute_dft_r2c(s->r2c, R, s->spec);
    double scale = 1.0 / s->nxp;
    for (int i = 0; i < s->ng; i++) {
        const fftw_complex *Rcu = s->spec + (size_t)i * nh(s), *Ra = s->spec + (size_t)(s->ng + i) * nh(s);
        for (int m = 0; m < s->nm; m++)
            for (int im = 0; im < 2; im++) {
                double *fp = part(s, f, m, im);
                double rc = scale * (im ? cimag(Rcu[m]) : creal(Rcu[m]));
                double ra = scale * (im ? cimag(Ra[m]) : creal(Ra[m]));
                fp[jg(i, VC)] += rc;
                fp[jg(i, VB)] -= rc;
                fp[jg(i, VA)] -= ra;
                fp[jg(i, VE)] += ra;
            }
    }
    ((gel2d *)s)->timing.transforms += clock_now() - t0;
}

#define PHYS(ph, f, i) ((ph) + (size_t)((f) * s->ng + (i)) * s->nxp)

static void reactions(const gel2d *s, const double *y, double *f)
{
    const gel_model *m = &s->cfg.model;
    to_physical(s, y, s->phys);
    double t0 = clock_now();
    double *R = s->phys + (size_t)N_CHEM * s->ng * s->nxp; /* 2 ng lines after the fields */
    for (int i = 0; i < s->ng; i++) {
        const double *c = PHYS(s->phys, 0, i), *a = PHYS(s->phys, 1, i);
        const double *b = PHYS(s->phys, 2, i), *be = PHYS(s->phys, 3, i);
        double *Rcu = R + (size_t)i * s->nxp, *Ra = R + (size_t)(s->ng + i) * s->nxp;
        for (int x = 0; x < s->nxp; x++) {
            Rcu[x] = m->r * (a[x] * b[x] - c[x] * (m->phi_star - 2 * b[x] - be[x]));
            Ra[x] = m->r * a[x] * (m->phi_star - be[x]);
        }
    }
    ((gel2d *)s)->timing.reactions += clock_now() - t0;
    add_reaction_spectra(s, R, f);
}

/* The reaction Jacobian at the state whose fields are in s->Yphys, applied to v. */
static void reaction_jv(const gel2d *s, const double *v, double *f)
{
    const gel_model *m = &s->cfg.model;
    to_physical(s, v, s->phys);
    double t0 = clock_now();
    double *R = s->phys + (size_t)N_CHEM * s->ng * s->nxp;
    for (int i = 0; i < s->ng; i++) {
        const double *c = PHYS(s->Yphys, 0, i), *a = PHYS(s->Yphys, 1, i);
        const double *b = PHYS(s->Yphys, 2, i), *be = PHYS(s->Yphys, 3, i);
        const double *dc = PHYS(s->phys, 0, i), *da = PHYS(s->phys, 1, i);
        const double *db = PHYS(s->phys, 2, i), *dbe = PHYS(s->phys, 3, i);
        double *Rcu = R + (size_t)i * s->nxp, *Ra = R + (size_t)(s->ng + i) * s->nxp;
        for (int x = 0; x < s->nxp; x++) {
            Rcu[x] = m->r * (b[x] * da[x] + a[x] * db[x] - (m->phi_star - 2 * b[x] - be[x]) * dc[x] +
                             c[x] * (2 * db[x] + dbe[x]));
            Ra[x] = m->r * ((m->phi_star - be[x]) * da[x] - a[x] * dbe[x]);
        }
    }
    ((gel2d *)s)->timing.reactions += clock_now() - t0;
    add_reaction_spectra(s, R, f);
}

/* ---- the semi-discrete system M y' = F(y) */

static void apply_lists(const gel2d *s, int n, const int *rows, const int *cols, const double *vals,
                        const double *x, double *out)
{
#pragma omp parallel for schedule(static)
    for (int m = 0; m < s->nm; m++) {
        const double *v = vals + (size_t)m * n;
        for (int im = 0; im < 2; im++) {
            const double *xp = x + (size_t)(2 * m + im) * s->nb;
            double *op = out + (size_t)(2 * m + im) * s->nb;
            for (int q = 0; q < n; q++)
                op[rows[q]] += v[q] * xp[cols[q]];
        }
    }
}

static void rhs(void *ctx, const double *y, double *f)
{
    const gel2d *s = ctx;
    memset(f, 0, sizeof(double) * (size_t)s->n);
    apply_lists(s, s->nL, s->Lr, s->Lc, s->Lv, y, f);
    reactions(s, y, f);
    advection(s, y, f);
}

static void mass(void *ctx, const double *x, double *Mx)
{
    const gel2d *s = ctx;
    memset(Mx, 0, sizeof(double) * (size_t)s->n);
    apply_lists(s, s->nM, s->Mr, s->Mc, s->Mv, x, Mx);
}

/* ---- the Newton matrix M - gdt J: GMRES preconditioned per mode */

/* Values of M - gdt (L_k + R) for mode m into its solver, then its factorization. */
static gel_status factor_mode(gel2d *s, int m, double gdt, int *full, gel_error *err)
{
    const int *slot = s->pat.slot;
    double *Ax = s->prec[m].Ax;
    const double *Mv = s->Mv + (size_t)m * s->nM, *Lv = s->Lv + (size_t)m * s->nL;
    memset(Ax, 0, sizeof(double) * (size_t)s->pat.nnz);
    for (int q = 0; q < s->nM; q++)
        Ax[slot[q]] += Mv[q];
    for (int q = 0; q < s->nL; q++)
        Ax[slot[s->nM + q]] -= gdt * Lv[q];
    for (int q = 0; q < s->nR; q++)
        Ax[slot[s->nM + s->nL + q]] -= gdt * s->Rv[q];
    return sp_solver_factor(&s->prec[m], full, err);
}

/* The modes are independent: OpenMP spreads them over the cores. */
static gel_status factor_modes(gel2d *s, double gdt, gel_stats *st, gel_error *err)
{
    double t0 = clock_now();
    long fulls = 0;
    int failed = -1;
    gel_error e_m = { 0 };
#pragma omp parallel for schedule(static) reduction(+ : fulls)
    for (int m = 0; m < s->nm; m++) {
        int full = 0;
        gel_error e;
        if (factor_mode(s, m, gdt, &full, &e) != GEL_OK) {
#pragma omp critical
            {
                failed = m;
                e_m = e;
            }
        }
        fulls += full;
    }
    st->factorizations += fulls;
    st->refactorizations += s->nm - fulls;
    s->timing.linear += clock_now() - t0;
    if (failed >= 0) {
        if (err)
            *err = e_m;
        return e_m.code;
    }
    s->gdt_prec = gdt;
    return GEL_OK;
}

/* J's reaction part is linear in the fields, so its x-average is its value at the x-mean
 * fields: the mode-0 coefficients. */
static gel_status setup(void *ctx, const double *y, int new_jac, double gdt, gel_stats *st,
                        gel_error *err)
{
    gel2d *s = ctx;
    if (new_jac) {
        double *mean = malloc(sizeof(double) * (size_t)(N_CHEM * s->ng));
        if (!mean)
            return gel_fail(err, GEL_ENOMEM, NAN, "gel2d: out of memory");
        for (int i = 0; i < s->ng; i++)
            for (int f = 0; f < N_CHEM; f++)
                mean[N_CHEM * i + f] = y[jg(i, f)];
        sink sk = { .vals = s->Rv };
        emit_reactions(s, mean, &sk);
        free(mean);
        st->jac_evals++;
    }
    return factor_modes(s, gdt, st, err);
}

static void newton_matrix_apply(void *ctx, const double *x, double *Ax)
{
    gel2d *s = ctx;
    double *Jx = s->y_work;
    memset(Jx, 0, sizeof(double) * (size_t)s->n);
    apply_lists(s, s->nL, s->Lr, s->Lc, s->Lv, x, Jx);
    reaction_jv(s, x, Jx);
    advection(s, x, Jx); /* linear in c and a: the flow is frozen over a step */
    mass(s, x, Ax);
    for (int i = 0; i < s->n; i++)
        Ax[i] -= s->gdt_solve * Jx[i];
}

static gel_status precondition(void *ctx, double *x, gel_error *err)
{
    gel2d *s = ctx;
    double t0 = clock_now();
    int failed = 0;
#pragma omp parallel for schedule(static) reduction(| : failed)
    for (int m = 0; m < s->nm; m++)
        failed |= sp_solver_solve_many(&s->prec[m], x + (size_t)(2 * m) * s->nb, 2, NULL) != GEL_OK;
    s->timing.linear += clock_now() - t0;
    if (failed)
        return gel_fail(err, GEL_ESOLVE, NAN, "gel2d: a mode's preconditioner solve failed");
    return GEL_OK;
}

static gel_status solve(void *ctx, const double *Y, double gdt, double *b, gel_stats *st,
                        gel_error *err)
{
    gel2d *s = ctx;
    to_physical(s, Y, s->Yphys);
    s->gdt_solve = gdt;
    gmres_operator op = { .ctx = s, .apply = newton_matrix_apply, .precondition = precondition };
    int iters = 0;
    gel_status r = gmres_solve(&s->gm, &op, b, GMRES_RTOL, GMRES_RESTART, &iters, err);
    st->solves += iters + 1;
    st->krylov_iters += iters;
    return r;
}

/* ---- set-up */

static gel_status check_config(const gel_config *cfg, gel_error *err)
{
    if (cfg->dimension != 2)
        return gel_fail(err, GEL_EINVAL, NAN, "gel2d: scene.dimension is %d, not 2", cfg->dimension);
    if (cfg->grid.nx % 4 != 0)
        return gel_fail(err, GEL_EINVAL, NAN, "grid.nx = %d must be a multiple of 4 (3/2-rule padding)",
                        cfg->grid.nx);
    return GEL_OK;
}

/* m and l of the stress law from the Poisson ratio, with 2m + l = 1 (stresses in pbar). */
static void elastic_moduli(double poisson, double *mu, double *lam)
{
    double ratio = poisson / (1.0 - 2.0 * poisson); /* l / (2m) */
    *mu = 0.5 / (1.0 + ratio);
    *lam = 1.0 - 2.0 * *mu;
}

static void emit_all(const gel2d *s, double k, sink *sk)
{
    emit_mass(s, k, sk);
    emit_linear(s, k, sk);
    emit_reactions(s, NULL, sk);
}

static gel_status build_operators(gel2d *s, gel_error *err)
{
    gel_status st = record(s, emit_linear, &s->nL, &s->Lr, &s->Lc, &s->Lv, err);
    if (st == GEL_OK)
        st = record(s, emit_mass, &s->nM, &s->Mr, &s->Mc, &s->Mv, err);
    if (st != GEL_OK)
        return st;
    s->nR = 12 * s->ng;
    int total = count_emissions(s, emit_all);
    int *rows = malloc(sizeof(int) * (size_t)total), *cols = malloc(sizeof(int) * (size_t)total);
    s->Rv = calloc((size_t)s->nR, sizeof(double));
    if (!rows || !cols || !s->Rv) {
        free(rows);
        free(cols);
        return gel_fail(err, GEL_ENOMEM, NAN, "gel2d: out of memory");
    }
    sink sk = { .rows = rows, .cols = cols };
    emit_all(s, 0.0, &sk);
    st = sp_pattern_build(&s->pat, s->nb, total, rows, cols, err);
    free(rows);
    free(cols);
    return st;
}

static gel_status build_solvers(gel2d *s, gel_error *err)
{
    s->prec = calloc((size_t)s->nm, sizeof(sp_solver));
    if (!s->prec)
        return gel_fail(err, GEL_ENOMEM, NAN, "gel2d: out of memory");
    for (int m = 0; m < s->nm; m++) {
        gel_status st = sp_solver_init(&s->prec[m], &s->pat, err);
        if (st != GEL_OK)
            return st;
    }
    return gmres_alloc(&s->gm, s->n, GMRES_RESTART, err);
}

static gel_status build_transforms(gel2d *s, gel_error *err)
{
    int lines = N_CHEM * s->ng, half = nh(s), n = s->nxp;
    s->spec = fftw_malloc(sizeof(fftw_complex) * (size_t)lines * (size_t)half);
    s->phys = fftw_malloc(sizeof(double) * (size_t)(lines + 2 * s->ng) * (size_t)n);
    s->Yphys = fftw_malloc(sizeof(double) * (size_t)lines * (size_t)n);
    if (!s->spec || !s->phys || !s->Yphys)
        return gel_fail(err, GEL_ENOMEM, NAN, "gel2d: out of memory");
    s->c2r = fftw_plan_many_dft_c2r(1, &n, lines, s->spec, NULL, 1, half, s->phys, NULL, 1, n,
                                    FFTW_ESTIMATE);
    double *R = s->phys + (size_t)lines * n;
    s->r2c = fftw_plan_many_dft_r2c(1, &n, 2 * s->ng, R, NULL, 1, n, s->spec, NULL, 1, half,
                                    FFTW_ESTIMATE);
    if (!s->c2r || !s->r2c)
        return gel_fail(err, GEL_ENOMEM, NAN, "gel2d: FFTW planning failed");
    int all = s->grid.n;
    s->adv_spec = fftw_malloc(sizeof(fftw_complex) * (size_t)all * (size_t)half);
    s->adv_vx = fftw_malloc(sizeof(double) * (size_t)all * (size_t)n);
    s->adv_vz = fftw_malloc(sizeof(double) * (size_t)all * (size_t)n);
    s->adv_c = fftw_malloc(sizeof(double) * (size_t)all * (size_t)n);
    s->adv_flux = fftw_malloc(sizeof(double) * (size_t)all * (size_t)n);
    if (!s->adv_spec || !s->adv_vx || !s->adv_vz || !s->adv_c || !s->adv_flux)
        return gel_fail(err, GEL_ENOMEM, NAN, "gel2d: out of memory");
    s->adv_c2r = fftw_plan_many_dft_c2r(1, &n, all, s->adv_spec, NULL, 1, half, s->adv_c, NULL, 1, n,
                                        FFTW_ESTIMATE);
    s->adv_r2c = fftw_plan_many_dft_r2c(1, &n, all, s->adv_flux, NULL, 1, n, s->adv_spec, NULL, 1,
                                        half, FFTW_ESTIMATE);
    if (!s->adv_c2r || !s->adv_r2c)
        return gel_fail(err, GEL_ENOMEM, NAN, "gel2d: FFTW planning failed");
    return GEL_OK;
}

static gel_status alloc_state(gel2d *s, gel_error *err)
{
    s->y_out = calloc((size_t)s->n, sizeof(double));
    s->y_work = calloc((size_t)s->n, sizeof(double));
    s->mask = malloc((size_t)s->n);
    s->trig_cos = malloc(sizeof(double) * (size_t)s->nm * (size_t)s->nx);
    s->trig_sin = malloc(sizeof(double) * (size_t)s->nm * (size_t)s->nx);
    if (!s->y_out || !s->y_work || !s->mask || !s->trig_cos || !s->trig_sin)
        return gel_fail(err, GEL_ENOMEM, NAN, "gel2d: out of memory");
    for (int m = 0; m < s->nm; m++)
        for (int x = 0; x < s->nx; x++) {
            double arg = 2.0 * 3.14159265358979323846 * (double)((long)m * x % s->nx) / s->nx;
            s->trig_cos[(size_t)m * s->nx + x] = cos(arg);
            s->trig_sin[(size_t)m * s->nx + x] = sin(arg);
        }
    /* p' is algebraic: the method estimates no local error for it */
    memset(s->mask, 1, (size_t)s->n);
    for (int m = 0; m < 2 * s->nm; m++)
        for (int i = 0; i < s->ng; i++)
            s->mask[(size_t)m * s->nb + jg(i, VP)] = 0;
    return GEL_OK;
}

/* ---- initial state and events (model.md "Initial conditions and events") */

/* Front position in zeta at x: nearer the gel by dip_depth over the centre. */
static double front_z0(const gel_config *cfg, double x)
{
    const gel_acid_front *f = &cfg->front;
    double d = x / cfg->model.Lambda - 0.5;
    return f->z0 - f->dip_depth * exp(-d * d / (2.0 * f->dip_width * f->dip_width));
}

/* Supernatant acid of the front profile with phi_i: cell averages at each of the nx points,
 * then their Fourier coefficients (a direct transform: this runs once per event). */
static gel_status set_supernatant_acid(const gel2d *s, double phi_i, double *y)
{
    double *line = malloc(sizeof(double) * (size_t)s->nx);
    if (!line)
        return GEL_ENOMEM;
    double L = s->cfg.model.Lambda;
    for (int j = s->ng; j < s->grid.n; j++) {
        for (int x = 0; x < s->nx; x++)
            line[x] = gel_front_average(&s->cfg, phi_i, front_z0(&s->cfg, L * x / s->nx),
                                        s->grid.face[j], s->grid.face[j + 1]);
        for (int m = 0; m < s->nm; m++) {
            double re = 0, im = 0, k = kx(s, m);
            for (int x = 0; x < s->nx; x++) {
                double arg = k * L * x / s->nx;
                re += line[x] * cos(arg);
                im -= line[x] * sin(arg);
            }
            part(s, y, m, 0)[ja(s, j)] = re / s->nx;
            part(s, y, m, 1)[ja(s, j)] = im / s->nx;
        }
    }
    free(line);
    return GEL_OK;
}

/* The contracted gel with stored copper: u_z = -gamma b0 z, b = b0 = phi_star / 2 and p = -K phi_p^2 / 2,
 * which satisfies the momentum balance (the DAE starts consistent). */
static gel_status initial_state(const gel2d *s, double *y)
{
    const gel_model *m = &s->cfg.model;
    double b0 = 0.5 * m->phi_star, *y0 = part(s, y, 0, 0);
    memset(y, 0, sizeof(double) * (size_t)s->n);
    for (int i = 0; i < s->ng; i++) {
        y0[jg(i, VB)] = b0;
        y0[juz(i + 1)] = -m->gamma * b0 * s->grid.face[i + 1];
    }
    return set_supernatant_acid(s, s->cfg.front.phi_i, y);
}

/* ---- outputs */

/* Average over the centre band x/Lambda = 0.5 +- BAND of the field with index idx. */
static double band_value(const gel2d *s, const double *y, int idx)
{
    double v = 0, w = BAND * s->cfg.model.Lambda;
    for (int m = 0; m < s->nm; m++) {
        double k = kx(s, m), sinc = m ? sin(k * w) / (k * w) : 1.0;
        v += (m ? 2.0 : 1.0) * sinc * ((m % 2) ? -1.0 : 1.0) * part(s, (double *)y, m, 0)[idx];
    }
    return v;
}

static void update_outputs(gel2d *s)
{
    const double *y = s->y_out, *w = s->grid.width, *y0 = y;
    const gel_model *m = &s->cfg.model;
    gel_outputs *o = &s->out;
    *o = (gel_outputs){ .t = s->t_out, .h = 1.0 + band_value(s, y, juz(s->ng)) };
    o->c_interface = s->col.wL * band_value(s, y, jc(s, s->ng - 1)) + s->col.wR * band_value(s, y, jc(s, s->ng));
    double cu = 0, acid = 0; /* mode 0: totals per unit length, bound plus free */
    for (int i = 0; i < s->ng; i++) {
        o->bound_cu += w[i] * band_value(s, y, jg(i, VB));
        o->bound_acid += w[i] * band_value(s, y, jg(i, VE));
        o->p_avg += w[i] * band_value(s, y, jg(i, VP));
        cu += w[i] * y0[jg(i, VB)];
        acid += w[i] * y0[jg(i, VE)];
    }
    o->p_avg -= 0.5 * m->K * m->phi_p * m->phi_p; /* p = p' - K phi_p^2 / 2, gel depth 1 */
    for (int j = 0; j < s->grid.n; j++) {
        cu += w[j] * y0[jc(s, j)];
        acid += w[j] * y0[ja(s, j)];
    }
    o->cu_total = cu;
    o->acid_total = acid;
}

void gel2d_outputs_get(const gel2d *s, gel_outputs *o) { *o = s->out; }
double gel2d_time(const gel2d *s) { return s->t_out; }
const gel_stats *gel2d_stats(const gel2d *s) { return &s->stats; }
const gel_config *gel2d_config(const gel2d *s) { return &s->cfg; }
const gel_grid1d *gel2d_grid(const gel2d *s) { return &s->grid; }
const gel2d_timing *gel2d_timing_get(const gel2d *s) { return &s->timing; }

/* ---- time stepping */

static void restart(gel2d *s, const double *y, double t)
{
    ode_restart(&s->integ, y, t);
    if (y != s->y_out)
        memcpy(s->y_out, y, sizeof(double) * (size_t)s->n);
    s->t_out = t;
    update_outputs(s);
}

static gel_status step_to(gel2d *s, double t_target, double t_stop, gel_error *err)
{
    while (s->integ.t < t_target) {
        gel_status st = ode_step(&s->integ, t_stop, err);
        if (st != GEL_OK)
            return st;
        update_flow(s);
    }
    return GEL_OK;
}

static gel_status apply_event(gel2d *s, gel_error *err)
{
    memcpy(s->y_out, s->integ.y, sizeof(double) * (size_t)s->n);
    if (set_supernatant_acid(s, s->cfg.event.phi_i, s->y_out) != GEL_OK)
        return gel_fail(err, GEL_ENOMEM, s->cfg.event.time, "gel2d: out of memory");
    restart(s, s->y_out, s->cfg.event.time);
    s->event_pending = 0;
    return GEL_OK;
}

gel_status gel2d_advance(gel2d *s, double t_out, gel_error *err)
{
    if (!(t_out >= s->t_out))
        return gel_fail(err, GEL_EINVAL, s->t_out, "gel2d_advance: t_out = %g is before t = %g",
                        t_out, s->t_out);
    gel_status st = GEL_OK;
    if (s->event_pending && t_out >= s->cfg.event.time) {
        st = step_to(s, s->cfg.event.time, s->cfg.event.time, err);
        if (st == GEL_OK)
            st = apply_event(s, err);
        if (st != GEL_OK)
            return st;
    }
    double t_stop = s->event_pending ? s->cfg.event.time : INFINITY;
    if ((st = step_to(s, t_out, t_stop, err)) != GEL_OK)
        return st;
    ode_interpolate(&s->integ, t_out, s->y_out);
    s->t_out = t_out;
    update_outputs(s);
    return GEL_OK;
}

/* ---- life cycle */


static gel_status build(gel2d *s, gel_error *err)
{
    gel_status st = gel_grid1d_build(&s->cfg.grid, s->cfg.model.alpha, &s->grid, err);
    if (st != GEL_OK)
        return st;
    s->ng = s->grid.n_gel;
    s->ns = s->grid.n_sup;
    s->nb = NF_GEL * s->ng + NF_SUP * s->ns;
    s->nx = s->cfg.grid.nx;
    s->nm = s->nx / 2;
    s->nxp = 3 * s->nx / 2;
    s->n = 2 * s->nm * s->nb;
    elastic_moduli(s->cfg.model.poisson, &s->mu, &s->lam);
    if ((st = gel_column_alloc(&s->col, &s->grid, err)) != GEL_OK)
        return st;
    gel_column_build(&s->col, &s->grid, &s->cfg.model);
    if ((st = build_operators(s, err)) == GEL_OK && (st = build_solvers(s, err)) == GEL_OK &&
        (st = build_transforms(s, err)) == GEL_OK)
        st = alloc_state(s, err);
    if (st != GEL_OK)
        return st;
    ode_problem p = { .n = s->n, .ctx = s, .rhs = rhs, .mass = mass, .norm_mask = s->mask,
                      .norm_blocks = 2 * s->nm,
                      .lin = { .ctx = s, .setup = setup, .solve = solve } };
    ode_opts o = ode_opts_from(&s->cfg.solver);
    return ode_init(&s->integ, &p, &o, &s->stats, err);
}

gel_status gel2d_create(const gel_config *cfg, gel2d **out, gel_error *err)
{
    *out = NULL;
    gel_status st = check_config(cfg, err);
    if (st != GEL_OK)
        return st;
    gel2d *s = calloc(1, sizeof *s);
    if (!s)
        return gel_fail(err, GEL_ENOMEM, NAN, "gel2d: out of memory");
    s->cfg = *cfg;
    st = build(s, err);
    if (st == GEL_OK && initial_state(s, s->y_out) != GEL_OK)
        st = gel_fail(err, GEL_ENOMEM, NAN, "gel2d: out of memory");
    if (st != GEL_OK) {
        gel2d_free(&s);
        return st;
    }
    s->event_pending = !isnan(cfg->event.time);
    restart(s, s->y_out, 0.0);
    *out = s;
    return GEL_OK;
}

void gel2d_free(gel2d **ps)
{
    gel2d *s = *ps;
    if (!s)
        return;
    ode_free(&s->integ);
    for (int m = 0; s->prec && m < s->nm; m++)
        sp_solver_free(&s->prec[m]);
    free(s->prec);
    sp_pattern_free(&s->pat);
    gmres_free(&s->gm);
    if (s->c2r)
        fftw_destroy_plan(s->c2r);
    if (s->r2c)
        fftw_destroy_plan(s->r2c);
    fftw_free(s->spec);
    fftw_free(s->phys);
    fftw_free(s->Yphys);
    if (s->adv_c2r)
        fftw_destroy_plan(s->adv_c2r);
    if (s->adv_r2c)
        fftw_destroy_plan(s->adv_r2c);
    fftw_free(s->adv_spec);
    fftw_free(s->adv_vx);
    fftw_free(s->adv_vz);
    fftw_free(s->adv_c);
    fftw_free(s->adv_flux);
    free(s->Lr), free(s->Lc), free(s->Lv), free(s->Mr), free(s->Mc), free(s->Mv), free(s->Rv);
    free(s->y_out);
    free(s->y_work);
    free(s->mask);
    free(s->trig_cos);
    free(s->trig_sin);
    gel_column_free(&s->col);
    gel_grid1d_free(&s->grid);
    free(s);
    *ps = NULL;
}

/* Live changes (diffusivities, mobility, moduli, rates, tolerances): the operators are
 * rebuilt and the integrator restarts at the current output time with a fresh Jacobian.
 * The momentum balance is re-established by the first step's stages (they enforce it). */
gel_status gel2d_reconfigure(gel2d *s, const gel_config *cfg, gel_error *err)
{
    const char *key = NULL;
    if (!gel_config_restart_equal(&s->cfg, cfg, &key))
        return gel_fail(err, GEL_EINVAL, s->t_out, "%s changes the initial state or grid: restart needed", key);
    s->cfg = *cfg;
    elastic_moduli(s->cfg.model.poisson, &s->mu, &s->lam);
    gel_column_build(&s->col, &s->grid, &s->cfg.model);
    fill_values(s, emit_linear, s->nL, s->Lv);
    fill_values(s, emit_mass, s->nM, s->Mv);
    ode_opts o = ode_opts_from(&cfg->solver);
    ode_set_opts(&s->integ, &o);
    restart(s, s->y_out, s->t_out);
    return GEL_OK;
}

/* ---- fields on the physical grid */

/* Value at x of entry idx of coefficient blocks laid out like the state (2 nm blocks of
 * stride entries): sum over modes of (re + i im) e^{i k x} + c.c. With times_i the
 * coefficient is multiplied by i first (u_x = i U and the other x components). */
static double synth(const gel2d *s, const double *coef, int stride, int idx, int x, int times_i)
{
    double v = 0;
    for (int m = 0; m < s->nm; m++) {
        double re = coef[(size_t)(2 * m) * stride + idx], im = coef[(size_t)(2 * m + 1) * stride + idx];
        if (times_i) {
            double t = re;
            re = -im;
            im = t;
        }
        size_t q = (size_t)m * s->nx + x;
        v += (m ? 2.0 : 1.0) * (re * s->trig_cos[q] - im * s->trig_sin[q]);
    }
    return v;
}

void gel2d_height_profile(const gel2d *s, double *h)
{
    for (int x = 0; x < s->nx; x++)
        h[x] = 1.0 + synth(s, s->y_out, s->nb, juz(s->ng), x, 0);
}

/* p' at the gel nodes 0..ng of one mode part: weighted cell averages, p'(1) = -nu c(1) on top. */
static double node_pressure(const gel2d *s, const double *yp, int j)
{
    if (j == 0)
        return yp[jg(0, VP)];
    if (j == s->ng)
        return -s->cfg.model.nu * (s->col.wL * yp[jc(s, s->ng - 1)] + s->col.wR * yp[jc(s, s->ng)]);
    double W = s->col.W[j - 1], tb = s->grid.width[j - 1] / (2 * W);
    return tb * yp[jg(j - 1, VP)] + (1 - tb) * yp[jg(j, VP)];
}

/* Lab-frame flux q = -grad p' + du/dt at gel node j of one mode part (qt: q_x = i qt). */
static void node_flux(const gel2d *s, const double *yp, const double *dyp, double k, int j,
                      double *qt, double *qz)
{
    double pn = node_pressure(s, yp, j);
    *qt = -k * pn + (j > 0 ? dyp[jux(j)] : 0.0);
    if (j == 0) {
        *qz = 0.0; /* impermeable substrate, fixed gel */
        return;
    }
    double below = yp[jg(j - 1, VP)], above = j < s->ng ? yp[jg(j, VP)] : pn;
    *qz = -(above - below) / s->col.W[j - 1] + dyp[juz(j)];
}

/* Velocity coefficients (vt: V_x = i vt) at every cell centre of one mode part: q in the
 * gel (mean of the cell's nodes), Stokes flow above, driven by q at the interface; and, if
 * vzf is not NULL, V_z at the inner faces 1..n-1 (index face - 1). */
static void flow_part(const gel2d *s, const double *yp, const double *dyp, int m, double *vt,
                      double *vz, double *vzf)
{
    double k = kx(s, m), qt[2] = { 0 }, qz[2] = { 0 };
    node_flux(s, yp, dyp, k, 0, &qt[0], &qz[0]);
    for (int i = 0; i < s->ng; i++) {
        node_flux(s, yp, dyp, k, i + 1, &qt[1], &qz[1]);
        vt[i] = 0.5 * (qt[0] + qt[1]);
        vz[i] = 0.5 * (qz[0] + qz[1]);
        if (vzf)
            vzf[i] = qz[1];
        qt[0] = qt[1];
        qz[0] = qz[1];
    }
    stokes_mode sm;
    if (m > 0)
        stokes_mode_solve(&sm, k, s->cfg.model.alpha, qt[1], qz[1]);
    for (int j = s->ng; j < s->grid.n; j++) {
        double unused;
        vt[j] = vz[j] = 0.0; /* the mean mode carries no flow: its q vanishes */
        if (m > 0)
            stokes_mode_eval(&sm, s->grid.center[j] - 1.0, &vt[j], &vz[j]);
        if (vzf && j + 1 < s->grid.n) {
            vzf[j] = 0.0;
            if (m > 0)
                stokes_mode_eval(&sm, s->grid.face[j + 1] - 1.0, &unused, &vzf[j]);
        }
    }
}

static gel_status fill_flow(const gel2d *s, gel_fields2d *f, gel_error *err)
{
    int n = s->grid.n;
    double *dy = malloc(sizeof(double) * (size_t)s->n);
    double *vt = malloc(sizeof(double) * (size_t)(2 * s->nm) * n);
    double *vz = malloc(sizeof(double) * (size_t)(2 * s->nm) * n);
    if (!dy || !vt || !vz) {
        free(dy), free(vt), free(vz);
        return gel_fail(err, GEL_ENOMEM, s->t_out, "gel2d: out of memory");
    }
    ode_interpolate_derivative(&s->integ, s->t_out, dy);
    for (int m = 0; m < 2 * s->nm; m++)
        flow_part(s, s->y_out + (size_t)m * s->nb, dy + (size_t)m * s->nb, m / 2,
                  vt + (size_t)m * n, vz + (size_t)m * n, NULL);
    for (int x = 0; x < s->nx; x++) {
        for (int j = 0; j < n; j++) {
            f->vx[(size_t)j * s->nx + x] = synth(s, vt, n, j, x, 1);
            f->vz[(size_t)j * s->nx + x] = synth(s, vz, n, j, x, 0);
        }
    }
    free(dy), free(vt), free(vz);
    return GEL_OK;
}

static void fill_gel(const gel2d *s, gel_fields2d *f)
{
    const double *y = s->y_out;
    int nb = s->nb;
    double off = 0.5 * s->cfg.model.K * s->cfg.model.phi_p * s->cfg.model.phi_p;
    for (int x = 0; x < s->nx; x++) {
        for (int j = 1; j <= s->ng; j++) {
            f->ux[(size_t)j * s->nx + x] = synth(s, y, nb, jux(j), x, 1);
            f->uz[(size_t)j * s->nx + x] = synth(s, y, nb, juz(j), x, 0);
        }
        for (int i = 0; i < s->ng; i++) {
            size_t q = (size_t)i * s->nx + x;
            f->b[q] = synth(s, y, nb, jg(i, VB), x, 0);
            f->beta[q] = synth(s, y, nb, jg(i, VE), x, 0);
            f->p[q] = synth(s, y, nb, jg(i, VP), x, 0) - off;
        }
        for (int j = 0; j < s->grid.n; j++) {
            size_t q = (size_t)j * s->nx + x;
            f->c[q] = synth(s, y, nb, jc(s, j), x, 0);
            f->a[q] = synth(s, y, nb, ja(s, j), x, 0);
        }
    }
}

gel_status gel2d_fields(const gel2d *s, gel_fields2d *f, gel_error *err)
{
    gel_status st = gel_fields2d_alloc(f, s->nx, s->cfg.model.Lambda, &s->grid, err);
    if (st != GEL_OK)
        return st;
    f->t = s->t_out;
    fill_gel(s, f);
    st = fill_flow(s, f, err);
    if (st != GEL_OK)
        gel_fields2d_free(f);
    return st;
}

/* ---- checkpoints: [t_out, event pending, counters, integrator] */

/* t_out, event_pending, adv_on, the stats; then the integrator; then the frozen flow of the
 * advection (update_flow), which the next step uses and which the state does not give back
 * exactly (after an event restart it is still the flow of the step before). */
enum { SNAP_HEAD = 3 + GEL_STATS_PACKED };

static size_t flow_size(const gel2d *s) { return (size_t)s->grid.n * (size_t)s->nxp; }

size_t gel2d_snapshot_size(const gel2d *s)
{
    return SNAP_HEAD + ode_snapshot_size(&s->integ) + 2 * flow_size(s);
}

void gel2d_snapshot_save(gel2d *s, double *buf)
{
    size_t nf = flow_size(s);
    double *flow = buf + SNAP_HEAD + ode_snapshot_size(&s->integ);
    buf[0] = s->t_out;
    buf[1] = s->event_pending;
    buf[2] = s->adv_on;
    gel_stats_pack(&s->stats, buf + 3);
    ode_snapshot_save(&s->integ, buf + SNAP_HEAD);
    memset(flow, 0, sizeof(double) * 2 * nf);  /* no flow yet before the first step */
    if (s->adv_on) {
        memcpy(flow, s->adv_vx, sizeof(double) * nf);
        memcpy(flow + nf, s->adv_vz, sizeof(double) * nf);
    }
}

void gel2d_snapshot_load(gel2d *s, const double *buf)
{
    size_t nf = flow_size(s);
    const double *flow = buf + SNAP_HEAD + ode_snapshot_size(&s->integ);
    s->t_out = buf[0];
    s->event_pending = buf[1] != 0;
    s->adv_on = buf[2] != 0;
    gel_stats_unpack(&s->stats, buf + 3);
    ode_snapshot_load(&s->integ, buf + SNAP_HEAD);
    memcpy(s->adv_vx, flow, sizeof(double) * nf);
    memcpy(s->adv_vz, flow + nf, sizeof(double) * nf);
    ode_interpolate(&s->integ, s->t_out, s->y_out);
    update_outputs(s);
}

/* ---- diagnostics */

int gel2d_block_size(const gel2d *s) { return s->nb; }
double gel2d_wavenumber(const gel2d *s, int m) { return kx(s, m); }

int gel2d_block_index(const gel2d *s, gel2d_var v, int i)
{
    if ((v == GEL2D_C || v == GEL2D_A) && i >= s->ng)
        return v == GEL2D_C ? jc(s, i) : ja(s, i);
    return jg(i, (int)v); /* the gel2d_var order is the cell layout's */
}

void gel2d_apply_linear(const gel2d *s, int m, const double *x, double *Lx)
{
    const double *v = s->Lv + (size_t)m * s->nL;
    memset(Lx, 0, sizeof(double) * (size_t)s->nb);
    for (int q = 0; q < s->nL; q++)
        Lx[s->Lr[q]] += v[q] * x[s->Lc[q]];
}

/* ---- advection of c and a by the lab-frame flow: div (c V) with V = q in the gel and the
 * Stokes flow above.
 *
 * q depends on du/dt, which the stage equations do not have as a function of the state, so
 * the flow is taken from the end of the last accepted step and frozen over the next one
 * (first order in that lag). It is small: the fluid speed stays below 0.02 U0, cell Peclet
 * numbers below 0.1, which is why central face values are stable and the preconditioner can
 * leave it out. Measured on the strong-acid scene (nx = 128, t <= 3): switching it off
 * changes h by at most 1.7e-6, against 1.3e-4 for halving the modes. It is kept because the
 * model has it and it costs ~10 % of a step; a scene with faster flow would need it.
 * Conservative: face fluxes telescope and d/dx has no mean mode. */

/* Coefficients (2 nm parts of n values, times i if asked) to the padded physical grid. */
static void synth_padded(const gel2d *s, const double *coef, int times_i, double *phys)
{
    int n = s->grid.n;
    for (int j = 0; j < n; j++) {
        fftw_complex *L = s->adv_spec + (size_t)j * nh(s);
        for (int m = 0; m < s->nm; m++) {
            double re = coef[(size_t)(2 * m) * n + j], im = coef[(size_t)(2 * m + 1) * n + j];
            L[m] = times_i ? -im + I * re : re + I * im;
        }
        for (int m = s->nm; m < nh(s); m++)
            L[m] = 0;
    }
    fftw_execute_dft_c2r(s->adv_c2r, s->adv_spec, phys);
}

/* The flow at the end of the step just accepted, for the next step's advection. */
static void update_flow(gel2d *s)
{
    int n = s->grid.n;
    double *vt = malloc(sizeof(double) * (size_t)(2 * s->nm) * n);
    double *vz = malloc(sizeof(double) * (size_t)(2 * s->nm) * n);
    double *vf = malloc(sizeof(double) * (size_t)(2 * s->nm) * n);
    if (vt && vz && vf) {
        const double *y = s->integ.y, *dy = s->integ.k[0]; /* derivative at the step's end */
        for (int m = 0; m < 2 * s->nm; m++) {
            vf[(size_t)m * n + n - 1] = 0; /* the lid: no flow through it */
            flow_part(s, y + (size_t)m * s->nb, dy + (size_t)m * s->nb, m / 2, vt + (size_t)m * n,
                      vz + (size_t)m * n, vf + (size_t)m * n);
        }
        synth_padded(s, vt, 1, s->adv_vx);
        synth_padded(s, vf, 0, s->adv_vz);
        s->adv_on = 1;
    }
    free(vt), free(vz), free(vf);
}

/* Adds -div(q V) for q = c and a to f, with V frozen (s->adv_vx, s->adv_vz). */
static void advect_species(const gel2d *s, const double *y, int acid, double *f)
{
    int n = s->grid.n, np = s->nxp;
    for (int j = 0; j < n; j++) {
        fftw_complex *L = s->adv_spec + (size_t)j * nh(s);
        int idx = acid ? ja(s, j) : jc(s, j);
        for (int m = 0; m < s->nm; m++)
            L[m] = y[(size_t)(2 * m) * s->nb + idx] + I * y[(size_t)(2 * m + 1) * s->nb + idx];
        for (int m = s->nm; m < nh(s); m++)
            L[m] = 0;
    }
    fftw_execute_dft_c2r(s->adv_c2r, s->adv_spec, s->adv_c);
    double scale = 1.0 / np;
    for (int pass = 0; pass < 2; pass++) { /* 0: x flux c V_x at centres, 1: z flux at faces */
        for (int j = 0; j < n; j++) {
            const double *c = s->adv_c + (size_t)j * np, *up = j + 1 < n ? c + np : c;
            const double *v = (pass ? s->adv_vz : s->adv_vx) + (size_t)j * np;
            double *F = s->adv_flux + (size_t)j * np;
            for (int x = 0; x < np; x++)
                F[x] = pass ? (j + 1 < n ? 0.5 * (c[x] + up[x]) * v[x] : 0.0) : c[x] * v[x];
        }
        fftw_execute_dft_r2c(s->adv_r2c, s->adv_flux, s->adv_spec);
        for (int j = 0; j < n; j++) {
            int idx = acid ? ja(s, j) : jc(s, j);
            double w = s->grid.width[j];
            const fftw_complex *Fj = s->adv_spec + (size_t)j * nh(s);
            const fftw_complex *Fb = j > 0 ? s->adv_spec + (size_t)(j - 1) * nh(s) : NULL;
            for (int m = 0; m < s->nm; m++) {
                double k = kx(s, m);
                fftw_complex d = pass ? (Fj[m] - (Fb ? Fb[m] : 0)) / w : I * k * Fj[m];
                part(s, f, m, 0)[idx] -= scale * creal(d);
                part(s, f, m, 1)[idx] -= scale * cimag(d);
            }
        }
    }
}

static void advection(const gel2d *s, const double *y, double *f)
{
    if (!s->adv_on)
        return;
    double t0 = clock_now();
    advect_species(s, y, 0, f);
    advect_species(s, y, 1, f);
    ((gel2d *)s)->timing.transforms += clock_now() - t0;
}
