/* The finite-strain column (docs/finite_strain.md): gel1d's grid and layout read as a
 * Lagrangian grid in the reference coordinate Z, with
 *   - the gel's species stored as amounts per reference volume (lambda c, ...) and the
 *     supernatant's per reference length of its uniformly stretched cells, so that every
 *     total is the same linear functional as in the linear column and is conserved to
 *     round-off by any Runge-Kutta method;
 *   - du/dt = (k/lambda) dp'/dZ, p' = sigma_e(lambda) + s with s on current fractions;
 *   - the free species carried by -dz/dt relative to the moving cells (the fluid is at rest
 *     in the lab), the supernatant's faces moving with dh/dt (1 + alpha - Z)/alpha;
 *   - diffusion and the interface value on the cells' current widths.
 * The reactions of a mass-action chemistry (rates homogeneous of degree 2 in the species and
 * phi_star, checked at creation) are lambda R(V/lambda; Phi_star/lambda) = R(V; Phi_star)/lambda in
 * the stored amounts V. Every Jacobian entry depends on the state, so all are emitted again
 * at every Jacobian; transport first, the reactions last (the split methods zero those). */
#include "gel1d_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static double alpha_of(const gel1d *s) { return s->cfg.model.alpha; }

static double xi_of(const gel1d *s, int cell, int k)
{
    return cell < s->ng ? s->co.xi_gel[k] : s->co.xi_sup[k];
}


/* The supernatant's uniform stretch: its cells span h..1 + alpha. */
double gel1d_fin_sup_stretch(const gel1d *s, const double *y)
{
    return 1.0 - y[iu(s, s->ng)] / alpha_of(s);
}

/* Face j (between cells j and j + 1) of mobile species k: the current value there, c (the
 * flux-continuous interpolation on current widths), and the diffusive flux D = T (cR - cL)
 * with T on current widths, each with its derivatives in (VL, VR, lambdaL, lambdaR). */
typedef struct {
    double c, D, dc[4], dD[4];
} fin_face;

/* The face's conductances gL = aL / lambdaL, gR in series (1 / P = gL gR / (gL + gR)), with
 * the cells' inverse stretches: one division per face. */
static void face_eval(const gel1d *s, const double *y, int j, int k, fin_face *f)
{
    const double *a = s->fin_a + (size_t)k * (size_t)s->grid.n;
    const double *ia = s->fin_ia + (size_t)k * (size_t)s->grid.n;
    double iL = s->fin_inv[j], iR = s->fin_inv[j + 1];
    double cL = y[isp(s, j, k)] * iL, cR = y[isp(s, j + 1, k)] * iR;
    double gL = a[j] * iL, gR = a[j + 1] * iR, iden = 1.0 / (gL + gR), iP = gL * gR * iden;
    f->D = (cR - cL) * iP;
    f->dD[0] = -iL * iP, f->dD[1] = iR * iP;
    f->dD[2] = (cL * iL - f->D * ia[j]) * iP, f->dD[3] = (-cR * iR - f->D * ia[j + 1]) * iP;
    f->c = (gL * cL + gR * cR) * iden;
    f->dc[0] = gL * iL * iden, f->dc[1] = gR * iR * iden;
    f->dc[2] = f->dc[0] * (f->c - 2.0 * cL), f->dc[3] = f->dc[1] * (f->c - 2.0 * cR);
}

/* The node whose velocity face j moves with, and the share of it (1 in the gel; in the
 * supernatant the faces' speed falls linearly to 0 at the lid). */
static int face_node(const gel1d *s, int j) { return j < s->ng ? j + 1 : s->ng; }
static double face_share(const gel1d *s, int j)
{
    return j < s->ng ? 1.0 : (1.0 + alpha_of(s) - s->grid.face[j + 1]) / alpha_of(s);
}

static double top_S(const gel1d *s, const double *y)
{
    double S = 0;
    for (int q = 0; q < s->co.n_stress; q++) {
        int sp = s->co.stress_sp[q];
        if (sp >= s->ch->n_mobile)
            continue;
        fin_face f;
        face_eval(s, y, s->ng - 1, sp, &f);
        S += s->co.stress_coef[q] * f.c;
    }
    return gel1d_top_jump(s) * S;
}

