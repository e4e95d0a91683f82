/* The uniaxial column (model.md "1D").
 *
 * The species, their diffusivities, stress moduli and reactions come from the chemistry
 * (species.h); below, c, a, b, beta name the default one's.
 *
 * Discretization. The column is cut into finite volumes: gel cells on 0 < z < 1 and
 * supernatant cells up to the lid. The mobile species (c, a) are cell averages on the whole
 * column (one field, piecewise diffusivity); the bound ones (b, beta) live in gel cells. Fluxes between cells use the
 * harmonic transmissibility 1/(dL/xiL + dR/xiR), exact for piecewise-linear profiles, which
 * gives continuity of value and flux at z = 1 with different diffusivities on each side.
 * Sums of volume times value therefore change only through reactions that cancel pairwise:
 * copper and acid are conserved to round-off.
 *
 * The displacement u lives on the gel's cell faces ("nodes", u(0) = 0). Its equation is a
 * conservation law, du/dt = dS/dz with S = du/dz + gamma b + chi beta - nu c = p + K phi_p^2/2
 * (from sigma_zz = 0 and q = 0), integrated over dual cells between cell centres; S is
 * evaluated at cell centres, where the cell averages b, beta, c sit, so it is second order.
 * That is linear Biot; another material (material.h) replaces du/dz by its stress
 * sigma_e(du/dz) and multiplies dS/dz by its permeability, averaged from the cells to the
 * nodes.
 * The top dual cell is half a cell with the flux S(1) = -nu c(1) from the traction-free top,
 * p(1) = -nu c(1) - K phi_p^2/2. h = 1 + u at the top node, with no extrapolation.
 *
 * 1D has q = 0 and V = 0, so there is no advection and no supernatant flow (model.md).
 *
 * model.mechanics = finite swaps in the finite-strain column (gel1d_finite.c) behind the same
 * callbacks: the same grid and layout, read as amounts on a Lagrangian grid. */
#include "gel1d.h"
#include "gel1d_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "column.h"
#include "explicit_limits.h"
#include "driver.h"
#include "ode.h"
#include "linsys_klu.h"
#include "material.h"
#include "react_point.h"
#include "sparse.h"

/* ---- right-hand side */

/* The fluxes through faces j0 <= j < j1 of a species whose values in neighbouring cells
 * are stride apart, l its index left of face j0, rate its face rates (gel1d's rate); returns
 * its index right of the last face. */
static int diffuse_faces(const double *rate, int j0, int j1, int l, int stride,
                         const double *y, double *f)
{
    for (int j = j0; j < j1; j++) {
        int r = l + stride;
        double d = y[r] - y[l];
        f[l] += rate[2 * j] * d;
        f[r] -= rate[2 * j + 1] * d;
        l = r;
    }
    return l;
}

/* Transport: every mobile species diffuses through the whole column. Up to the interface
 * face, neighbouring values are a gel cell's unknowns apart, above it a supernatant cell's. */
static void rhs_diffusion(const gel1d *s, const double *y, double *f)
{
    int n_faces = s->grid.n - 1, gel_faces = s->ng < n_faces ? s->ng : n_faces;
    for (int k = 0; k < s->ch->n_mobile; k++) { /* species-outer: one cell offset per face */
        const double *rate = s->rate + 2 * (size_t)k * (size_t)n_faces;
        int l = diffuse_faces(rate, 0, gel_faces, isp(s, 0, k), s->nf, y, f);
        diffuse_faces(rate, gel_faces, n_faces, l, s->ch->n_mobile, y, f);
    }
}

/* The species of a gel cell are contiguous, in the chemistry's order: react() reads them in place. */
static void rhs_reactions(const gel1d *s, const double *y, double *f)
{
    double R[GEL_SPECIES_MAX];
    for (int i = 0; i < s->ng; i++) {
        s->ch->react(s->ch, &s->cfg.model, y + isp(s, i, 0), R, NULL);
        for (int k = 0; k < s->ch->n; k++)
            f[isp(s, i, k)] += R[k];
    }
}

static double cell_strain(const gel1d *s, const double *y, int i)
{
    double u_top = y[iu(s, i + 1)], u_bot = i > 0 ? y[iu(s, i)] : 0.0;
    return (u_top - u_bot) / s->grid.width[i];
}

/* The laws at strain e with species v (NULL: none); a linear material's k is its constant. */
static gel_status law_of(const gel1d *s, double e, const double *v, cell_law *c, gel_error *err)
{
    const gel_material *mat = s->mat;
    gel_status st = mat->stress(mat, &s->el, e, &c->sig, &c->dsig, err);
    c->k = s->k_lin, c->dk = 0.0;
    if (st == GEL_OK && !mat->linear)
        st = mat->permeability(mat, &s->el, e, &c->k, &c->dk, err);
    c->S = v ? gel_chem_stress(&s->co, c->sig, v) : c->sig;
    return st;
}

/* Cell i's laws in state y (NULL: unstrained and empty, for the pattern and the cache). */
static gel_status cell_law_at(const gel1d *s, const double *y, int i, cell_law *c,
                              gel_error *err)
{
    return y ? law_of(s, cell_strain(s, y, i), y + isp(s, i, 0), c, err)
             : law_of(s, 0.0, NULL, c, err);
}

/* S of cell i for a linear material, sigma_e = e (no call per cell: the column's
 * right-hand side runs once per Newton iteration). */
static double linear_S(const gel1d *s, const double *y, int i)
{
    return gel_chem_stress(&s->co, cell_strain(s, y, i), y + isp(s, i, 0));
}

/* Value at z = 1 of mobile species k. */
static double interface_value(const gel1d *s, const double *y, int k)
{
    return s->col.wL[k] * y[isp(s, s->ng - 1, k)] + s->col.wR[k] * y[isp(s, s->ng, k)];
}

static double top_jump(const gel1d *s) { return gel1d_top_jump(s); }

/* S(1) = p'(1): the traction-free top with the osmotic jump of the mobile species that
 * stress the gel (p'(1) = -nu c(1) for the default chemistry). */
static double flux_S_top(const gel1d *s, const double *y)
{
    double S = 0;
    for (int q = 0; q < s->co.n_stress; q++)
        if (s->co.stress_sp[q] < s->ch->n_mobile)
            S += s->co.stress_coef[q] * interface_value(s, y, s->co.stress_sp[q]);
    return top_jump(s) * S;
}

/* du/dt = k dS/dz at node j (between cells j - 1 and j), k the mean of theirs; the top
 * node's dual cell lies in the top cell, whose k it takes. */
