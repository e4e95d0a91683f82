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
 * model.lateral_mechanics = 0 swaps in the reduced film's uniaxial columns (gel2d_ops.c).
 *
 * The species, their diffusivities, stress moduli and reactions come from the chemistry
 * (species.h); c, a, b, beta name the default one's.
 *
 * Transport: the mobile species (c, a) diffuse in both domains (-xi k^2 in x, finite volumes
 * in z) and are advected by the lab-frame flow (q in the gel, the closed-form Stokes flow
 * above: stokes.h); reactions and advective fluxes are evaluated in physical space on 3nx/2
 * points (quadratic products de-aliased by the 3/2 rule).
 *
 * Time: the ESDIRK integrator with the mass matrix; each Newton step is solved by GMRES on
 * the Jacobian (linear part per mode + reaction Jacobian in physical space; the slow
 * advection only in the residual), preconditioned by the species' columns at every x point
 * (the reactions where they are, the vertical transport: gel2d_prec.c) followed by KLU
 * factors per mode of M - gdt (L_k + R), R the x-averaged reaction Jacobian, for the lateral
 * transport and the mechanics.
 *
 * Files: this one (state, reactions, the Newton solves, time stepping, outputs, checkpoints),
 * gel2d_ops.c (the per-mode operators), gel2d_flow.c (flow, advection, physical fields),
 * gel2d_prec.c (the species' columns of the preconditioner), gel2d_split.c (split methods). */
#include "gel2d.h"
#include "model_choice.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "gel2d_internal.h"
#include "material.h"

/* Inexact Newton could stop GMRES at 1e-3, but the early stop leaks rounding-level
 * asymmetry into the odd modes, which then grows to ~atol (mirror asymmetry 5e-9 at 1e-3,
 * 1e-12 at 1e-6); at 1e-5 the film's maximum stays on the same grid point in every row
 * (the asymmetry below the 1e-9 tie) for fewer Krylov iterations (docs/benchmarks.md). */
static const double GMRES_RTOL = 1e-5;

/* ---- physical space: the species of the gel cells on the padded x grid. Line k ng + i
 * of s->phys is species k in cell i; after the n ng species lines come the n_line ng rate
 * lines (l ng + i: the rate of the species rate_sp[q] with line_of[q] = l, line_sign 1).
 *
 * Every pass works cell by cell (a cell's lines: gather, transform, pointwise terms,
 * transform back, scatter), so the cells spread over the threads in one loop: run serially,
 * these passes capped what two threads gained. */

#define PHYS(ph, f, i) ((ph) + (size_t)((f) * s->ng + (i)) * s->nxp)

static double *rate_lines(const gel2d *s) { return s->phys + (size_t)s->ch->n * s->ng * s->nxp; }

/* The species of gel cell i in y to physical space: their zero-padded spectra into s->spec
 * (line k ng + i), then the cell's transform (FFTW's new-array execute; every line starts
 * on a 16-byte boundary, as FFTW's planned arrays do). */
static void cell_to_physical(gel2d *s, const double *y, int i)
{
    for (int f = 0; f < s->ch->n; f++) {
        fftw_complex *L = s->spec + (size_t)(f * s->ng + i) * nh(s);
        int idx = jg(s, i, f);
        for (int m = 0; m < s->nm; m++)
            L[m] = mode_coef(s, y, (size_t)s->nb, m, idx);
        for (int m = s->nm; m < nh(s); m++)
            L[m] = 0;
    }
    fftw_execute_dft_c2r(s->c2r, s->spec + (size_t)i * nh(s), PHYS(s->phys, 0, i));
}

/* Adds factor times the transforms of cell i's rate lines, scaled by 1/nxp and by each rate's
 * sign (exact: a negated rate's transform is the negated transform), to the rows of their
 * species in f (each row has one rate). The spectra overwrite the cell's own species
 * spectra, which its transform has consumed. */
static void cell_rates_back(gel2d *s, int i, double factor, double *f)
{
    fftw_execute_dft_r2c(s->r2c, PHYS(rate_lines(s), 0, i), s->spec + (size_t)i * nh(s));
    double scale = 1.0 / s->nxp;
    for (int q = 0; q < s->n_rate; q++) {
        const fftw_complex *R = s->spec + (size_t)(s->line_of[q] * s->ng + i) * nh(s);
        int idx = jg(s, i, s->rate_sp[q]);
        double sg = s->line_sign[q];
        for (int m = 0; m < s->nm; m++) {
            part(s, f, m, 0)[idx] += sg * (factor * (scale * creal(R[m])));
            if (s->np > 1)
                part(s, f, m, 1)[idx] += sg * (factor * (scale * cimag(R[m])));
        }
    }
}

/* The species' values at physical point x of gel cell i. */
static void point_values(const gel2d *s, int i, int x, double *v)
{
    for (int k = 0; k < s->ch->n; k++)
        v[k] = PHYS(s->phys, k, i)[x];
}

/* The rates at every physical point of cell i into its rate lines. */
static void cell_rates(gel2d *s, int i)
{
    double *R = rate_lines(s);
    for (int x = 0; x < distinct_points(s); x++) {
        double v[GEL_SPECIES_MAX], r[GEL_SPECIES_MAX];
        point_values(s, i, x, v);
        s->ch->react(s->ch, &s->cfg.model, v, r, NULL);
        for (int q = 0; q < s->n_rate; q++)
            if (s->line_sign[q] > 0)
                PHYS(R, s->line_of[q], i)[x] = r[s->rate_sp[q]];
    }
    for (int q = 0; q < s->n_rate; q++)
        if (s->line_sign[q] > 0)
            mirror_points(s, PHYS(R, s->line_of[q], i), 1, 1);
}

/* The declared entries of dR at every physical point of cell i into s->dR (line q ng + i),
 * for the Jacobian products of one Newton solve. */
static void cell_jacobian(gel2d *s, int i)
{
    int n = s->ch->n;
    for (int x = 0; x < distinct_points(s); x++) {
        double v[GEL_SPECIES_MAX], r[GEL_SPECIES_MAX];
        double *dR = s->col_dR + ((size_t)i * s->nxp + x) * n * n; /* the columns' block */
        point_values(s, i, x, v);
        s->ch->react(s->ch, &s->cfg.model, v, r, dR);
        for (int q = 0; q < s->n_dr; q++) /* the lines' rows only */
            if (s->line_sign[s->dr_row[q]] > 0)
                PHYS(s->dR, q, i)[x] = dR[s->rate_sp[s->dr_row[q]] * n + s->dr_col[q]];
    }
}

/* The products dR v of cell i into its rate lines, dR of the last reaction_jacobian(). */
static void cell_jv_products(gel2d *s, int i)
{
    double *R = rate_lines(s);
    unsigned seen = 0; /* rate lines written: the first entry of a line stores, no zeroing */
    for (int q = 0; q < s->n_dr; q++) {
        int line = s->line_of[s->dr_row[q]], first = !(seen & 1u << line);
        if (s->line_sign[s->dr_row[q]] < 0)
            continue; /* a negated rate: its line's */
        seen |= 1u << line;
        double *out = PHYS(R, line, i);
        const double *d = PHYS(s->dR, q, i), *dv = PHYS(s->phys, s->dr_col[q], i);
        for (int x = 0; x < distinct_points(s); x++)
            out[x] = (first ? 0.0 : out[x]) + d[x] * dv[x];
    }
    for (int l = 0; l < s->n_line; l++)
        if (seen & 1u << l)
            mirror_points(s, PHYS(R, l, i), 1, 1);
    for (int l = 0; l < s->n_line; l++)
        if (!(seen & 1u << l))
            memset(PHYS(R, l, i), 0, sizeof(double) * (size_t)s->nxp);
}

typedef enum { PASS_RATES, PASS_JACOBIAN, PASS_JV } reaction_pass;

/* One pass over the gel cells of y, in parallel (each cell's lines are its own): the rates
 * (f += them), dR at y, or the products (f += factor dR y). */
static void reaction_pass_run(gel2d *s, reaction_pass pass, const double *y, double factor,
                              double *f)
{
    if (s->n_rate == 0)
        return;
    double t0 = gel_clock();
#pragma omp parallel for schedule(static) num_threads(thread_tuner_threads(&s->tuner))
    for (int i = 0; i < s->ng; i++) {
        cell_to_physical(s, y, i);
        if (pass == PASS_JACOBIAN) {
            cell_jacobian(s, i);
            continue;
        }
        if (pass == PASS_RATES)
            cell_rates(s, i);
        else
            cell_jv_products(s, i);
        cell_rates_back(s, i, factor, f);
    }
    s->timing.reactions += gel_clock() - t0;
}

static void reactions(gel2d *s, const double *y, double *f)
{
    reaction_pass_run(s, PASS_RATES, y, 1.0, f);
}

static void reaction_jacobian(gel2d *s, const double *Y)
{
    reaction_pass_run(s, PASS_JACOBIAN, Y, 0.0, NULL);
}

/* f += factor (dR v) at each physical point. */
static void reaction_jv(gel2d *s, const double *v, double factor, double *f)
{
    reaction_pass_run(s, PASS_JV, v, factor, f);
}

/* ---- the semi-discrete system M y' = F(y) */

static void apply_lists(const gel2d *s, int n, const int *rows, const int *cols, const double *vals,
                        const double *x, double *out)
{
#pragma omp parallel for schedule(static) num_threads(thread_tuner_threads(&s->tuner))
    for (int m = 0; m < s->nm; m++) {
        const double *v = vals + (size_t)m * n;
        for (int im = 0; im < s->np; im++) {
            const double *xp = part(s, (double *)x, m, im);
            double *op = part(s, out, m, im);
            for (int q = 0; q < n; q++)
                op[rows[q]] += v[q] * xp[cols[q]];
        }
    }
}

/* L_k by rows in the preconditioner's row pattern (duplicates merged), for every mode. */
static void linear_rows(gel2d *s)
{
    int nnz = s->pat.nnz;
    for (int m = 0; m < s->nm; m++) {
        double *v = s->lrow + (size_t)m * nnz;
        const double *Lv = s->Lv + (size_t)m * s->nL;
        memset(v, 0, sizeof(double) * (size_t)nnz);
        for (int q = 0; q < s->nL; q++)
            v[s->nl_at[s->pat.slot[s->nM + q]]] += Lv[q];
    }
}

/* f = L_k y for every mode (compressed rows: every entry written once; the list product it
 * replaced scattered into a zeroed f). */
static void linear_product(const gel2d *s, const double *y, double *f)
{
    const int *Rp = s->nl_rp, *Ci = s->nl_ci;
#pragma omp parallel for schedule(static) num_threads(thread_tuner_threads(&s->tuner))
    for (int m = 0; m < s->nm; m++) {
        const double *v = s->lrow + (size_t)m * s->pat.nnz;
        for (int im = 0; im < s->np; im++) {
            const double *xp = part(s, (double *)y, m, im);
            double *op = part(s, f, m, im);
            for (int i = 0; i < s->nb; i++) {
                double a = 0;
                for (int p = Rp[i]; p < Rp[i + 1]; p++)
                    a += v[p] * xp[Ci[p]];
                op[i] = a;
            }
        }
    }
}

/* The film's laws are defined for every state: its callbacks cannot fail. */
static gel_status rhs(void *ctx, const double *y, double *f, gel_error *err)
{
    (void)err;
    gel2d *s = ctx;
    linear_product(s, y, f);
    reactions(s, y, f);
    gel2d_advection(s, y, f);
    return GEL_OK;
}

static gel_status mass(void *ctx, const double *x, double *Mx, gel_error *err)
{
    (void)err;
    const gel2d *s = ctx;
    memset(Mx, 0, sizeof(double) * (size_t)s->n);
    apply_lists(s, s->nM, s->Mr, s->Mc, s->Mv, x, Mx);
    return GEL_OK;
}

/* ---- the Newton matrix M - gdt J: GMRES preconditioned per mode */

static void newton_linear_values(gel2d *s, double gdt);

/* Values of M - gdt (L_k + R) for mode m into its solver, then its factorization: M - gdt L_k
 * gathered from its rows (newton_linear_values at this gdt, the same sums), then R. */
static gel_status factor_mode(gel2d *s, int m, double gdt, int *full, gel_error *err)
{
    const int *slot = s->pat.slot, *at = s->nl_at;
    double *Ax = s->prec[m].Ax;
    const double *v = s->nlv + (size_t)m * s->pat.nnz;
    for (int k = 0; k < s->pat.nnz; k++)
        Ax[k] = v[at[k]];
    for (int q = 0; q < s->nR && !s->transport_only; q++)
        Ax[slot[s->nM + s->nL + q]] -= gdt * s->Rv[q];
    return sp_solver_factor(&s->prec[m], full, err);
}

/* The modes are independent: OpenMP spreads them over the cores. */
static gel_status factor_modes(gel2d *s, double gdt, gel_stats *st, gel_error *err)
{
    double t0 = gel_clock();
    long fulls = 0;
    int failed = -1;
    gel_error e_m = { 0 };
    newton_linear_values(s, gdt);
#pragma omp parallel for schedule(dynamic) reduction(+ : fulls) num_threads(thread_tuner_threads(&s->tuner))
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
    s->fact_gdt = s->transport_only ? 0.0 : gdt; /* the split methods' factors have no R */
    st->factorizations += fulls;
    st->refactorizations += s->nm - fulls;
    s->timing.linear += gel_clock() - t0;
    if (failed >= 0) {
        if (err)
            *err = e_m;
        return e_m.code;
    }
    return GEL_OK;
}

/* J's reaction part is linear in the fields, so its x-average is its value at the x-mean
 * fields: the mode-0 coefficients. */
static gel_status setup(void *ctx, const double *y, int new_jac, double gdt, gel_stats *st,
                        gel_error *err)
{
    gel2d *s = ctx;
    if (new_jac) {
        int n = s->ch->n;
        double *mean = malloc(sizeof(double) * (size_t)(n * s->ng));
        if (!mean)
            return gel_fail(err, GEL_ENOMEM, NAN, "gel2d: out of memory");
        for (int i = 0; i < s->ng; i++)
            for (int f = 0; f < n; f++)
                mean[n * i + f] = y[jg(s, i, f)];
        sp_sink sk = { .vals = s->Rv };
        gel2d_emit_reactions(s, mean, &sk);
        free(mean);
        st->jac_evals++;
    }
    return factor_modes(s, gdt, st, err);
}

/* J x at the state of the last reaction_jacobian(), from the lists (for the checks); the
 * advection is linear in the species (the flow is frozen over a step). */
static void jacobian_apply(gel2d *s, const double *x, int advection, double *Jx)
{
    memset(Jx, 0, sizeof(double) * (size_t)s->n);
    apply_lists(s, s->nL, s->Lr, s->Lc, s->Lv, x, Jx);
    if (!s->transport_only)
        reaction_jv(s, x, 1.0, Jx);
    if (advection)
        gel2d_advection(s, x, Jx);
}

/* M - gdt L_k per mode in the preconditioner's pattern (duplicates merged), rebuilt when gdt
 * changes (once a step): the Newton product then needs one sparse product per Krylov
 * iteration instead of two list products and their scratch, which were a large share of a
 * film run. */
static void newton_linear_values(gel2d *s, double gdt)
{
    if (gdt == s->nl_gdt)
        return;
    const int *slot = s->pat.slot;
    int nnz = s->pat.nnz;
#pragma omp parallel for schedule(static) num_threads(thread_tuner_threads(&s->tuner))
    for (int m = 0; m < s->nm; m++) {
        double *v = s->nlv + (size_t)m * nnz;
        const double *Mv = s->Mv + (size_t)m * s->nM, *Lv = s->Lv + (size_t)m * s->nL;
        memset(v, 0, sizeof(double) * (size_t)nnz);
        for (int q = 0; q < s->nM; q++)
            v[s->nl_at[slot[q]]] += Mv[q];
        for (int q = 0; q < s->nL; q++)
            v[s->nl_at[slot[s->nM + q]]] -= gdt * Lv[q];
    }
    s->nl_gdt = gdt;
}

/* out = (M - nl_gdt L_k) x for the parts of mode m (compressed rows: each output is written
 * once, no zeroing and scattering; columns ascending, so the sums are those of the
 * column-wise product). */
void gel2d_linear_apply_mode(const gel2d *s, int m, const double *x, double *out)
{
    const int *Rp = s->nl_rp, *Ci = s->nl_ci;
    const double *v = s->nlv + (size_t)m * s->pat.nnz;
    const double *x0 = part(s, (double *)x, m, 0), *x1 = x0 + s->nb;
    double *o0 = part(s, out, m, 0), *o1 = o0 + s->nb;
    if (s->np == 1) {
        for (int i = 0; i < s->nb; i++) {
            double s0 = 0;
            for (int p = Rp[i]; p < Rp[i + 1]; p++)
                s0 += v[p] * x0[Ci[p]];
            o0[i] = s0;
        }
        return;
    }
    for (int i = 0; i < s->nb; i++) {
        double s0 = 0, s1 = 0;
        for (int p = Rp[i]; p < Rp[i + 1]; p++) {
            s0 += v[p] * x0[Ci[p]];
            s1 += v[p] * x1[Ci[p]];
        }
        o0[i] = s0;
        o1[i] = s1;
    }
}

/* (M - gdt J) x, J at the state of the last reaction_jacobian() without the advection: the
 * linear part per mode, then the reactions in physical space. The Newton matrix need not be
 * exact (the residual has the advection): the flow is slow (cell Peclet numbers < 0.1), and
 * leaving its six transforms per product out keeps the Newton and Krylov iteration counts
 * and h, for a good share of the run's time. */
static void newton_matrix_apply(void *ctx, const double *x, double *Ax)
{
    gel2d *s = ctx;
    newton_linear_values(s, s->gdt_solve);
#pragma omp parallel for schedule(static) num_threads(thread_tuner_threads(&s->tuner))
    for (int m = 0; m < s->nm; m++)
        gel2d_linear_apply_mode(s, m, x, Ax);
    if (!s->transport_only) /* IMEX, Strang: M - gdt L_k alone */
        reaction_jv(s, x, -s->gdt_solve, Ax);
}

/* z = base + B^-1 v (base NULL: 0) and its linear part of Az = (M - gdt J) z: each mode's
 * solve and its linear product in one pass (one parallel loop instead of two, the mode's data
 * still in cache). B: the per-mode factors of M - gdt (L_k + R), R the x-mean reaction. */
static int mode_solves(gel2d *s, const double *v, const double *base, double *z, double *Az)
{
    int failed = 0;
#pragma omp parallel for schedule(dynamic, 2) reduction(| : failed) num_threads(thread_tuner_threads(&s->tuner))
    for (int m = 0; m < s->nm; m++) {
        size_t at = part_index(s, m, 0) * s->nb, len = (size_t)s->np * s->nb;
        memcpy(z + at, v + at, sizeof(double) * len);
        failed |= sp_solver_solve_many(&s->prec[m], z + at, s->np, NULL) != GEL_OK;
        for (size_t q = 0; base && q < len; q++)
            z[at + q] += base[at + q];
        gel2d_linear_apply_mode(s, m, z, Az);
    }
    return failed;
}

/* z = P^-1 v and Az = (M - gdt J) z. The species rows hold no mechanics, so P first solves
 * the species by columns (gel2d_prec.c: the reactions where they are, the vertical
 * transport), then the per-mode factors take the lateral transport the columns missed and
 * the mechanics, which follow from the species. The split methods' transport (no R) is the
 * per-mode factors alone. */
static gel_status precondition_apply(void *ctx, const double *v, double *z, double *Az,
                                     gel_error *err)
{
    gel2d *s = ctx;
    double t0 = gel_clock();
    /* One unit: from the last preconditioner application of this solve to this one, a
     * whole Krylov iteration with its serial parts (timing the loops alone chose two threads
     * that lost 15 % on an idle machine). The first of a solve is not a unit: the time since
     * the last solve holds the Newton update, residual and factorizations, several times an
     * iteration, which made a threaded unit look lost at random. */
    if (s->tuner_mark > 0)
        thread_tuner_record(&s->tuner, t0 - s->tuner_mark, 1.0);
    newton_linear_values(s, s->gdt_solve);
    const double *base = NULL;
    if (!s->transport_only && s->n_rate > 0) {
        gel2d_columns_solve(s, v, s->col_z);
        gel2d_columns_lateral(s, v, s->col_z, s->col_r);
        v = s->col_r;
        base = s->col_z;
    }
    double t1 = gel_clock();
    int failed = mode_solves(s, v, base, z, Az);
    s->timing.linear += gel_clock() - t1;
    s->tuner_mark = t0;
    if (failed)
        return gel_fail(err, GEL_ESOLVE, NAN, "gel2d: a mode's preconditioner solve failed");
    if (!s->transport_only)
        reaction_jv(s, z, -s->gdt_solve, Az);
    return GEL_OK;
}

static int tuner_threads(void *ctx) { return thread_tuner_threads(&((gel2d *)ctx)->tuner); }

static gel_status setup(void *ctx, const double *y, int new_jac, double gdt, gel_stats *st,
                        gel_error *err);

/* dR at Y for the products and the columns, the columns' factors, and the modes' at this
 * gdt: the modes' mechanics follow the columns' species, so a mode factored at another gdt
 * (the integrator lets it lag by 30 %) would undo what the columns gain. Once a step: its
 * stages share gdt. */
static gel_status prepare_columns(gel2d *s, const double *Y, double gdt, gel_stats *st,
                                  gel_error *err)
{
    gel_status r = gdt != s->fact_gdt ? setup(s, Y, 1, gdt, st, err) : GEL_OK;
    if (r != GEL_OK)
        return r;
    reaction_jacobian(s, Y);
    return s->n_rate > 0 ? gel2d_columns_factor(s, gdt, err) : GEL_OK;
}

static gel_status solve(void *ctx, const double *Y, double gdt, double *b, gel_stats *st,
                        gel_error *err)
{
    gel2d *s = ctx;
    s->gdt_solve = gdt;
    if (!s->transport_only) {
        gel_status r = prepare_columns(s, Y, gdt, st, err);
        if (r != GEL_OK)
            return r;
    }
    s->tuner_mark = 0;
    gmres_operator op = { .ctx = s, .apply = newton_matrix_apply,
                          .precondition_apply = precondition_apply, .threads = tuner_threads };
    int iters = 0;
    gel_status r = gmres_solve(&s->gm, &op, b, GMRES_RTOL, GMRES_RESTART, &iters, err);
    st->solves += iters + 1;
    st->krylov_iters += iters;
    return r;
}

/* ---- the split into transport and reactions (solver.method = imex, strang) */

/* Transport: the linear operators (diffusion, mechanics) and advection; reactions: the
 * physical-space rates, which touch only species rows (where M is the identity). */
static gel_status rhs_part(void *ctx, ode_part part, const double *y, double *f, gel_error *err)
{
    (void)err;
    gel2d *s = ctx;
    memset(f, 0, sizeof(double) * (size_t)s->n);
    if (part == ODE_PART_REACTION) {
        reactions(s, y, f);
        return GEL_OK;
    }
    linear_product(s, y, f);
    gel2d_advection(s, y, f);
    return GEL_OK;
}

/* M - gdt J_transport: the same GMRES and per-mode factors without the reaction block. */
static gel_status setup_transport(void *ctx, const double *y, int new_jac, double gdt,
                                  gel_stats *st, gel_error *err)
{
    (void)y, (void)new_jac; /* transport is linear in the state */
    gel2d *s = ctx;
    s->transport_only = 1;
    gel_status r = factor_modes(s, gdt, st, err);
    s->transport_only = 0;
    return r;
}

static gel_status solve_transport(void *ctx, const double *Y, double gdt, double *b,
                                  gel_stats *st, gel_error *err)
{
    gel2d *s = ctx;
    s->transport_only = 1;
    gel_status r = solve(ctx, Y, gdt, b, st, err);
    s->transport_only = 0;
    return r;
}

static ode_problem split_problem(gel2d *s, ode_problem p)
{
    p.rhs_part = rhs_part;
    p.lin_transport = (ode_linsys){ .ctx = s, .setup = setup_transport, .solve = solve_transport };
    p.react_advance = gel2d_react_advance;
    return p;
}

/* ---- the error control's view of what the user reads: the local error of the height
 * h(x) = 1 + u_z(x, 1) at the nx points, at most a tenth of rtol relative to the mean height
 * (as in gel1d, where that share was measured). */

static const double H_TOL_SHARE = 0.1;

static double output_error(void *ctx, const double *e, const double *y1, const double *y2,
                           double rtol, double atol)
{
    const gel2d *s = ctx;
    int top = juz(s, s->ng);
    double worst = 0, h = 1.0 + fmax(fabs(y1[top]), fabs(y2[top])); /* mode 0: the mean */
    for (int x = 0; x < s->nx; x++) {
        double v = 0;
        for (int m = 0; m < s->nm; m++) {
            size_t q = (size_t)m * s->nx + x;
            double complex c = mode_coef(s, e, (size_t)s->nb, m, top);
            v += (m ? 2.0 : 1.0) * (creal(c) * s->trig_cos[q] - cimag(c) * s->trig_sin[q]);
        }
        worst = fmax(worst, fabs(v));
    }
    return worst / (atol + H_TOL_SHARE * rtol * h);
}

/* ---- set-up */

static gel_status check_config(const gel_config *cfg, gel_error *err)
{
    if (cfg->dimension != 2)
        return gel_fail(err, GEL_EINVAL, NAN, "gel2d: scene.geometry is %d, not the film (2)", cfg->dimension);
    if (cfg->grid.nx % 4 != 0)
        return gel_fail(err, GEL_EINVAL, NAN, "grid.nx = %d must be a multiple of 4 (3/2-rule padding)",
                        cfg->grid.nx);
    return GEL_OK;
}

/* m and l of the stress law: the film is linear Biot (material.h), its operators cached. */
static void elastic_moduli(double poisson, double *mu, double *lam)
{
    gel_elastic_moduli(poisson, mu, lam);
}

/* The preconditioner's pattern by rows for newton_linear_apply (nl_at: CSC -> CSR index). */
static gel_status build_row_pattern(gel2d *s, gel_error *err)
{
    const sp_pattern *pt = &s->pat;
    s->nl_rp = calloc((size_t)pt->n + 1, sizeof(int));
    s->nl_ci = malloc(sizeof(int) * (size_t)pt->nnz);
    s->nl_at = malloc(sizeof(int) * (size_t)pt->nnz);
    if (!s->nl_rp || !s->nl_ci || !s->nl_at)
        return gel_fail(err, GEL_ENOMEM, NAN, "gel2d: out of memory");
    for (int p = 0; p < pt->nnz; p++)
        s->nl_rp[pt->Ai[p] + 1]++;
    for (int i = 0; i < pt->n; i++)
        s->nl_rp[i + 1] += s->nl_rp[i];
    for (int j = 0; j < pt->n; j++) /* columns in order: each row's columns ascend */
        for (int p = pt->Ap[j]; p < pt->Ap[j + 1]; p++) {
            int at = s->nl_rp[pt->Ai[p]]++;
            s->nl_ci[at] = j;
            s->nl_at[p] = at;
        }
    for (int i = pt->n; i > 0; i--) /* the fill advanced each start to the next row's */
        s->nl_rp[i] = s->nl_rp[i - 1];
    s->nl_rp[0] = 0;
    return GEL_OK;
}

static gel_status build_solvers(gel2d *s, gel_error *err)
{
    s->prec = calloc((size_t)s->nm, sizeof(sp_solver));
    if (!s->prec)
        return gel_fail(err, GEL_ENOMEM, NAN, "gel2d: out of memory");
    s->nlv = malloc(sizeof(double) * (size_t)s->nm * (size_t)s->pat.nnz);
    if (!s->nlv)
        return gel_fail(err, GEL_ENOMEM, NAN, "gel2d: out of memory");
    gel_status rs = build_row_pattern(s, err);
    if (rs != GEL_OK)
        return rs;
    s->lrow = malloc(sizeof(double) * (size_t)s->nm * (size_t)s->pat.nnz);
    if (!s->lrow)
        return gel_fail(err, GEL_ENOMEM, NAN, "gel2d: out of memory");
    linear_rows(s);
    for (int m = 0; m < s->nm; m++) {
        gel_status st = sp_solver_init(&s->prec[m], &s->pat, err);
        if (st != GEL_OK)
            return st;
        s->prec[m].flat = 1;
    }
    return gmres_alloc(&s->gm, s->n, GMRES_RESTART, err);
}

/* The species' lines to physical space and the rates' back (none without reactions). */
static gel_status build_reaction_transforms(gel2d *s, gel_error *err)
{
    if (s->n_rate == 0)
        return GEL_OK;
    int lines = s->ch->n * s->ng, rates = s->n_line * s->ng, half = nh(s), n = s->nxp;
    s->spec = fftw_malloc(sizeof(fftw_complex) * (size_t)(lines > rates ? lines : rates) * (size_t)half);
    s->phys = fftw_malloc(sizeof(double) * (size_t)(lines + rates) * (size_t)n);
    s->dR = fftw_malloc(sizeof(double) * (size_t)(s->n_dr > 0 ? s->n_dr : 1) * s->ng * (size_t)n);
    if (!s->spec || !s->phys || !s->dR)
        return gel_fail(err, GEL_ENOMEM, NAN, "gel2d: out of memory");
    /* one cell's lines (cell_to_physical, cell_rates_back): the species, then the rates */
    s->c2r = fftw_plan_many_dft_c2r(1, &n, s->ch->n, s->spec, NULL, 1, s->ng * half, s->phys, NULL,
                                    1, s->ng * n, FFTW_ESTIMATE);
    s->r2c = fftw_plan_many_dft_r2c(1, &n, s->n_line, rate_lines(s), NULL, 1, s->ng * n, s->spec,
                                    NULL, 1, s->ng * half, FFTW_ESTIMATE);
    if (!s->c2r || !s->r2c)
        return gel_fail(err, GEL_ENOMEM, NAN, "gel2d: FFTW planning failed");
    return gel2d_columns_build(s, err);
}

/* The fields' synthesis, planned on scratch lines and executed on gel2d_fields' own (FFTW's
 * new-array execute: fftw_malloc gives both the same alignment), so that gel2d_fields stays
 * const and reentrant. A transform per line replaced sums over the modes at every point. */
static gel_status build_field_transform(gel2d *s, gel_error *err)
{
    int n = s->nx;
    fftw_complex *spec = fftw_malloc(sizeof(fftw_complex) * (size_t)(n / 2 + 1));
    double *line = fftw_malloc(sizeof(double) * (size_t)n);
    if (spec && line)
        s->fld_c2r = fftw_plan_dft_c2r_1d(n, spec, line, FFTW_ESTIMATE);
    fftw_free(spec);
    fftw_free(line);
    if (!s->fld_c2r)
        return gel_fail(err, GEL_ENOMEM, NAN, "gel2d: FFTW planning failed");
    return GEL_OK;
}

static gel_status build_transforms(gel2d *s, gel_error *err)
{
    int half = nh(s), n = s->nxp;
    gel_status st = build_reaction_transforms(s, err);
    if (st != GEL_OK)
        return st;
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
    return build_field_transform(s, err);
}

static void update_outputs(gel2d *s);
static void band_weights(gel2d *s);
static void outputs_changed(void *ctx) { update_outputs(ctx); }
static void restarted(void *ctx);
static void stepped(void *ctx, gel_status st);
static gel_status event(void *ctx, double *y, gel_error *err);
static size_t snap_head(const void *ctx);
static size_t snap_tail(const void *ctx);
static void snap_save(void *ctx, double *head, double *flow);
static void snap_load(void *ctx, const double *head, const double *flow);

static gel_status alloc_state(gel2d *s, gel_error *err)
{
    const gel_driver_parts parts = { .ctx = s, .outputs_changed = outputs_changed,
                                     .lazy_output = 1,
                                     .restarted = restarted, .event = event, .stepped = stepped,
                                     .snap_head = snap_head, .snap_tail = snap_tail,
                                     .snap_save = snap_save, .snap_load = snap_load };
    if (gel_driver_init(&s->drv, &parts, s->n, s->cfg.event.time, &s->stats, err) != GEL_OK)
        return GEL_ENOMEM;
    s->mask = malloc((size_t)s->n);
    s->trig_cos = malloc(sizeof(double) * (size_t)s->nm * (size_t)s->nx);
    s->trig_sin = malloc(sizeof(double) * (size_t)s->nm * (size_t)s->nx);
    s->probe_fun = malloc(sizeof(double) * 4 * PF_N * (size_t)s->np * (size_t)s->nm);
    s->probe_h = malloc(sizeof(double) * 2 * (size_t)s->nm);
    s->band_w = malloc(sizeof(double) * (size_t)s->nm);
    s->height_line = malloc(sizeof(double) * (size_t)s->nx);
    if (!s->mask || !s->trig_cos || !s->trig_sin || !s->probe_fun || !s->probe_h || !s->band_w ||
        !s->height_line)
        return gel_fail(err, GEL_ENOMEM, NAN, "gel2d: out of memory");
    band_weights(s);
    for (int m = 0; m < s->nm; m++)
        for (int x = 0; x < s->nx; x++) {
            double arg = 2.0 * 3.14159265358979323846 * (double)((long)m * x % s->nx) / s->nx;
            s->trig_cos[(size_t)m * s->nx + x] = cos(arg);
            s->trig_sin[(size_t)m * s->nx + x] = sin(arg);
        }
    /* p' is algebraic: the method estimates no local error for it */
    memset(s->mask, 1, (size_t)s->n);
    for (int p = 0; p < s->np * s->nm; p++)
        for (int i = 0; i < s->ng; i++)
            s->mask[(size_t)p * s->nb + jp(s, i)] = 0;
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
 * then their Fourier coefficients (a direct transform on the film's table of angles: this
 * runs once per event). */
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
            const double *cs = s->trig_cos + (size_t)m * s->nx;
            const double *sn = s->trig_sin + (size_t)m * s->nx;
            double re = 0, im = 0;
            for (int x = 0; x < s->nx; x++) {
                re += line[x] * cs[x];
                im -= line[x] * sn[x];
            }
            part(s, y, m, 0)[ja(s, j)] = re / s->nx;
            if (s->np > 1) /* the dip is centred: zero to rounding */
                part(s, y, m, 1)[ja(s, j)] = im / s->nx;
        }
    }
    free(line);
    return GEL_OK;
}