/* One gel cell's laws at state y: stretch, S = p', dS/de, mobility k/lambda and its
 * derivative. */
static gel_status cell_eval(const gel1d *s, const double *y, int i, fin_cell *c, gel_error *err)
{
    double u_top = y[iu(s, i + 1)], u_bot = i > 0 ? y[iu(s, i)] : 0.0;
    double e = (u_top - u_bot) / s->grid.width[i], sig, dsig, k, dk;
    gel_status st = s->mat->stress(s->mat, &s->el, e, &sig, &dsig, err);
    if (st == GEL_OK)
        st = s->mat->permeability(s->mat, &s->el, e, &k, &dk, err);
    if (st == GEL_OK && !(1.0 + e > 0))
        st = gel_fail(err, GEL_RETRY, NAN, "stretch %.3g <= 0 in gel cell %d", 1.0 + e, i);
    if (st != GEL_OK)
        return st;
    double lam = 1.0 + e, inv = 1.0 / lam;
    double sc = gel_chem_stress(&s->co, 0.0, y + isp(s, i, 0)) * inv; /* on current fractions */
    *c = (fin_cell){ .lam = lam, .inv = inv, .S = sig + sc, .dS = dsig - sc * inv, .mob = k * inv,
                     .dmob = (dk - k * inv) * inv };
    return GEL_OK;
}

/* The top node's dual cell is the top cell's upper half: its mobility is taken at that half's
 * middle, extrapolated from the two top cells (the top cell's own would be first order in
 * the cells: the stretch varies most there). The weight of the cell below: */
static double top_theta(const gel1d *s)
{
    return s->grid.width[s->ng - 1] / (4.0 * s->col.W[s->ng - 2]);
}

static double node_mob(const gel1d *s, int j)
{
    const fin_cell *lo = &s->fin[j - 1];
    if (j < s->ng)
        return 0.5 * (lo->mob + s->fin[j].mob);
    double th = top_theta(s);
    return (1.0 + th) * lo->mob - th * s->fin[j - 2].mob;
}

/* Every cell's laws, the top's S and the nodes' velocities at y, for rhs and Jacobian. */
gel_status gel1d_fin_eval(const gel1d *s, const double *y, gel_error *err)
{
    for (int i = 0; i < s->ng; i++) {
        gel_status st = cell_eval(s, y, i, &s->fin[i], err);
        if (st != GEL_OK)
            return st;
    }
    s->fin[s->ng].lam = gel1d_fin_sup_stretch(s, y);
    if (!(s->fin[s->ng].lam > 0))
        return gel_fail(err, GEL_RETRY, NAN, "the gel top h = %.4g reached the lid",
                        1.0 + y[iu(s, s->ng)]);
    s->fin[s->ng].inv = 1.0 / s->fin[s->ng].lam;
    for (int j = 0; j < s->grid.n; j++)
        s->fin_inv[j] = s->fin[j < s->ng ? j : s->ng].inv;
    s->fin[s->ng].S = top_S(s, y); /* the top node's S(1), from which emit_du reads it */
    for (int j = 1; j <= s->ng; j++) {
        const fin_cell *lo = &s->fin[j - 1], *hi = &s->fin[j];
        s->fin_du[j] = node_mob(s, j) * (hi->S - lo->S) / s->col.W[j - 1];
    }
    for (int j = 0; j + 1 < s->grid.n; j++)
        s->fin_speed[j] = s->fin_share[j] * s->fin_du[face_node(s, j)];
    return GEL_OK;
}

/* ---- right-hand side */

/* face_eval's flux without its derivatives, into both cells, for the right-hand side; the
 * cells' unknowns of a species are a gel cell's or a supernatant cell's apart. */