static gel_status rhs_displacement_laws(const gel1d *s, const double *y, double *f,
                                        gel_error *err)
{
    cell_law lo, hi;
    gel_status st = cell_law_at(s, y, 0, &lo, err);
    for (int j = 1; j <= s->ng && st == GEL_OK; j++) {
        double W = s->col.W[j - 1], k = lo.k;
        if (j < s->ng) {
            st = cell_law_at(s, y, j, &hi, err);
            k = 0.5 * (lo.k + hi.k);
        } else {
            hi.S = flux_S_top(s, y);
        }
        f[iu(s, j)] += k * (hi.S / W - lo.S / W);
        lo = hi;
    }
    return st;
}

/* The same for a linear material, whose laws are defined everywhere. */
static gel_status rhs_displacement(const gel1d *s, const double *y, double *f, gel_error *err)
{
    if (!s->mat->linear)
        return rhs_displacement_laws(s, y, f, err);
    double lo = linear_S(s, y, 0);
    for (int j = 1; j <= s->ng; j++) {
        double W = s->col.W[j - 1], hi = j < s->ng ? linear_S(s, y, j) : flux_S_top(s, y);
        f[iu(s, j)] += s->k_lin * (hi / W - lo / W);
        lo = hi;
    }
    return GEL_OK;
}

static gel_status rhs(void *ctx, const double *y, double *f, gel_error *err)
{
    const gel1d *s = ctx;
    if (s->finite)
        return gel1d_fin_rhs(s, y, f, 1, 1, err);
    memset(f, 0, sizeof(double) * (size_t)s->n);
    rhs_diffusion(s, y, f);
    rhs_reactions(s, y, f);
    return rhs_displacement(s, y, f, err);
}

/* ---- Jacobian, same term order as the right-hand side */

static void jac_diffusion(const gel1d *s, sp_sink *sk)
{
    const double *w = s->grid.width;
    for (int j = 0; j + 1 < s->grid.n; j++)
        for (int k = 0; k < s->ch->n_mobile; k++) {
            int l = isp(s, j, k), r = isp(s, j + 1, k);
            sp_emit_exchange(sk, l, r, s->col.T[k][j], w[j], w[j + 1]);
        }
}

/* dR of each gel cell on the pattern the chemistry declares (depends); y NULL: the pattern. */
static void jac_reactions(const gel1d *s, const double *y, sp_sink *sk)
{
    int n = s->ch->n;
    double R[GEL_SPECIES_MAX], dR[GEL_SPECIES_MAX * GEL_SPECIES_MAX] = { 0 };
    for (int i = 0; i < s->ng; i++) {
        if (y)
            s->ch->react(s->ch, &s->cfg.model, y + isp(s, i, 0), R, dR);
        for (int r = 0; r < n; r++)
            for (int c = 0; c < n; c++)
                if (s->ch->sp[r].depends & GEL_SP_BIT(c))
                    sp_emit(sk, isp(s, i, r), isp(s, i, c), dR[r * n + c]);
    }
}

/* Derivatives of S_i (through the stress law's dsig), sent to the rows of the nodes whose
 * dual cells it bounds. */
static void jac_flux_S(const gel1d *s, int i, int row, double scale, sp_sink *sk)
{
    double inv = s->law[i].dsig / s->grid.width[i];
    sp_emit(sk, row, iu(s, i + 1), scale * inv);
    if (i > 0)
        sp_emit(sk, row, iu(s, i), -scale * inv);
    for (int q = 0; q < s->co.n_stress; q++)
        sp_emit(sk, row, isp(s, i, s->co.stress_sp[q]), scale * s->co.stress_coef[q]);
}

/* The node mobility of rhs_displacement. */
static double node_k(const gel1d *s, int j)
{
    return j < s->ng ? 0.5 * (s->law[j - 1].k + s->law[j].k) : s->law[j - 1].k;
}

/* d(node j's mobility)/d(strain of cell i) times dS, sent to the u's of cell i's strain. */
static void jac_mobility_cell(const gel1d *s, int j, int i, double c, sp_sink *sk)
{
    double inv = c / s->grid.width[i];
    sp_emit(sk, iu(s, j), iu(s, i + 1), inv);
    if (i > 0)
        sp_emit(sk, iu(s, j), iu(s, i), -inv);
}

/* A material that is not linear: its mobilities depend on the strains. */
static void jac_mobility(const gel1d *s, const double *y, sp_sink *sk)
{
    for (int j = 1; j <= s->ng; j++) {
        double W = s->col.W[j - 1], S_hi = j < s->ng ? s->law[j].S : y ? flux_S_top(s, y) : 0.0;
        double dS = S_hi / W - s->law[j - 1].S / W, half = j < s->ng ? 0.5 : 1.0;
        jac_mobility_cell(s, j, j - 1, half * s->law[j - 1].dk * dS, sk);
        if (j < s->ng)
            jac_mobility_cell(s, j, j, half * s->law[j].dk * dS, sk);
    }
}

/* The mechanics rows at the laws in s->law (eval_laws). */
static void jac_displacement(const gel1d *s, const double *y, sp_sink *sk)
{
    for (int i = 0; i < s->ng; i++) {
        jac_flux_S(s, i, iu(s, i + 1), -node_k(s, i + 1) / s->col.W[i], sk);
        if (i > 0)
            jac_flux_S(s, i, iu(s, i), node_k(s, i) / s->col.W[i - 1], sk);
    }
    double k_top = node_k(s, s->ng);
    for (int q = 0; q < s->co.n_stress; q++) {
        int sp = s->co.stress_sp[q];
        if (sp >= s->ch->n_mobile)
            continue;
        double k = k_top * top_jump(s) * s->co.stress_coef[q] / s->col.W[s->ng - 1];
        sp_emit(sk, iu(s, s->ng), isp(s, s->ng - 1, sp), k * s->col.wL[sp]);
        sp_emit(sk, iu(s, s->ng), isp(s, s->ng, sp), k * s->col.wR[sp]);
    }
    if (!s->mat->linear)
        jac_mobility(s, y, sk);
}

/* Every gel cell's laws at y (NULL: unstrained) into s->law. */
static gel_status eval_laws(const gel1d *s, const double *y, gel_error *err)
{
    gel_status st = GEL_OK;
    for (int i = 0; i < s->ng && st == GEL_OK; i++)
        st = cell_law_at(s, y, i, &s->law[i], err);
    return st;
}