/* The contracted gel with stored copper: b = b0 = phi_star / 2, u_z = -s z (s = gamma b0)
 * and p = -K phi_p^2 / 2, which satisfies the momentum balance (the DAE starts consistent). */
static gel_status initial_state(const gel2d *s, double *y)
{
    double *y0 = part(s, y, 0, 0);
    memset(y, 0, sizeof(double) * (size_t)s->n);
    for (int i = 0; i < s->ng; i++) {
        y0[jg(s, i, s->role[GEL_SP_B])] = 0.5 * s->cfg.model.phi_star;
        y0[juz(s, i + 1)] = -gel_chem_stress(&s->co, 0.0, y0 + jg(s, i, 0)) * s->grid.face[i + 1];
    }
    return set_supernatant_acid(s, s->cfg.front.phi_i, y);
}

/* ---- outputs */

/* Mode m's weight in the average over the centre band x/Lambda = 0.5 +- BAND_HALF_WIDTH,
 * made once: a sine each per mode and value cost a fifth of an output row. */
static void band_weights(gel2d *s)
{
    double w = BAND_HALF_WIDTH * s->cfg.model.Lambda;
    for (int m = 0; m < s->nm; m++) {
        double k = kx(s, m), sinc = m ? sin(k * w) / (k * w) : 1.0;
        s->band_w[m] = (m ? 2.0 : 1.0) * sinc * ((m % 2) ? -1.0 : 1.0);
    }
}