static void rhs_species(const gel1d *s, const double *y, double *f)
{
    const double *iw = s->inv_w, *inv = s->fin_inv, *speed = s->fin_speed;
    int n = s->grid.n;
    for (int k = 0; k < s->ch->n_mobile; k++) {
        const double *a = s->fin_a + (size_t)k * (size_t)n;
        int l = isp(s, 0, k);
        for (int j = 0; j + 1 < n; j++) {
            int r = l + (j < s->ng ? s->nf : s->ch->n_mobile);
            double cL = y[l] * inv[j], cR = y[r] * inv[j + 1];
            double gL = a[j] * inv[j], gR = a[j + 1] * inv[j + 1];
            double G = ((gL * cL + gR * cR) * speed[j] + (cR - cL) * gL * gR) / (gL + gR);
            f[l] += G * iw[j];
            f[r] -= G * iw[j + 1];
            l = r;
        }
    }
}

static void rhs_reactions(const gel1d *s, const double *y, double *f)
{
    double R[GEL_SPECIES_MAX];
    for (int i = 0; i < s->ng; i++) {
        s->ch->react(s->ch, &s->model_ref, y + isp(s, i, 0), R, NULL);
        double inv = s->fin[i].inv;
        for (int k = 0; k < s->ch->n; k++)
            f[isp(s, i, k)] += R[k] * inv;
    }
}

gel_status gel1d_fin_rhs(const gel1d *s, const double *y, double *f, int reactions,
                         int transport, gel_error *err)
{
    memset(f, 0, sizeof(double) * (size_t)s->n);
    gel_status st = gel1d_fin_eval(s, y, err);
    if (st != GEL_OK)
        return st;
    if (transport) {
        for (int j = 1; j <= s->ng; j++)
            f[iu(s, j)] = s->fin_du[j];
        rhs_species(s, y, f);
    }
    if (reactions)
        rhs_reactions(s, y, f);
    return GEL_OK;
}

/* ---- Jacobian: coef times the derivatives of one quantity, sent to one row */

static void emit_dlam(const gel1d *s, sp_sink *sk, int row, int cell, double coef)
{
    if (cell >= s->ng) {
        sp_emit(sk, row, iu(s, s->ng), -coef / alpha_of(s));
        return;
    }
    double inv = coef * s->inv_w[cell];
    sp_emit(sk, row, iu(s, cell + 1), inv);
    if (cell > 0)
        sp_emit(sk, row, iu(s, cell), -inv);
}

static void emit_dS(const gel1d *s, sp_sink *sk, int row, int i, double coef)
{
    emit_dlam(s, sk, row, i, coef * s->fin[i].dS);
    double inv = coef * s->fin[i].inv;
    for (int q = 0; q < s->co.n_stress; q++)
        sp_emit(sk, row, isp(s, i, s->co.stress_sp[q]), inv * s->co.stress_coef[q]);
}

/* A face quantity's derivatives d[4] (fin_face) of species k at face j. */
static void emit_dface(const gel1d *s, sp_sink *sk, int row, int j, int k, const double d[4],
                       double coef)
{
    sp_emit(sk, row, isp(s, j, k), coef * d[0]);
    sp_emit(sk, row, isp(s, j + 1, k), coef * d[1]);
    emit_dlam(s, sk, row, j, coef * d[2]);
    emit_dlam(s, sk, row, j + 1, coef * d[3]);
}

static void emit_dS_top(const gel1d *s, const double *y, sp_sink *sk, int row, double coef)
{
    for (int q = 0; q < s->co.n_stress; q++) {
        int sp = s->co.stress_sp[q];
        if (sp >= s->ch->n_mobile)
            continue;
        fin_face f;
        face_eval(s, y, s->ng - 1, sp, &f);
        emit_dface(s, sk, row, s->ng - 1, sp, f.dc, coef * gel1d_top_jump(s) * s->co.stress_coef[q]);
    }
}