/* The Jacobian's contributions at y (NULL: the pattern, or the cache of the linear terms);
 * k_first (if not NULL) gets the indices of the first reaction and mechanics entries. */
static void assemble(const gel1d *s, const double *y, sp_sink *sk, int k_first[2])
{
    jac_diffusion(s, sk);
    if (k_first)
        k_first[0] = sk->k;
    jac_reactions(s, y, sk);
    if (k_first)
        k_first[1] = sk->k;
    jac_displacement(s, y, sk);
}

/* The mechanics entries again at y when the material is not linear; the cache's otherwise. */
static gel_status jac_mechanics(const gel1d *s, const double *y, double *contrib, gel_error *err)
{
    if (s->mat->linear)
        return GEL_OK;
    gel_status st = eval_laws(s, y, err);
    sp_sink sk = { .vals = contrib, .k = s->k_mech };
    if (st == GEL_OK)
        jac_displacement(s, y, &sk);
    return st;
}

static gel_status jac(void *ctx, const double *y, double *contrib, gel_error *err)
{
    const gel1d *s = ctx;
    if (s->finite)
        return gel1d_fin_jac(s, y, contrib, 1, err);
    memcpy(contrib, s->jac_fixed, sizeof(double) * (size_t)s->pattern.n_emit);
    sp_sink sk = { .vals = contrib, .k = s->k_react };
    jac_reactions(s, y, &sk);
    return jac_mechanics(s, y, contrib, err);
}

/* The linear terms' contributions, again whenever the parameters change (resolve). */
static void fill_jac_fixed(gel1d *s)
{
    if (s->finite)
        return; /* nothing of its Jacobian is fixed */
    sp_sink sk = { .vals = s->jac_fixed };
    eval_laws(s, NULL, NULL); /* a material is defined at zero strain */
    assemble(s, NULL, &sk, NULL);
}

static gel_status build_pattern(gel1d *s, gel_error *err)
{
    if (s->finite)
        return gel1d_fin_pattern(s, err);
    sp_sink count = { 0 };
    int k_first[2];
    eval_laws(s, NULL, NULL);
    assemble(s, NULL, &count, k_first);
    s->k_react = k_first[0], s->k_mech = k_first[1];
    int n_emit = count.k;
    s->jac_fixed = malloc(sizeof(double) * (size_t)(n_emit > 0 ? n_emit : 1));
    count = (sp_sink){ 0 };
    count.rows = malloc(sizeof(int) * (size_t)n_emit);
    count.cols = malloc(sizeof(int) * (size_t)n_emit);
    if (!count.rows || !count.cols || !s->jac_fixed) {
        free(count.rows);
        free(count.cols);
        return gel_fail(err, GEL_ENOMEM, NAN, "gel1d: out of memory");
    }
    assemble(s, NULL, &count, NULL);
    gel_status st = sp_pattern_build(&s->pattern, s->n, count.k, count.rows, count.cols, err);
    free(count.rows);
    free(count.cols);
    if (st == GEL_OK)
        fill_jac_fixed(s);
    return st;
}

/* ---- initial state (model.md "Initial conditions") */

static void set_supernatant_acid(const gel1d *s, double phi_i, double *y)
{
    for (int j = s->ng; j < s->grid.n; j++)
        y[isp(s, j, s->role[GEL_SP_A])] = gel_front_average(&s->cfg, phi_i, s->cfg.front.z0, s->grid.face[j],
                                        s->grid.face[j + 1]);
}

enum { REST_ITERS = 50 };
static const double REST_TOL = 1e-15;

/* The strain at which a cell with species v carries no load, sigma_e(e) + s = 0: Newton from
 * e = 0, whose one step is exact for a linear material. */
static gel_status rest_strain(const gel1d *s, const double *v, double *e, gel_error *err)
{
    *e = 0.0;
    for (int it = 0; it < REST_ITERS; it++) {
        cell_law c;
        gel_status st = law_of(s, *e, v, &c, err);
        if (st != GEL_OK) {
            char why[256];
            snprintf(why, sizeof why, "%.200s", err ? err->msg : "outside its domain");
            return gel_fail(err, GEL_EINVAL, 0.0, "material %s: no initial strain: %s",
                            s->mat->name, why);
        }
        if (it > 0 && fabs(c.S) <= REST_TOL)
            return GEL_OK;
        *e -= c.S / c.dsig;
        if (s->mat->linear)
            return GEL_OK;
    }
    return gel_fail(err, GEL_EINVAL, 0.0, "material %s: the initial strain did not converge",
                    s->mat->name);
}

/* b = phi_star / 2, the other species 0, and the rest strain: no strain energy left to drive
 * it. b is uniform, so is the strain, and u = e z. */
static gel_status initial_state(gel1d *s, double *y, gel_error *err)
{
    memset(y, 0, sizeof(double) * (size_t)s->n);
    for (int i = 0; i < s->ng; i++) {
        double e;
        y[isp(s, i, s->role[GEL_SP_B])] = 0.5 * s->cfg.model.phi_star;
        gel_status st = rest_strain(s, y + isp(s, i, 0), &e, err);
        if (st != GEL_OK)
            return st;
        y[iu(s, i + 1)] = e * s->grid.face[i + 1];
    }
    set_supernatant_acid(s, s->cfg.front.phi_i, y);
    if (s->finite)
        gel1d_fin_initial_state(s, y);
    return GEL_OK;
}

/* ---- the split into transport and reactions (solver.method = imex, strang) */

/* Transport: diffusion and the displacement; reactions: the gel cells' species rows (where
 * M = I, as ode_problem asks). */
static gel_status rhs_part(void *ctx, ode_part part, const double *y, double *f, gel_error *err)
{
    const gel1d *s = ctx;
    if (s->finite)
        return gel1d_fin_rhs(s, y, f, part == ODE_PART_REACTION, part != ODE_PART_REACTION, err);
    memset(f, 0, sizeof(double) * (size_t)s->n);
    if (part == ODE_PART_REACTION) {
        rhs_reactions(s, y, f);
        return GEL_OK;
    }
    rhs_diffusion(s, y, f);
    return rhs_displacement(s, y, f, err);
}

/* The transport Jacobian on the full pattern: the reaction entries are zeros. */
static gel_status jac_transport(void *ctx, const double *y, double *contrib, gel_error *err)
{
    const gel1d *s = ctx;
    if (s->finite)
        return gel1d_fin_jac(s, y, contrib, 0, err);
    memcpy(contrib, s->jac_fixed, sizeof(double) * (size_t)s->pattern.n_emit);
    return jac_mechanics(s, y, contrib, err);
}