static void update_outputs(gel2d *s) { gel2d_probe_outputs(s, s->drv.t_out, &s->out); }

void gel2d_outputs_get(const gel2d *s, gel_outputs *o) { *o = s->out; }

void gel2d_set_step_hook(gel2d *s, gel_step_hook hook, void *ctx)
{
    s->drv.hook = hook;
    s->drv.hook_ctx = ctx;
}
double gel2d_time(const gel2d *s) { return s->drv.t_out; }
const gel_stats *gel2d_stats(const gel2d *s) { return &s->stats; }
const gel_config *gel2d_config(const gel2d *s) { return &s->cfg; }
gel_driver *gel2d_driver(gel2d *s) { return &s->drv; }
const gel_grid1d *gel2d_grid(const gel2d *s) { return &s->grid; }
const gel2d_timing *gel2d_timing_get(const gel2d *s) { return &s->timing; }

/* ---- time stepping */

/* The probe's functionals belong to the integrator's last step. */
static void restarted(void *ctx) { ((gel2d *)ctx)->probe_fresh = 0; }

static void restart(gel2d *s, const double *y, double t) { gel_driver_restart(&s->drv, y, t); }

void gel2d_set_stop_flag(gel2d *s, const volatile sig_atomic_t *flag) { s->drv.stop = flag; }