/* scale times d(du/dt at node j), into row. */
static void emit_du(const gel1d *s, const double *y, sp_sink *sk, int j, int row, double scale)
{
    const fin_cell *lo = &s->fin[j - 1], *hi = &s->fin[j];
    double W = s->col.W[j - 1], dS = (hi->S - lo->S) / W;
    if (j < s->ng) {
        double c = scale * 0.5 * (lo->mob + hi->mob) / W;
        emit_dlam(s, sk, row, j - 1, scale * 0.5 * lo->dmob * dS);
        emit_dlam(s, sk, row, j, scale * 0.5 * hi->dmob * dS);
        emit_dS(s, sk, row, j - 1, -c);
        emit_dS(s, sk, row, j, c);
    } else {
        double c = scale * node_mob(s, j) / W, th = top_theta(s);
        emit_dlam(s, sk, row, j - 1, scale * (1.0 + th) * lo->dmob * dS);
        emit_dlam(s, sk, row, j - 2, -scale * th * s->fin[j - 2].dmob * dS);
        emit_dS(s, sk, row, j - 1, -c);
        emit_dS_top(s, y, sk, row, c);
    }
}

/* The flux G = c dz/dt + D through face j of species k, into both cells' rows. Its share
 * through the velocity, c share d(du/dt at the face's node), is A's entry c share from that
 * node's row (J = (I + A) J0, linsys_klu.h): each supernatant row would otherwise hold a
 * copy of the top node's row, and the factors its fill. */
static void emit_face_flux(const gel1d *s, const double *y, sp_sink *sk, int j, int k)
{
    fin_face fc;
    face_eval(s, y, j, k, &fc);
    double z = s->fin_speed[j], dG[4];
    for (int q = 0; q < 4; q++)
        dG[q] = z * fc.dc[q] + fc.dD[q];
    int rows[2] = { isp(s, j, k), isp(s, j + 1, k) };
    double sc[2] = { s->inv_w[j], -s->inv_w[j + 1] };
    for (int side = 0; side < 2; side++) {
        emit_dface(s, sk, rows[side], j, k, dG, sc[side]);
        sp_mark(sk);
        sp_emit(sk, rows[side], iu(s, face_node(s, j)), sc[side] * fc.c * face_share(s, j));
    }
}

/* R(V)/lambda: dR/lambda in the species, -R/lambda^2 through the stretch. */
static void emit_reactions(const gel1d *s, const double *y, sp_sink *sk, double scale)
{
    int n = s->ch->n;
    double R[GEL_SPECIES_MAX], dR[GEL_SPECIES_MAX * GEL_SPECIES_MAX] = { 0 };
    for (int i = 0; i < s->ng; i++) {
        s->ch->react(s->ch, &s->model_ref, y + isp(s, i, 0), R, dR);
        double inv = scale * s->fin[i].inv;
        for (int r = 0; r < n; r++) {
            for (int c = 0; c < n; c++)
                if (s->ch->sp[r].depends & GEL_SP_BIT(c))
                    sp_emit(sk, isp(s, i, r), isp(s, i, c), dR[r * n + c] * inv);
            emit_dlam(s, sk, isp(s, i, r), i, -R[r] * inv * s->fin[i].inv);
        }
    }
}

/* Everything at the state of the last gel1d_fin_eval; the reactions times react_scale. */
static void assemble(const gel1d *s, const double *y, sp_sink *sk, double react_scale)
{
    for (int j = 1; j <= s->ng; j++)
        emit_du(s, y, sk, j, iu(s, j), 1.0);
    for (int k = 0; k < s->ch->n_mobile; k++)
        for (int j = 0; j + 1 < s->grid.n; j++)
            emit_face_flux(s, y, sk, j, k);
    emit_reactions(s, y, sk, react_scale);
}

gel_status gel1d_fin_jac(const gel1d *s, const double *y, double *contrib, int reactions,
                         gel_error *err)
{
    gel_status st = gel1d_fin_eval(s, y, err);
    sp_sink sk = { .vals = contrib };
    if (st == GEL_OK)
        assemble(s, y, &sk, reactions ? 1.0 : 0.0);
    return st;
}

/* The pattern from an emission at the unstrained, empty state (every entry is emitted
 * whatever its value), and where A's entries are. */