/* Sub-steps of the point-wise reactions at a thousandth of the run's tolerances: their error
 * then sits well below Strang's splitting error at any step the method is used with. */
static const double REACT_TOL_FRACTION = 1e-3;

static gel_status react_advance(void *ctx, double *y, double dt, gel_error *err)
{
    const gel1d *s = ctx;
    const gel_solver_opts *so = &s->cfg.solver;
    const react_point_opts o = { .rtol = REACT_TOL_FRACTION * so->rtol,
                                 .atol = REACT_TOL_FRACTION * so->atol, .max_substeps = 100000 };
    if (s->finite)
        return gel1d_fin_react_advance(s, y, dt, &o, err);
    for (int i = 0; i < s->ng; i++) {
        gel_status st = react_point_advance(s->ch, &s->cfg.model, y + isp(s, i, 0), dt, &o, err);
        if (st != GEL_OK)
            return st;
    }
    return GEL_OK;
}

/* ---- the validity of each accepted step (ode_problem.check) */

/* Growing oscillation: this many successive height increments, each of opposite sign to the
 * last and larger than it and than OSC_MIN (far above the error control's jitter). */
enum { OSC_STEPS = 6 };
static const double OSC_MIN = 1e-6;

static double last_step(const gel1d *s)
{
    ode_step_points p = ode_get_last_step(s->drv.integ);
    return p.t - p.t_old;
}

static gel_status check_species(const gel1d *s, double t, const double *y, gel_error *err)
{
    double floor = -GEL_NEGATIVE_TOL * s->cfg.model.phi_star;
    for (int j = 0; j < s->grid.n; j++) {
        const double *v = y + isp(s, j, 0); /* a cell's species are contiguous */
        int n_sp = j < s->ng ? s->ch->n : s->ch->n_mobile;
        for (int k = 0; k < n_sp; k++)
            if (v[k] < floor)
                return gel_fail(err, GEL_ENEGATIVE, t,
                                "negative volume fraction %s = %.3g in cell %d (z = %.4g) after "
                                "a step of %.3g: beyond the method's stability limit",
                                s->ch->sp[k].name, v[k], j, s->grid.center[j], last_step(s));
    }
    return GEL_OK;
}

/* The height's increments alternate in sign and grow: an unstable mode the other tests have
 * not caught yet. */
static gel_status check_oscillation(gel1d *s, double t, double h, gel_error *err)
{
    double dh = h - s->h_prev;
    int growing = dh * s->dh_prev < 0 && fabs(dh) > fabs(s->dh_prev) && fabs(dh) > OSC_MIN;
    s->n_growing = growing ? s->n_growing + 1 : 0;
    s->dh_prev = isnan(s->h_prev) ? 0 : dh;
    s->h_prev = h;
    if (s->n_growing >= OSC_STEPS)
        return gel_fail(err, GEL_EOSCILLATION, t,
                        "growing oscillation of the height (%d steps of %.3g, last change "
                        "%.3g): beyond the method's stability limit", OSC_STEPS, last_step(s), dh);
    return GEL_OK;
}

static gel_status check_state(void *ctx, double t, const double *y, gel_error *err)
{
    gel1d *s = ctx;
    for (int i = 0; i < s->n; i++)
        if (!isfinite(y[i]))
            return gel_fail(err, GEL_ENAN, t, "non-finite state (blow-up) after a step of %.3g",
                            last_step(s));
    double h = 1.0 + y[iu(s, s->ng)];
    if (!(h > 0))
        return gel_fail(err, GEL_EHEIGHT, t, "gel height h = %.3g is not positive after a step "
                        "of %.3g", h, last_step(s));
    gel_status st = check_species(s, t, y, err);
    return st == GEL_OK ? check_oscillation(s, t, h, err) : st;
}

static double output_error(void *ctx, const double *e, const double *y1, const double *y2,
                           double rtol, double atol);

static gel_status create_integrator(gel1d *s, gel_error *err)
{
    ode_opts o = ode_opts_from(&s->cfg.solver);
    /* Newton to the tolerance itself, and a fresh J after any stage needing a second
     * iteration: cheaper than the defaults 0.1 and 2 on the column, at the accuracy test's
     * errors (docs/benchmarks.md "Measurements behind the code"). */
    ode_problem p = { .n = s->n, .ctx = s, .rhs = rhs, .lin = linsys_klu_view(&s->lin),
                      .check = check_state, .output_error = output_error,
                      .newton_kappa = 1.0, .slow_iters = 1 };
    if (ode_method_needs_split(o.method)) {
        gel_status st = linsys_klu_init(&s->lin_transport, &s->pattern, s, jac_transport, err);
        if (st != GEL_OK)
            return st;
        linsys_klu_eliminate(&s->lin_transport, s->n_elim, s->elim_k, s->elim_row, s->elim_col);
        p.rhs_part = rhs_part;
        p.lin_transport = linsys_klu_view(&s->lin_transport);
        p.react_advance = react_advance;
    }
    return ode_create(&p, &o, &s->stats, &s->drv.integ, err);
}

/* ---- life cycle */

static void update_outputs(gel1d *s);

/* The error control's view of what the user reads: the local error of h = 1 + u(top). The
 * state's WRMS norm dilutes it over every unknown, and h's error over a run is about the sum
 * of the local errors of the ~10 steps of the burst, hence a tenth of rtol relative to h
 * (measured, test_accuracy_1d: chi 3x went from max |dh| 1.5e-4 to 6.8e-5 for 2 more steps;
 * 0.3 was not enough, 0.03 costs 10 % more steps). */
static const double H_TOL_SHARE = 0.1;

static double output_error(void *ctx, const double *e, const double *y1, const double *y2,
                           double rtol, double atol)
{
    const gel1d *s = ctx;
    int top = iu(s, s->ng);
    double h = 1.0 + fmax(fabs(y1[top]), fabs(y2[top]));
    return fabs(e[top]) / (atol + H_TOL_SHARE * rtol * h);
}

/* After a restart nothing of the old state's caches carries over. */
static void restarted(void *ctx)
{
    gel1d *s = ctx;
    s->fun_fresh = 0;
    s->fun_t_end = NAN;
    s->h_prev = NAN;
    s->n_growing = 0;
}

static void restart(gel1d *s, const double *y, double t) { gel_driver_restart(&s->drv, y, t); }


static void outputs_changed(void *ctx) { update_outputs(ctx); }
static gel_status event(void *ctx, double *y, gel_error *err);
static void stepped(void *ctx, gel_status st);
static void snap_load(void *ctx, const double *head, const double *tail);