/* After a step: the probe's functionals are stale; an accepted step's flow is the next
 * step's advection. */
static void stepped(void *ctx, gel_status st)
{
    gel2d *s = ctx;
    s->probe_fresh = 0;
    if (st == GEL_OK)
        gel2d_update_flow(s);
}

static gel_status event(void *ctx, double *y, gel_error *err)
{
    gel2d *s = ctx;
    if (set_supernatant_acid(s, s->cfg.event.phi_i, y) != GEL_OK)
        return gel_fail(err, GEL_ENOMEM, s->cfg.event.time, "gel2d: out of memory");
    return GEL_OK;
}

gel_status gel2d_advance(gel2d *s, double t_out, gel_error *err)
{
    return gel_driver_advance(&s->drv, t_out, err);
}

/* ---- life cycle */


/* A line per rate of its own; a rate that negates another shares that one's line. */
static void assign_rate_lines(gel2d *s)
{
    const gel_chemistry *ch = s->ch;
    for (int q = 0; q < s->n_rate; q++)
        if (!ch->sp[s->rate_sp[q]].rate_negates) {
            s->line_sign[q] = 1;
            s->line_of[q] = s->n_line++;
        }
    for (int q = 0; q < s->n_rate; q++) {
        const char *own = ch->sp[s->rate_sp[q]].rate_negates;
        for (int p = 0; own && p < s->n_rate; p++)
            if (s->rate_sp[p] == gel_chemistry_find(ch, own)) {
                s->line_sign[q] = -1;
                s->line_of[q] = s->line_of[p];
            }
    }
}