gel_status gel1d_fin_pattern(gel1d *s, gel_error *err)
{
    double *y0 = calloc((size_t)s->n, sizeof(double));
    sp_sink count = { 0 };
    gel_status st = y0 ? gel1d_fin_eval(s, y0, err) : gel_fail(err, GEL_ENOMEM, NAN, "gel1d: out of memory");
    if (st == GEL_OK)
        assemble(s, y0, &count, 1.0);
    size_t n_emit = (size_t)count.k, n_elim = (size_t)count.n_marks;
    count = (sp_sink){ .rows = malloc(sizeof(int) * n_emit), .cols = malloc(sizeof(int) * n_emit),
                       .marks = malloc(sizeof(int) * (n_elim + 1)) };
    s->elim_k = count.marks;
    s->elim_row = malloc(sizeof(int) * (n_elim + 1));
    s->elim_col = malloc(sizeof(int) * (n_elim + 1));
    if (st == GEL_OK && (!count.rows || !count.cols || !count.marks || !s->elim_row || !s->elim_col))
        st = gel_fail(err, GEL_ENOMEM, NAN, "gel1d: out of memory");
    if (st == GEL_OK) {
        assemble(s, y0, &count, 1.0);
        st = sp_pattern_build(&s->pattern, s->n, count.k, count.rows, count.cols, err);
    }
    if (st == GEL_OK) {
        s->n_elim = count.n_marks;
        for (int q = 0; q < s->n_elim; q++)
            s->elim_row[q] = count.rows[s->elim_k[q]], s->elim_col[q] = count.cols[s->elim_k[q]];
    }
    free(count.rows);
    free(count.cols);
    free(y0);
    return st;
}

/* ---- the state's meaning */

/* Lab heights of the supernatant's faces j (>= ng) in state y. */
static double sup_face_z(const gel1d *s, const double *y, int j)
{
    double h = 1.0 + y[iu(s, s->ng)];
    return h + (s->grid.face[j] - 1.0) * gel1d_fin_sup_stretch(s, y);
}

/* The acid front in the lab (finite_strain.md "Initial state"), as amounts per reference
 * length: the cell's current average times its stretch. */
void gel1d_fin_set_supernatant_acid(const gel1d *s, double phi_i, double *y)
{
    double lam = gel1d_fin_sup_stretch(s, y);
    for (int j = s->ng; j < s->grid.n; j++)
        y[isp(s, j, s->role[GEL_SP_A])] =
            lam * gel_front_average(&s->cfg, phi_i, s->cfg.front.z0, sup_face_z(s, y, j),
                                    sup_face_z(s, y, j + 1));
}

/* The initial state in stored amounts: y holds the linear column's (current fractions, u =
 * e0 Z); the sites per reference volume Phi_star = lambda0 phi_star are fixed here. */
void gel1d_fin_initial_state(gel1d *s, double *y)
{
    double lam0 = 1.0 + y[iu(s, s->ng)];
    for (int i = 0; i < s->ng; i++)
        for (int k = 0; k < s->ch->n; k++)
            y[isp(s, i, k)] *= lam0;
    s->phi_star_ref = lam0 * s->cfg.model.phi_star;
    gel1d_fin_resolve(s);
    gel1d_fin_set_supernatant_acid(s, s->cfg.front.phi_i, y);
}

/* The model the reactions see on stored amounts: phi_star per reference volume. */
void gel1d_fin_resolve(gel1d *s)
{
    s->model_ref = s->cfg.model;
    s->model_ref.phi_star = s->phi_star_ref;
    int n = s->grid.n;
    for (int j = 0; j < n; j++) {
        s->inv_w[j] = 1.0 / s->grid.width[j];
        s->fin_share[j] = face_share(s, j);
        for (int k = 0; k < s->ch->n_mobile; k++) {
            s->fin_a[k * n + j] = 2.0 * xi_of(s, j, k) * s->inv_w[j];
            s->fin_ia[k * n + j] = 1.0 / s->fin_a[k * n + j];
        }
    }
}

/* Stretch of cell i (gel or supernatant) in state y. */
double gel1d_fin_stretch(const gel1d *s, const double *y, int i)
{
    if (i >= s->ng)
        return gel1d_fin_sup_stretch(s, y);
    double u_top = y[iu(s, i + 1)], u_bot = i > 0 ? y[iu(s, i)] : 0.0;
    return 1.0 + (u_top - u_bot) / s->grid.width[i];
}