static gel_status alloc_arrays(gel1d *s, gel_error *err)
{
    const gel_driver_parts parts = { .ctx = s, .outputs_changed = outputs_changed,
                                     .restarted = restarted, .event = event, .stepped = stepped,
                                     .lazy_output = 1, .snap_load = snap_load };
    gel_status st = gel_driver_init(&s->drv, &parts, s->n, s->cfg.event.time, &s->stats, err);
    s->law = malloc(sizeof(cell_law) * (size_t)s->ng);
    s->fin = malloc(sizeof(fin_cell) * (size_t)(s->ng + 1));
    s->fin_du = malloc(sizeof(double) * (size_t)(s->ng + 1));
    size_t n_cells = (size_t)s->grid.n, n_mob = (size_t)s->ch->n_mobile;
    s->inv_w = malloc(sizeof(double) * n_cells);
    s->fin_a = malloc(sizeof(double) * n_cells * n_mob);
    s->fin_ia = malloc(sizeof(double) * n_cells * n_mob);
    s->fin_share = malloc(sizeof(double) * n_cells);
    s->fin_inv = malloc(sizeof(double) * n_cells);
    s->fin_speed = malloc(sizeof(double) * n_cells);
    s->rate = malloc(sizeof(double) * (2 * n_cells * n_mob + 1)); /* + 1: no species */
    if (st == GEL_OK && (!s->law || !s->fin || !s->fin_du || !s->inv_w || !s->fin_a ||
                         !s->fin_ia || !s->fin_share || !s->fin_inv || !s->fin_speed || !s->rate))
        st = gel_fail(err, GEL_ENOMEM, NAN, "gel1d: out of memory");
    return st == GEL_OK ? gel_column_alloc(&s->col, &s->grid, s->ch->n_mobile, err) : st;
}

/* Each mobile species' face rates from the transmissibilities: T / w of the cells left and
 * right of each face (the right-hand side multiplies, divisions cost it a quarter of its
 * time; the Jacobian's exchange entries divide the same T by the same w). */
static void face_rates(gel1d *s)
{
    const double *w = s->grid.width;
    int n_faces = s->grid.n - 1;
    for (int k = 0; k < s->ch->n_mobile; k++)
        for (int j = 0; j < n_faces; j++) {
            double *rate = s->rate + 2 * ((size_t)k * (size_t)n_faces + (size_t)j);
            rate[0] = s->col.T[k][j] / w[j];
            rate[1] = s->col.T[k][j] / w[j + 1];
        }
}

/* The chemistry, the material and their parameters on the configuration (again after it
 * changes). A linear material's permeability is read once: it is a constant. */
static void resolve(gel1d *s)
{
    gel_chemistry_resolve(s->ch, &s->cfg, &s->co);
    gel_column_build(&s->col, &s->grid, &s->co);
    face_rates(s);
    gel_elastic_from(&s->cfg, &s->el);
    gel1d_fin_resolve(s);
    double dk;
    if (s->mat->permeability(s->mat, &s->el, 0.0, &s->k_lin, &dk, NULL) != GEL_OK)
        s->k_lin = NAN; /* not defined at zero strain: the first step fails */
}

static gel_status check_args(const gel_config *cfg, const gel_chemistry *ch, int *role, gel_error *err)
{
    if (cfg->dimension != 1)
        return gel_fail(err, GEL_EINVAL, NAN, "gel1d: scene.geometry is %d, not the column (1)", cfg->dimension);
    gel_status st = gel_chemistry_check(ch, err);
    return st == GEL_OK ? gel_chemistry_roles(ch, role, err) : st;
}

/* A linear material is sigma_e = e in units of pbar, the uniaxial drained modulus, so that
 * the column may use it without calls; its k is read once. */
static gel_status check_material(const gel_material *mat, const gel_config *cfg, gel_error *err)
{
    if (!mat || !mat->stress || !mat->permeability)
        return gel_fail(err, GEL_EINVAL, NAN, "gel1d: a material needs a stress law and a "
                        "permeability");
    gel_elastic el;
    double sig, dsig;
    gel_elastic_from(cfg, &el);
    if (mat->linear && (mat->stress(mat, &el, 0.0, &sig, &dsig, NULL) != GEL_OK || sig != 0.0 ||
                        dsig != 1.0))
        return gel_fail(err, GEL_EINVAL, NAN, "material %s: a linear law's stress is the strain "
                        "(in units of the uniaxial modulus pbar)", mat->name);
    return GEL_OK;
}

gel_status gel1d_create(const gel_config *cfg, gel1d **out, gel_error *err)
{
    return gel1d_create_chem(cfg, gel_chemistry_default(), out, err);
}

gel_status gel1d_create_chem(const gel_config *cfg, const gel_chemistry *ch, gel1d **out,
                             gel_error *err)
{
    const gel_material *mat = cfg->model.mechanics == GEL_MECH_FINITE ? gel_material_neo_hookean()
                                                                      : gel_material_linear_biot();
    return gel1d_create_material(cfg, ch, mat, out, err);
}

gel_status gel1d_create_material(const gel_config *cfg, const gel_chemistry *ch,
                                 const gel_material *mat, gel1d **out, gel_error *err)
{
    *out = NULL;
    int role[GEL_SP_DEFAULT_COUNT];
    gel_status st = check_args(cfg, ch, role, err);
    if (st == GEL_OK)
        st = check_material(mat, cfg, err);
    if (st != GEL_OK)
        return st;
    gel1d *s = calloc(1, sizeof *s);
    if (!s)
        return gel_fail(err, GEL_ENOMEM, NAN, "gel1d: out of memory");
    s->cfg = *cfg;
    s->ch = ch;
    s->mat = mat;
    s->finite = cfg->model.mechanics == GEL_MECH_FINITE;
    memcpy(s->role, role, sizeof role);
    st = gel_grid1d_build(&cfg->grid, cfg->model.alpha, &s->grid, err);
    if (st == GEL_OK) {
        s->ng = s->grid.n_gel;
        s->nf = ch->n + 1;
        s->n = s->nf * s->ng + ch->n_mobile * s->grid.n_sup;
        st = alloc_arrays(s, err);
    }
    if (st == GEL_OK) {
        resolve(s);
        st = s->finite ? gel1d_fin_check_chemistry(s, err) : GEL_OK;
    }
    if (st == GEL_OK)
        st = build_pattern(s, err);
    if (st == GEL_OK) {
        st = linsys_klu_init(&s->lin, &s->pattern, s, jac, err);
        linsys_klu_eliminate(&s->lin, s->n_elim, s->elim_k, s->elim_row, s->elim_col);
    }
    if (st == GEL_OK)
        st = create_integrator(s, err);
    if (st == GEL_OK)
        st = initial_state(s, s->drv.y_out, err);
    if (st != GEL_OK) {
        gel1d_free(&s);
        return st;
    }
    restart(s, s->drv.y_out, 0.0);
    *out = s;
    return GEL_OK;
}