/* The unknowns' layout and the reactions' pattern, from the chemistry. */
static void layout(gel2d *s)
{
    const gel_chemistry *ch = s->ch;
    s->ng = s->grid.n_gel;
    /* the reduced film has no U: its columns do not move sideways */
    int lateral = s->cfg.model.lateral_mechanics != 0;
    s->nf = ch->n + N_MECH - !lateral;
    s->vp = ch->n + MECH_P;
    s->vux = lateral ? ch->n + MECH_UX : -1;
    s->vuz = ch->n + MECH_UZ - !lateral;
    s->nb = s->nf * s->ng + ch->n_mobile * s->grid.n_sup;
    for (int r = 0; r < ch->n; r++) {
        if (!ch->sp[r].depends)
            continue; /* no reaction rate */
        for (int c = 0; c < ch->n; c++)
            if (ch->sp[r].depends & GEL_SP_BIT(c)) {
                s->dr_row[s->n_dr] = s->n_rate;
                s->dr_col[s->n_dr++] = c;
            }
        s->rate_sp[s->n_rate++] = r;
    }
    assign_rate_lines(s);
}

static gel_status build(gel2d *s, gel_error *err)
{
    gel_status st = gel_grid1d_build(&s->cfg.grid, s->cfg.model.alpha, &s->grid, err);
    if (st != GEL_OK)
        return st;
    layout(s);
    s->nx = s->cfg.grid.nx;
    s->nm = s->nx / 2;
    s->nxp = 3 * s->nx / 2;
    s->np = s->cfg.solver.mirror ? 1 : 2;
    s->n = s->np * s->nm * s->nb;
    elastic_moduli(s->cfg.model.poisson, &s->mu, &s->lam);
    if ((st = gel_column_alloc(&s->col, &s->grid, s->ch->n_mobile, err)) != GEL_OK)
        return st;
    gel_chemistry_resolve(s->ch, &s->cfg, &s->co);
    gel_column_build(&s->col, &s->grid, &s->co);
    if ((st = gel2d_build_operators(s, err)) == GEL_OK && (st = build_solvers(s, err)) == GEL_OK &&
        (st = build_transforms(s, err)) == GEL_OK && (st = gel2d_split_build(s, err)) == GEL_OK)
        st = alloc_state(s, err);
    if (st != GEL_OK)
        return st;
    ode_problem p = { .n = s->n, .ctx = s, .rhs = rhs, .mass = mass, .norm_mask = s->mask,
                      .norm_blocks = s->np * s->nm, .output_error = output_error,
                      .lin = { .ctx = s, .setup = setup, .solve = solve },
                      .check = gel2d_check_state, .threads = tuner_threads };
    ode_opts o = ode_opts_from(&s->cfg.solver);
    if (ode_method_needs_split(o.method))
        p = split_problem(s, p);
    return ode_create(&p, &o, &s->stats, &s->drv.integ, err);
}