/* The outputs that are not linear in the state, p_avg's (1/h) int p' dz and c(1), at y and
 * their rates along ydot (the dense output's Hermite data; NULL: no rates). */
void gel1d_fin_nonlinear(const gel1d *s, const double *y, const double *ydot, double F[2],
                         double dF[2])
{
    if (gel1d_fin_eval(s, y, NULL) != GEL_OK) {
        F[0] = F[1] = NAN;
        if (dF)
            dF[0] = dF[1] = NAN;
        return;
    }
    const double *w = s->grid.width;
    double sum = 0, dsum = 0, h = 1.0 + y[iu(s, s->ng)];
    for (int i = 0; i < s->ng; i++) {
        const fin_cell *c = &s->fin[i];
        sum += w[i] * c->lam * c->S;
        if (!dF)
            continue;
        double dlam = (ydot[iu(s, i + 1)] - (i > 0 ? ydot[iu(s, i)] : 0.0)) / w[i];
        double dS = c->dS * dlam;
        for (int q = 0; q < s->co.n_stress; q++)
            dS += s->co.stress_coef[q] * ydot[isp(s, i, s->co.stress_sp[q])] / c->lam;
        dsum += w[i] * (dlam * c->S + c->lam * dS);
    }
    int k = s->role[GEL_SP_C], top = s->ng - 1;
    fin_face f;
    face_eval(s, y, top, k, &f);
    F[0] = sum / h, F[1] = f.c;
    if (!dF)
        return;
    double dh = ydot[iu(s, s->ng)];
    double dlamL = (ydot[iu(s, top + 1)] - (top > 0 ? ydot[iu(s, top)] : 0.0)) / w[top];
    dF[0] = (dsum - F[0] * dh) / h;
    dF[1] = f.dc[0] * ydot[isp(s, top, k)] + f.dc[1] * ydot[isp(s, top + 1, k)] +
            f.dc[2] * dlamL - f.dc[3] * dh / alpha_of(s);
}

/* Split methods: with the stretch fixed, dV/dt = R(V)/lambda is the point law in time
 * t/lambda. */
gel_status gel1d_fin_react_advance(const gel1d *s, double *y, double dt,
                                   const react_point_opts *o, gel_error *err)
{
    for (int i = 0; i < s->ng; i++) {
        double lam = gel1d_fin_stretch(s, y, i);
        if (!(lam > 0))
            return gel_fail(err, GEL_RETRY, NAN, "stretch %.3g <= 0 in gel cell %d", lam, i);
        gel_status st = react_point_advance(s->ch, &s->model_ref, y + isp(s, i, 0), dt / lam, o, err);
        if (st != GEL_OK)
            return st;
    }
    return GEL_OK;
}

/* The reactions must scale as R(t v; t phi_star) = t^2 R(v; phi_star) for the stored amounts to see
 * R(V; Phi_star)/lambda: checked at one generic point. */
gel_status gel1d_fin_check_chemistry(const gel1d *s, gel_error *err)
{
    double v[GEL_SPECIES_MAX], v2[GEL_SPECIES_MAX], R[GEL_SPECIES_MAX], R2[GEL_SPECIES_MAX];
    gel_model m = s->cfg.model, m2 = m;
    m2.phi_star = 2.0 * m.phi_star;
    for (int k = 0; k < s->ch->n; k++)
        v[k] = (0.1 + 0.07 * k) * m.phi_star, v2[k] = 2.0 * v[k];
    s->ch->react(s->ch, &m, v, R, NULL);
    s->ch->react(s->ch, &m2, v2, R2, NULL);
    for (int k = 0; k < s->ch->n; k++)
        if (!(fabs(R2[k] - 4.0 * R[k]) <= 1e-12 * (fabs(R2[k]) + 1e-300)))
            return gel_fail(err, GEL_EINVAL, NAN, "model.mechanics = finite: the reactions of "
                            "%s are not of second order (mass action of pairs)", s->ch->sp[k].name);
    return GEL_OK;
}