void gel1d_free(gel1d **ps)
{
    gel1d *s = *ps;
    if (!s)
        return;
    ode_free(&s->drv.integ);
    linsys_klu_free(&s->lin);
    linsys_klu_free(&s->lin_transport);
    sp_pattern_free(&s->pattern);
    free(s->jac_fixed);
    gel_grid1d_free(&s->grid);
    gel_column_free(&s->col);
    gel_driver_free(&s->drv);
    free(s->law);
    free(s->fin);
    free(s->fin_du);
    free(s->inv_w);
    free(s->fin_a);
    free(s->fin_ia);
    free(s->fin_share);
    free(s->fin_inv);
    free(s->fin_speed);
    free(s->rate);
    free(s->elim_k);
    free(s->elim_row);
    free(s->elim_col);
    free(s);
    *ps = NULL;
}

/* ---- time stepping */

static void keep_output_state(gel1d *s) { gel_driver_keep_output_state(&s->drv); }

void gel1d_set_stop_flag(gel1d *s, const volatile sig_atomic_t *flag) { s->drv.stop = flag; }

/* The step's functionals are the next step's to compute. */
static void stepped(void *ctx, gel_status st)
{
    gel1d *s = ctx;
    if (st == GEL_OK)
        s->fun_fresh = 0;
}

/* The acid replacement of model.md: the supernatant acid takes the front profile with the
 * event's phi_i; the gel and everything else carry on. */
static gel_status event(void *ctx, double *y, gel_error *err)
{
    (void)err;
    gel1d *s = ctx;
    if (s->finite)
        gel1d_fin_set_supernatant_acid(s, s->cfg.event.phi_i, y);
    else
        set_supernatant_acid(s, s->cfg.event.phi_i, y);
    return GEL_OK;
}

gel_status gel1d_advance(gel1d *s, double t_out, gel_error *err)
{
    return gel_driver_advance(&s->drv, t_out, err);
}

/* ---- outputs */

double gel1d_time(const gel1d *s) { return s->drv.t_out; }
const gel_stats *gel1d_stats(const gel1d *s) { return &s->stats; }
const gel_config *gel1d_config(const gel1d *s) { return &s->cfg; }
gel_driver *gel1d_driver(gel1d *s) { return &s->drv; }
const gel_grid1d *gel1d_grid(const gel1d *s) { return &s->grid; }

static double pressure_offset(const gel_model *m) { return 0.5 * m->K * m->phi_p * m->phi_p; }

/* The linear parts of the outputs (constants such as h = 1 + u and the pressure offset are
 * added when the outputs are assembled). Also valid for derivatives of the state. */
static void functionals(const gel1d *s, const double *y, double *F)
{
    const double *w = s->grid.width;
    for (int q = 0; q < GEL1D_N_FUN; q++)
        F[q] = 0;
    const int *r = s->role;
    F[F_U_TOP] = y[iu(s, s->ng)];
    F[F_C_IF] = interface_value(s, y, r[GEL_SP_C]);
    /* Sums in locals: a store to F may alias y and w, whose loads it would repeat. */
    double b = 0, beta = 0, p = 0, cu = 0, acid = 0;
    for (int i = 0; i < s->ng; i++) {
        b += w[i] * y[isp(s, i, r[GEL_SP_B])];
        beta += w[i] * y[isp(s, i, r[GEL_SP_BETA])];
        p += w[i] * linear_S(s, y, i);
    }
    for (int j = 0; j < s->grid.n; j++) {
        cu += w[j] * y[isp(s, j, r[GEL_SP_C])];
        acid += w[j] * y[isp(s, j, r[GEL_SP_A])];
    }
    /* Only a linear material's S is a linear functional (of states and of their rates, as
     * the dense output needs); a non-linear one's p_avg is its column's (finite_strain.md). */
    F[F_BOUND_CU] = b, F[F_BOUND_ACID] = beta;
    F[F_P_INT] = s->mat->linear && !s->finite ? p : NAN;
    if (s->finite) /* from the state at the output time (finite_outputs) */
        F[F_C_IF] = NAN;
    F[F_FREE_CU] = cu, F[F_FREE_ACID] = acid;
}

/* The finite column's p_avg integral and c(1) are not linear in the state: their values and
 * rates at the step's end points are its Hermite data instead. */
static void finite_functionals(const gel1d *s, const double *y, const double *f, double *F,
                               double *dF)
{
    double v[2], dv[2];
    gel1d_fin_nonlinear(s, y, f, v, dv);
    F[F_P_INT] = v[0], F[F_C_IF] = v[1];
    dF[F_P_INT] = dv[0], dF[F_C_IF] = dv[1];
}

/* The functionals of the last step's end points, once per step. */
static void step_functionals(gel1d *s)
{
    if (s->fun_fresh)
        return;
    ode_step_points p = ode_get_last_step(s->drv.integ);
    if (s->fun_t_end == p.t_old) {
        memcpy(s->fun[0], s->fun[2], sizeof s->fun[0]);
        memcpy(s->fun[1], s->fun[3], sizeof s->fun[1]);
    } else {
        functionals(s, p.y_old, s->fun[0]);
        functionals(s, p.f_old, s->fun[1]);
        if (s->finite)
            finite_functionals(s, p.y_old, p.f_old, s->fun[0], s->fun[1]);
    }
    functionals(s, p.y, s->fun[2]);
    functionals(s, p.f, s->fun[3]);
    if (s->finite)
        finite_functionals(s, p.y, p.f, s->fun[2], s->fun[3]);
    s->fun_fresh = 1;
    s->fun_t_end = p.t;
}

/* The functionals at t in the last step: w holds Hermite weights (ode_hermite_weights, or
 * their derivatives for the rates). */
static void combine(const gel1d *s, const double w[4], double *F)
{
    for (int q = 0; q < GEL1D_N_FUN; q++)
        F[q] = w[0] * s->fun[0][q] + w[1] * s->fun[1][q] + w[2] * s->fun[2][q] + w[3] * s->fun[3][q];
}