gel_status gel2d_create(const gel_config *cfg, gel2d **out, gel_error *err)
{
    return gel2d_create_chem(cfg, gel_chemistry_default(), out, err);
}

gel_status gel2d_create_chem(const gel_config *cfg, const gel_chemistry *ch, gel2d **out,
                             gel_error *err)
{
    *out = NULL;
    int role[GEL_SP_DEFAULT_COUNT];
    gel_status st = check_config(cfg, err);
    if (st == GEL_OK)
        st = gel_chemistry_check(ch, err);
    if (st == GEL_OK)
        st = gel_chemistry_roles(ch, role, err);
    if (st != GEL_OK)
        return st;
    gel2d *s = calloc(1, sizeof *s);
    if (!s)
        return gel_fail(err, GEL_ENOMEM, NAN, "gel2d: out of memory");
    s->cfg = *cfg;
    gel_model_resolve(&s->cfg, NULL, 0, NULL); /* a caller that did not choose: every output */
    s->ch = ch;
    memcpy(s->role, role, sizeof role);
    thread_tuner_init(&s->tuner, 0);
    st = build(s, err);
    if (st == GEL_OK && initial_state(s, s->drv.y_out) != GEL_OK)
        st = gel_fail(err, GEL_ENOMEM, NAN, "gel2d: out of memory");
    if (st != GEL_OK) {
        gel2d_free(&s);
        return st;
    }
    restart(s, s->drv.y_out, 0.0);
    *out = s;
    return GEL_OK;
}