static void update_outputs(gel1d *s)
{
    const ode_integrator *it = s->drv.integ;
    step_functionals(s);
    double w[4], F[GEL1D_N_FUN];
    ode_hermite_weights(it, s->drv.t_out, w);
    combine(s, w, F);
    s->out = (gel_outputs){
        .t = s->drv.t_out, .h = 1.0 + F[F_U_TOP], .bound_cu = F[F_BOUND_CU],
        .bound_acid = F[F_BOUND_ACID], .cu_total = F[F_BOUND_CU] + F[F_FREE_CU],
        .acid_total = F[F_BOUND_ACID] + F[F_FREE_ACID],
        .p_avg = F[F_P_INT] - pressure_offset(&s->cfg.model), /* gel depth 1 */
        .c_interface = F[F_C_IF], .h_max = 1.0 + F[F_U_TOP], .x_h_max = 0.0,
    };
}

void gel1d_outputs_get(const gel1d *s, gel_outputs *o) { *o = s->out; }

void gel1d_set_step_hook(gel1d *s, gel_step_hook hook, void *ctx)
{
    s->drv.hook = hook;
    s->drv.hook_ctx = ctx;
}

void gel1d_probe(gel1d *s, double t, gel_probe *p)
{
    step_functionals(s);
    double w[4], dw[4], F[GEL1D_N_FUN], dF[GEL1D_N_FUN];
    ode_hermite_weights(s->drv.integ, t, w);
    ode_hermite_derivative_weights(s->drv.integ, t, dw);
    combine(s, w, F);
    combine(s, dw, dF);
    *p = (gel_probe){ .t = t, .h = 1.0 + F[F_U_TOP], .dhdt = dF[F_U_TOP],
                      .bound_cu = F[F_BOUND_CU],
                      .p_avg = F[F_P_INT] - pressure_offset(&s->cfg.model) };
}

/* The species behind a field, or -1 (U and P are not species). */
static int field_species(const gel1d *s, gel_field f)
{
    switch (f) {
    case GEL_FIELD_C: return s->role[GEL_SP_C];
    case GEL_FIELD_A: return s->role[GEL_SP_A];
    case GEL_FIELD_B: return s->role[GEL_SP_B];
    case GEL_FIELD_BETA: return s->role[GEL_SP_BETA];
    case GEL_FIELD_U:
    case GEL_FIELD_P: break;
    }
    return -1;
}

const gel_chemistry *gel1d_chemistry(const gel1d *s) { return s->ch; }

size_t gel1d_species_size(const gel1d *s, int k)
{
    return s->ch->sp[k].mobile ? (size_t)s->grid.n : (size_t)s->ng;
}

size_t gel1d_field_size(const gel1d *s, gel_field f)
{
    int k = field_species(s, f);
    return k >= 0 ? gel1d_species_size(s, k) : (size_t)s->ng;
}

/* Index of value q of a field in the state vector (P is derived, not stored). */
static int field_index(const gel1d *s, gel_field f, int q)
{
    int k = field_species(s, f);
    return k >= 0 ? isp(s, q, k) : iu(s, q + 1);
}

static double state_value(const gel1d *s, int i)
{
    return s->drv.y_out_fresh ? s->drv.y_out[i] : ode_interpolate_component(s->drv.integ, s->drv.t_out, i);
}

/* The finite column stores amounts per reference volume: their current volume fraction is
 * the amount over the cell's stretch. */
static double stretch_at(const gel1d *s, int cell)
{
    if (!s->finite)
        return 1.0;
    if (cell >= s->ng)
        return 1.0 - state_value(s, iu(s, s->ng)) / s->cfg.model.alpha;
    double u_top = state_value(s, iu(s, cell + 1)), u_bot = cell > 0 ? state_value(s, iu(s, cell)) : 0.0;
    return 1.0 + (u_top - u_bot) / s->grid.width[cell];
}

static double pressure_at(const gel1d *s, int i)
{
    double v[GEL_SPECIES_MAX], lam = stretch_at(s, i);
    for (int k = 0; k < s->ch->n; k++)
        v[k] = state_value(s, isp(s, i, k)) / lam;
    double u_top = state_value(s, iu(s, i + 1)), u_bot = i > 0 ? state_value(s, iu(s, i)) : 0.0;
    cell_law c;
    if (law_of(s, (u_top - u_bot) / s->grid.width[i], v, &c, NULL) != GEL_OK)
        return NAN;
    return c.S - pressure_offset(&s->cfg.model);
}

void gel1d_field_get(const gel1d *s, gel_field f, double *v)
{
    int n = (int)gel1d_field_size(s, f);
    for (int k = 0; k < n; k++)
        v[k] = f == GEL_FIELD_P ? pressure_at(s, k)
               : f == GEL_FIELD_U ? state_value(s, field_index(s, f, k))
                                  : state_value(s, field_index(s, f, k)) / stretch_at(s, k);
}

void gel1d_species_get(const gel1d *s, int k, double *v)
{
    int n = (int)gel1d_species_size(s, k);
    for (int q = 0; q < n; q++)
        v[q] = state_value(s, isp(s, q, k)) / stretch_at(s, q);
}

gel_status gel1d_field_set(gel1d *s, gel_field f, const double *v, gel_error *err)
{
    if (f == GEL_FIELD_P)
        return gel_fail(err, GEL_EINVAL, s->drv.t_out, "the pressure is derived and cannot be set");
    keep_output_state(s);
    int n = (int)gel1d_field_size(s, f);
    for (int k = 0; k < n; k++)
        s->drv.y_out[field_index(s, f, k)] = f == GEL_FIELD_U ? v[k] : v[k] * stretch_at(s, k);
    restart(s, s->drv.y_out, s->drv.t_out);
    return GEL_OK;
}

gel_status gel1d_species_set(gel1d *s, int k, const double *v, gel_error *err)
{
    if (k < 0 || k >= s->ch->n)
        return gel_fail(err, GEL_EINVAL, s->drv.t_out, "gel1d: no species %d", k);
    keep_output_state(s);
    int n = (int)gel1d_species_size(s, k);
    for (int q = 0; q < n; q++)
        s->drv.y_out[isp(s, q, k)] = v[q] * stretch_at(s, q);
    restart(s, s->drv.y_out, s->drv.t_out);
    return GEL_OK;
}

gel_status gel1d_reconfigure(gel1d *s, const gel_config *cfg, gel_error *err)
{
    const char *key = NULL;
    if (!gel_config_restart_equal(&s->cfg, cfg, &key))
        return gel_fail(err, GEL_EINVAL, s->drv.t_out, "%s changes the initial state or grid: restart needed", key);
    s->cfg = *cfg;
    resolve(s);
    fill_jac_fixed(s);
    ode_opts o = ode_opts_from(&cfg->solver);
    ode_set_opts(s->drv.integ, &o);
    keep_output_state(s);
    restart(s, s->drv.y_out, s->drv.t_out);
    return GEL_OK;
}

/* ---- diagnostics */

size_t gel1d_state_size(const gel1d *s) { return (size_t)s->n; }
void gel1d_state_get(const gel1d *s, double *y)
{
    if (s->drv.y_out_fresh)
        memcpy(y, s->drv.y_out, sizeof(double) * (size_t)s->n);
    else
        ode_interpolate(s->drv.integ, s->drv.t_out, y);
}
void gel1d_rhs(const gel1d *s, const double *y, double *f) { rhs((void *)s, y, f, NULL); }

void gel1d_explicit_limits(const gel1d *s, gel_explicit_limits *lim)
{
    lim->diffusion = gel_diffusion_limit(&s->col, &s->grid, &s->co, 0.0);
    lim->reaction = INFINITY;
    for (int i = 0; i < s->ng; i++) {
        double v[GEL_SPECIES_MAX];
        for (int k = 0; k < s->ch->n; k++)
            v[k] = state_value(s, isp(s, i, k)) / stretch_at(s, i);
        lim->reaction = fmin(lim->reaction, gel_reaction_time(s->ch, &s->cfg.model, v));
    }
}

/* The finite column's solver holds J as (I + A) J0 (linsys_klu.h), not on one pattern. */
int gel1d_jacobian_nnz(const gel1d *s) { return s->finite ? -1 : s->pattern.nnz; }

void gel1d_jacobian_pattern(const gel1d *s, int *colptr, int *rowind)
{
    memcpy(colptr, s->pattern.Ap, sizeof(int) * (size_t)(s->n + 1));
    memcpy(rowind, s->pattern.Ai, sizeof(int) * (size_t)s->pattern.nnz);
}

int gel1d_jacobian_values(const gel1d *s, const double *y, double *vals)
{
    const sp_pattern *p = &s->pattern;
    double *contrib = s->finite ? NULL : malloc(sizeof(double) * (size_t)p->n_emit);
    if (!contrib)
        return -1;
    jac((void *)s, y, contrib, NULL);
    memset(vals, 0, sizeof(double) * (size_t)p->nnz);
    for (int k = 0; k < p->n_emit; k++)
        vals[p->slot[k]] += contrib[k];
    free(contrib);
    return 0;
}

/* J at the contributions, dense by rows: J0's, then A J0's rows (J = (I + A) J0). */
static void dense_jacobian(const gel1d *s, const double *contrib, double *J)
{
    const sp_pattern *p = &s->pattern;
    size_t n = (size_t)s->n;
    int *col = malloc(sizeof(int) * (size_t)(p->nnz > 0 ? p->nnz : 1));
    if (!col)
        return;
    for (int j = 0; j < s->n; j++)
        for (int q = p->Ap[j]; q < p->Ap[j + 1]; q++)
            col[q] = j;
    for (int k = 0, e = 0; k < p->n_emit; k++) {
        if (e < s->n_elim && s->elim_k[e] == k) {
            e++; /* marks are in emission order */
            continue;
        }
        J[(size_t)p->Ai[p->slot[k]] * n + (size_t)col[p->slot[k]]] += contrib[k];
    }
    for (int e = 0; e < s->n_elim; e++) {
        double a = contrib[s->elim_k[e]];
        double *Ji = J + (size_t)s->elim_row[e] * n, *Ju = J + (size_t)s->elim_col[e] * n;
        for (size_t c = 0; c < n; c++)
            Ji[c] += a * Ju[c];
    }
    free(col);
}

static double column_mismatch(const gel1d *s, const double *J, const double *rowmax, double *y,
                              int j, double *fp, double *fm)
{
    size_t n = (size_t)s->n;
    double y0 = y[j], h = 1e-6 * fmax(fabs(y0), 1e-3);
    y[j] = y0 + h;
    rhs((void *)s, y, fp, NULL);
    y[j] = y0 - h;
    rhs((void *)s, y, fm, NULL);
    y[j] = y0;
    double worst = 0;
    for (size_t i = 0; i < n; i++) {
        double d = (fp[i] - fm[i]) / (2 * h) - J[i * n + (size_t)j];
        worst = fmax(worst, fabs(d) / fmax(rowmax[i], 1.0)); /* rows may be all zero */
    }
    return worst;
}

double gel1d_jacobian_check(const gel1d *s)
{
    const sp_pattern *p = &s->pattern;
    size_t n = (size_t)s->n;
    double *J = calloc(n * n, sizeof(double));
    double *contrib = calloc((size_t)p->n_emit, sizeof(double));
    double *rowmax = calloc(n, sizeof(double)), *y = malloc(sizeof(double) * n);
    double *fp = malloc(sizeof(double) * n), *fm = malloc(sizeof(double) * n);
    double worst = -1;
    if (J && contrib && rowmax && y && fp && fm) {
        gel1d_state_get(s, y);
        jac((void *)s, y, contrib, NULL);
        dense_jacobian(s, contrib, J);
        for (size_t i = 0; i < n * n; i++)
            rowmax[i / n] = fmax(rowmax[i / n], fabs(J[i]));
        worst = 0;
        for (int j = 0; j < s->n; j++)
            worst = fmax(worst, column_mismatch(s, J, rowmax, y, j, fp, fm));
    }
    free(J);
    free(contrib);
    free(rowmax);
    free(y);
    free(fp);
    free(fm);
    return worst;
}

/* ---- checkpoints: the driver's [t_out, event pending, counters, integrator] */

size_t gel1d_snapshot_size(const gel1d *s) { return gel_driver_snapshot_size(&s->drv); }

void gel1d_snapshot_save(gel1d *s, double *buf) { gel_driver_snapshot_save(&s->drv, buf); }

/* The loaded step's functionals are computed afresh. */
static void snap_load(void *ctx, const double *head, const double *tail)
{
    (void)head;
    (void)tail;
    gel1d *s = ctx;
    s->fun_fresh = 0;
    s->fun_t_end = NAN;
}

void gel1d_snapshot_load(gel1d *s, const double *buf) { gel_driver_snapshot_load(&s->drv, buf); }