void gel2d_free(gel2d **ps)
{
    gel2d *s = *ps;
    if (!s)
        return;
    ode_free(&s->drv.integ);
    for (int m = 0; s->prec && m < s->nm; m++)
        sp_solver_free(&s->prec[m]);
    free(s->prec);
    free(s->nlv);
    free(s->lrow);
    sp_pattern_free(&s->pat);
    gmres_free(&s->gm);
    if (s->c2r)
        fftw_destroy_plan(s->c2r);
    if (s->r2c)
        fftw_destroy_plan(s->r2c);
    fftw_free(s->spec);
    fftw_free(s->phys);
    fftw_free(s->dR);
    if (s->adv_c2r)
        fftw_destroy_plan(s->adv_c2r);
    if (s->adv_r2c)
        fftw_destroy_plan(s->adv_r2c);
    if (s->fld_c2r)
        fftw_destroy_plan(s->fld_c2r);
    fftw_free(s->adv_spec);
    fftw_free(s->adv_vx);
    fftw_free(s->adv_vz);
    fftw_free(s->adv_c);
    fftw_free(s->adv_flux);
    gel2d_split_free(s);
    gel2d_columns_free(s);
    free(s->Lr), free(s->Lc), free(s->Lv), free(s->Mr), free(s->Mc), free(s->Mv), free(s->Rv);
    gel_driver_free(&s->drv);
    free(s->nl_rp);
    free(s->nl_ci);
    free(s->nl_at);
    free(s->mask);
    free(s->trig_cos);
    free(s->band_w);
    free(s->height_line);
    free(s->trig_sin);
    free(s->probe_fun);
    free(s->probe_h);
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
    gel_config want = *cfg;
    gel_model_keep(&want, &s->cfg);
    if (!gel_config_restart_equal(&s->cfg, &want, &key))
        return gel_fail(err, GEL_EINVAL, s->drv.t_out, "%s changes the initial state or grid: restart needed", key);
    s->cfg = want;
    elastic_moduli(s->cfg.model.poisson, &s->mu, &s->lam);
    gel_chemistry_resolve(s->ch, &s->cfg, &s->co);
    gel_column_build(&s->col, &s->grid, &s->co);
    gel2d_refill_operators(s);
    linear_rows(s);
    if (s->n_rate > 0)
        gel2d_columns_refill(s);
    s->nl_gdt = 0;
    s->fact_gdt = 0;
    ode_opts o = ode_opts_from(&cfg->solver);
    ode_set_opts(s->drv.integ, &o);
    restart(s, gel2d_output_state(s), s->drv.t_out);
    return GEL_OK;
}

/* ---- checkpoints: [t_out, event pending, counters, integrator] */

/* The driver's checkpoint with adv_on in its head and, after the integrator, the frozen flow
 * of the advection (update_flow), which the next step uses and which the state does not give
 * back exactly (after an event restart it is still the flow of the step before). */
static size_t flow_size(const gel2d *s) { return (size_t)s->grid.n * (size_t)s->nxp; }
static size_t snap_head(const void *ctx) { (void)ctx; return 1; }
static size_t snap_tail(const void *ctx) { return 2 * flow_size(ctx); }

static void snap_save(void *ctx, double *head, double *flow)
{
    gel2d *s = ctx;
    size_t nf = flow_size(s);
    head[0] = s->adv_on;
    memset(flow, 0, sizeof(double) * 2 * nf);  /* no flow yet before the first step */
    if (s->adv_on) {
        memcpy(flow, s->adv_vx, sizeof(double) * nf);
        memcpy(flow + nf, s->adv_vz, sizeof(double) * nf);
    }
}

static void snap_load(void *ctx, const double *head, const double *flow)
{
    gel2d *s = ctx;
    size_t nf = flow_size(s);
    s->adv_on = head[0] != 0;
    s->probe_fresh = 0;
    memcpy(s->adv_vx, flow, sizeof(double) * nf);
    memcpy(s->adv_vz, flow + nf, sizeof(double) * nf);
}

size_t gel2d_snapshot_size(const gel2d *s) { return gel_driver_snapshot_size(&s->drv); }
void gel2d_snapshot_save(gel2d *s, double *buf) { gel_driver_snapshot_save(&s->drv, buf); }
void gel2d_snapshot_load(gel2d *s, const double *buf) { gel_driver_snapshot_load(&s->drv, buf); }

/* ---- diagnostics */

int gel2d_block_size(const gel2d *s) { return s->nb; }
double gel2d_wavenumber(const gel2d *s, int m) { return kx(s, m); }

int gel2d_block_index(const gel2d *s, gel2d_var v, int i)
{
    if (v < GEL2D_P)
        return jsp(s, i, s->role[v]);
    if (v == GEL2D_P)
        return jp(s, i);
    if (v == GEL2D_UX)
        return s->vux < 0 ? -1 : jg(s, i, s->vux);
    return jg(s, i, s->vuz);
}

/* The kind of unknown idx of a mode part: its offset in a gel cell, or the species. */
static int unknown_kind(const gel2d *s, int idx)
{
    int gel = s->nf * s->ng;
    return idx < gel ? idx % s->nf : (idx - gel) % s->ch->n_mobile;
}

/* A fixed perturbation: a percent of the state, with signs and sizes mixed by a hash. */
static void check_direction(const gel2d *s, const double *y, double *v)
{
    for (int i = 0; i < s->n; i++) {
        unsigned h = (unsigned)i * 2654435761u;
        v[i] = 0.01 * (fabs(y[i]) + 1e-6) * ((double)(h >> 16) / 32768.0 - 1.0);
    }
}

/* Worst |a - b| relative to the largest |a| of its kind of unknown. */
static double kind_mismatch(const gel2d *s, const double *a, const double *b)
{
    double scale[GEL_SPECIES_MAX + N_MECH] = { 0 }, worst = 0;
    for (int i = 0; i < s->n; i++) {
        int q = unknown_kind(s, i % s->nb);
        scale[q] = fmax(scale[q], fabs(a[i]));
    }
    for (int i = 0; i < s->n; i++) {
        double sc = scale[unknown_kind(s, i % s->nb)];
        worst = fmax(worst, fabs(a[i] - b[i]) / (sc > 0 ? sc : 1.0));
    }
    return worst;
}

/* The reactions are quadratic and the rest is linear, so centred differences are exact
 * up to rounding for any step: the step is the whole of v. */
/* The Newton product (M - gdt J) v against M v - gdt (J v) from the lists. */
static double newton_product_mismatch(gel2d *s, const double *v)
{
    size_t n = (size_t)s->n;
    double *a = malloc(sizeof(double) * n), *b = malloc(sizeof(double) * n);
    double *Jv = malloc(sizeof(double) * n), worst = -1;
    if (a && b && Jv) {
        s->gdt_solve = 0.01;
        newton_matrix_apply(s, v, a);
        jacobian_apply(s, v, 0, Jv);
        mass(s, v, b, NULL);
        for (size_t i = 0; i < n; i++)
            b[i] -= s->gdt_solve * Jv[i];
        worst = kind_mismatch(s, a, b);
    }
    free(a), free(b), free(Jv);
    return worst;
}

double gel2d_jacobian_check(gel2d *s)
{
    size_t n = (size_t)s->n;
    double *y = malloc(sizeof(double) * n), *v = malloc(sizeof(double) * n);
    double *Jv = malloc(sizeof(double) * n), *fp = malloc(sizeof(double) * n);
    double *fm = malloc(sizeof(double) * n), worst = -1;
    if (y && v && Jv && fp && fm) {
        const double *y0 = gel2d_output_state(s);
        check_direction(s, y0, v);
        reaction_jacobian(s, y0);
        jacobian_apply(s, v, 1, Jv);
        for (size_t i = 0; i < n; i++)
            y[i] = y0[i] + v[i];
        rhs(s, y, fp, NULL);
        for (size_t i = 0; i < n; i++)
            y[i] = y0[i] - v[i];
        rhs(s, y, fm, NULL);
        for (size_t i = 0; i < n; i++)
            fp[i] = 0.5 * (fp[i] - fm[i]);
        double newton = newton_product_mismatch(s, v);
        worst = newton < 0 ? -1 : fmax(kind_mismatch(s, Jv, fp), newton);
    }
    free(y), free(v), free(Jv), free(fp), free(fm);
    return worst;
}

/* Centred differences of the reaction function at v[n]: D[r * n + c] = dR_r / dv_c. */
static void reaction_differences(const gel2d *s, const double *v, double *D)
{
    int n = s->ch->n;
    double w[GEL_SPECIES_MAX], Rp[GEL_SPECIES_MAX], Rm[GEL_SPECIES_MAX];
    memcpy(w, v, sizeof(double) * (size_t)n);
    for (int c = 0; c < n; c++) {
        double h = 0.01 * fmax(fabs(v[c]), 1e-4);
        w[c] = v[c] + h;
        s->ch->react(s->ch, &s->cfg.model, w, Rp, NULL);
        w[c] = v[c] - h;
        s->ch->react(s->ch, &s->cfg.model, w, Rm, NULL);
        w[c] = v[c];
        for (int r = 0; r < n; r++)
            D[r * n + c] = (Rp[r] - Rm[r]) / (2 * h);
    }
}

/* The preconditioner's block as setup() builds it, at the output state's mean fields,
 * against differences of the reaction function there. */
double gel2d_prec_reaction_check(const gel2d *s)
{
    int n = s->ch->n, nn = n * n, k = s->n_dr * s->ng;
    double *mean = malloc(sizeof(double) * (size_t)(n * s->ng)), *vals = malloc(sizeof(double) * (size_t)k);
    int *rows = malloc(sizeof(int) * (size_t)k), *cols = malloc(sizeof(int) * (size_t)k);
    double *E = calloc((size_t)(nn * s->ng), sizeof(double)), *D = malloc(sizeof(double) * (size_t)nn);
    double worst = -1, dmax = 0;
    if (mean && vals && rows && cols && E && D) {
        for (int i = 0; i < s->ng; i++)
            for (int f = 0; f < n; f++)
                mean[n * i + f] = gel2d_output_state(s)[jg(s, i, f)];
        sp_sink pat = { .rows = rows, .cols = cols }, val = { .vals = vals };
        gel2d_emit_reactions(s, NULL, &pat);
        gel2d_emit_reactions(s, mean, &val);
        for (int q = 0; q < k; q++) {
            int i = rows[q] / s->nf; /* the cell: rows and columns in the same one */
            E[nn * i + (rows[q] - jg(s, i, 0)) * n + cols[q] - jg(s, i, 0)] += vals[q];
        }
        worst = 0;
        for (int i = 0; i < s->ng; i++) {
            reaction_differences(s, mean + n * i, D);
            for (int q = 0; q < nn; q++) {
                worst = fmax(worst, fabs(E[nn * i + q] - D[q]));
                dmax = fmax(dmax, fabs(D[q]));
            }
        }
        worst /= dmax > 0 ? dmax : 1.0;
    }
    free(mean), free(vals), free(rows), free(cols), free(E), free(D);
    return worst;
}

void gel2d_apply_linear(const gel2d *s, int m, const double *x, double *Lx)
{
    const double *v = s->Lv + (size_t)m * s->nL;
    memset(Lx, 0, sizeof(double) * (size_t)s->nb);
    for (int q = 0; q < s->nL; q++)
        Lx[s->Lr[q]] += v[q] * x[s->Lc[q]];
}
