/* The 2D film's lab-frame flow and its fields (gel2d_internal.h): q in the gel from Darcy
 * and du/dt, the closed-form Stokes flow above (stokes.h), the advection of copper and acid
 * by that flow, and the fields on the physical grid for the renderer and VTK. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gel2d_internal.h"
#include "stokes.h"

/* ---- fields on the physical grid */

/* Value at x of entry idx of coefficient blocks laid out like the state (np nm blocks of
 * stride entries): sum over modes of (re + i im) e^{i k x} + c.c. With times_i the
 * coefficient is multiplied by i first (u_x = i U and the other x components). */
static double synth(const gel2d *s, const double *coef, int stride, int idx, int x, int times_i)
{
    double v = 0;
    for (int m = 0; m < s->nm; m++) {
        double complex c = mode_coef(s, coef, (size_t)stride, m, idx);
        double re = creal(c), im = cimag(c);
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

/* Scratch of the line syntheses (fftw_malloc: the alignment the plan was made with). */
typedef struct {
    fftw_complex *spec;
    double *line;
} synth_buf;

static int synth_buf_alloc(const gel2d *s, synth_buf *b)
{
    b->spec = fftw_malloc(sizeof(fftw_complex) * (size_t)(s->nx / 2 + 1));
    b->line = fftw_malloc(sizeof(double) * (size_t)s->nx);
    return b->spec && b->line;
}

static void synth_buf_free(synth_buf *b)
{
    fftw_free(b->spec);
    fftw_free(b->line);
}

/* synth() at every x point into out[0..nx): one inverse transform. The mean's imaginary
 * part and the Nyquist entry are zero, as synth() leaves them out. */
static void synth_line(const gel2d *s, synth_buf *b, const double *coef, int stride, int idx,
                       int times_i, double *out)
{
    for (int m = 0; m <= s->nx / 2; m++) {
        double re = 0, im = 0;
        if (m < s->nm) {
            double complex c = mode_coef(s, coef, (size_t)stride, m, idx);
            re = creal(c), im = cimag(c);
        }
        double real = times_i ? -im : re, imag = m == 0 ? 0.0 : times_i ? re : im;
        b->spec[m] = real + imag * I;
    }
    fftw_execute_dft_c2r(s->fld_c2r, b->spec, b->line);
    memcpy(out, b->line, sizeof(double) * (size_t)s->nx);
}

void gel2d_height_profile(const gel2d *s, double *h)
{
    const double *y = gel2d_output_state(s);
    for (int x = 0; x < s->nx; x++)
        h[x] = 1.0 + synth(s, y, s->nb, juz(s, s->ng), x, 0);
}

/* 1 + u_z(x, 1) at point x from the modes' real and imaginary parts. */
static double height_at(const gel2d *s, const double *re, const double *im, int x)
{
    double v = 0;
    for (int m = 0; m < s->nm; m++) {
        size_t q = (size_t)m * s->nx + x;
        v += (m ? 2.0 : 1.0) * (re[m] * s->trig_cos[q] - im[m] * s->trig_sin[q]);
    }
    return 1.0 + v;
}

void gel2d_height_max(const gel2d *s, const double *re, const double *im, double *h_max,
                      double *x_at)
{
    /* The mirror-symmetric film's two maxima differ by rounding that reaches 1e-11 (GMRES
     * stops at 1e-5): a tighter tie picked either of them by chance. */
    const double tie = 1e-9;
    double top = -INFINITY, *h = s->height_line;
    for (int x = 0; x < s->nx; x++)
        top = fmax(top, h[x] = height_at(s, re, im, x));
    for (int x = 0; x < s->nx; x++) {
        if (h[x] >= top - tie) {
            *h_max = h[x];
            *x_at = x * s->cfg.model.Lambda / s->nx;
            return;
        }
    }
    *h_max = top; /* no point (nx = 0) or a NaN: the outputs' check reports it */
    *x_at = 0.0;
}

/* p' at the gel nodes 0..ng of one mode part: weighted cell averages; on top, the stress
 * terms of the mobile species at z = 1 (p'(1) = -nu c(1) for the default chemistry). */
static double node_pressure(const gel2d *s, const double *yp, int j)
{
    if (j == 0)
        return yp[jp(s, 0)];
    if (j == s->ng) {
        double p = 0;
        for (int q = 0; q < s->co.n_stress; q++)
            if (s->co.stress_sp[q] < s->ch->n_mobile)
                p += s->co.stress_coef[q] * jinterface(s, yp, s->co.stress_sp[q]);
        return s->cfg.model.interface_pressure ? 0.0 : p; /* p'(1) = 0: no jump */
    }
    double W = s->col.W[j - 1], tb = s->grid.width[j - 1] / (2 * W);
    return tb * yp[jp(s, j - 1)] + (1 - tb) * yp[jp(s, j)];
}

/* Lateral lab-frame flux at gel node j of one mode part (q_x = i qt): -d_x p' + du_x/dt. */
static double node_qt(const gel2d *s, const double *yp, const double *dyp, double k, int j)
{
    return -k * node_pressure(s, yp, j) + (j > 0 && s->vux >= 0 ? dyp[jux(s, j)] : 0.0);
}

/* Cell i's mean of U (u_x = i U) on its two nodes; u = 0 at the substrate and without U. */
static double cell_mean_u(const gel2d *s, const double *yp, int i)
{
    if (s->vux < 0)
        return 0.0;
    return 0.5 * (yp[jux(s, i + 1)] + (i > 0 ? yp[jux(s, i)] : 0.0));
}

/* Cell i's share of q_z at its top node. The pressure rows are the discrete mass balance,
 * d/dt (d_z u_z - k_s U) = lap p' (k_s = k; 0 in the reduced film). Summed over the cells
 * below node j (q_z = 0 at the substrate), the Darcy gradient cancels against du_z/dt
 * exactly and leaves the lateral seepage: q_z(j) = sum over those cells of
 * w (-k^2 p' + k_s dU/dt). So q_z is not formed as -d_z p' + du_z/dt, a difference of two
 * terms ~100x larger than it whose du_z/dt comes from the dense output's derivative. */
static double seepage(const gel2d *s, const double *yp, const double *dyp, double k, int i)
{
    double v = -k * k * yp[jp(s, i)];
    if (s->cfg.model.lateral_mechanics)
        v += k * cell_mean_u(s, dyp, i);
    return s->grid.width[i] * v;
}

/* Velocity coefficients (vt: V_x = i vt) at every cell centre of one mode part: q in the
 * gel (mean of the cell's nodes), Stokes flow above, driven by q at the interface; and, if
 * vzf is not NULL, V_z at the inner faces 1..n-1 (index face - 1). */
static void flow_part(const gel2d *s, const double *yp, const double *dyp, int m, double *vt,
                      double *vz, double *vzf)
{
    double k = kx(s, m), qt[2] = { node_qt(s, yp, dyp, k, 0), 0 }, qz[2] = { 0 };
    for (int i = 0; i < s->ng; i++) {
        qt[1] = node_qt(s, yp, dyp, k, i + 1);
        qz[1] = qz[0] + seepage(s, yp, dyp, k, i);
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

/* ---- the probe: linear functionals of the last step's end points, interpolated */

/* The column functionals PF_* of one mode part of v (a state or its derivative). */
static void part_functionals(const gel2d *s, const double *v, double *F)
{
    const double *w = s->grid.width;
    int B = s->role[GEL_SP_B], E = s->role[GEL_SP_BETA];
    F[PF_UZ_TOP] = v[juz(s, s->ng)];
    F[PF_C_IFACE] = jinterface(s, v, s->role[GEL_SP_C]);
    F[PF_BOUND_CU] = F[PF_P_INT] = F[PF_U_INT] = F[PF_BOUND_ACID] = 0;
    for (int i = 0; i < s->ng; i++) {
        F[PF_BOUND_CU] += w[i] * v[jg(s, i, B)];
        F[PF_BOUND_ACID] += w[i] * v[jg(s, i, E)];
        F[PF_P_INT] += w[i] * v[jp(s, i)];
        F[PF_U_INT] += w[i] * cell_mean_u(s, v, i);
    }
    /* totals, bound plus free (mode 0's are the film's per unit length) */
    F[PF_CU_TOTAL] = F[PF_BOUND_CU];
    F[PF_ACID_TOTAL] = F[PF_BOUND_ACID];
    for (int j = 0; j < s->grid.n; j++) {
        F[PF_CU_TOTAL] += w[j] * v[jc(s, j)];
        F[PF_ACID_TOTAL] += w[j] * v[ja(s, j)];
    }
}

static double *probe_at(const gel2d *s, int point, int f) { return s->probe_fun + ((size_t)point * PF_N + f) * (size_t)(s->np * s->nm); }

static void probe_functionals(gel2d *s)
{
    if (s->probe_fresh)
        return;
    ode_step_points p = ode_get_last_step(s->drv.integ);
    const double *v[4] = { p.y_old, p.f_old, p.y, p.f };
    for (int q = 0; q < 4; q++)
        for (int mp = 0; mp < s->np * s->nm; mp++) {
            double F[PF_N];
            part_functionals(s, v[q] + (size_t)mp * s->nb, F);
            for (int f = 0; f < PF_N; f++)
                probe_at(s, q, f)[mp] = F[f];
        }
    s->probe_fresh = 1;
}

static double hermite(const gel2d *s, const double w[4], int f, int mp)
{
    double v = 0;
    for (int q = 0; q < 4; q++)
        v += w[q] * probe_at(s, q, f)[mp];
    return v;
}

void gel2d_probe(gel2d *s, double t, gel_probe *p)
{
    probe_functionals(s);
    double w[4], dw[4];
    ode_hermite_weights(s->drv.integ, t, w);
    ode_hermite_derivative_weights(s->drv.integ, t, dw);
    *p = (gel_probe){ .t = t, .h = 1.0, .nm = s->nm, .Lambda = s->cfg.model.Lambda,
                      .h_re = s->probe_h, .h_im = s->probe_h + s->nm };
    for (int m = 0; m < s->nm; m++) {
        int re = (int)part_index(s, m, 0);
        s->probe_h[m] = hermite(s, w, PF_UZ_TOP, re);
        s->probe_h[s->nm + m] = s->np > 1 ? hermite(s, w, PF_UZ_TOP, re + 1) : 0.0;
        /* the band average of the real parts (the imaginary ones are odd about the centre) */
        double k = kx(s, m), bw = s->band_w[m];
        double pint = hermite(s, w, PF_P_INT, re);
        p->h += bw * s->probe_h[m];
        p->dhdt += bw * hermite(s, dw, PF_UZ_TOP, re);
        p->bound_cu += bw * hermite(s, w, PF_BOUND_CU, re);
        p->p_avg += bw * pint;
        p->qz += bw * (-k * k * pint +
                       (s->cfg.model.lateral_mechanics ? k * hermite(s, dw, PF_U_INT, re) : 0.0));
    }
    p->p_avg -= 0.5 * s->cfg.model.K * s->cfg.model.phi_p * s->cfg.model.phi_p;
}

void gel2d_probe_outputs(gel2d *s, double t, gel_outputs *o)
{
    gel_probe p;
    gel2d_probe(s, t, &p);
    double w[4];
    ode_hermite_weights(s->drv.integ, t, w);
    *o = (gel_outputs){ .t = t, .h = p.h, .bound_cu = p.bound_cu, .p_avg = p.p_avg,
                        .qz_interface = p.qz, .cu_total = hermite(s, w, PF_CU_TOTAL, 0),
                        .acid_total = hermite(s, w, PF_ACID_TOTAL, 0) };
    for (int m = 0; m < s->nm; m++) {
        int re = (int)part_index(s, m, 0);
        o->c_interface += s->band_w[m] * hermite(s, w, PF_C_IFACE, re);
        o->bound_acid += s->band_w[m] * hermite(s, w, PF_BOUND_ACID, re);
    }
    gel2d_height_max(s, p.h_re, p.h_im, &o->h_max, &o->x_h_max);
}

/* The lab-frame flux at the interface node, V = q there, of every mode part. */
static void top_flow(const gel2d *s, synth_buf *b, const double *dy, gel_fields *f, double *qt,
                     double *qz)
{
    for (int m = 0; m < s->np * s->nm; m++) { /* m: a mode part */
        const double *yp = gel2d_output_state(s) + (size_t)m * s->nb, *dyp = dy + (size_t)m * s->nb;
        double k = kx(s, m / s->np);
        qt[m] = node_qt(s, yp, dyp, k, s->ng);
        qz[m] = 0;
        for (int i = 0; i < s->ng; i++)
            qz[m] += seepage(s, yp, dyp, k, i);
    }
    synth_line(s, b, qt, 1, 0, 1, f->vx_top);
    synth_line(s, b, qz, 1, 0, 0, f->vz_top);
}

static gel_status fill_flow(const gel2d *s, synth_buf *b, gel_fields *f, gel_error *err)
{
    int n = s->grid.n, nx = s->nx;
    double *dy = malloc(sizeof(double) * (size_t)s->n);
    double *vt = malloc(sizeof(double) * (size_t)(s->np * s->nm) * n);
    double *vz = malloc(sizeof(double) * (size_t)(s->np * s->nm) * n);
    if (!dy || !vt || !vz) {
        free(dy), free(vt), free(vz);
        return gel_fail(err, GEL_ENOMEM, s->drv.t_out, "gel2d: out of memory");
    }
    ode_interpolate_derivative(s->drv.integ, s->drv.t_out, dy);
    for (int m = 0; m < s->np * s->nm; m++) /* m: a mode part */
        flow_part(s, gel2d_output_state(s) + (size_t)m * s->nb, dy + (size_t)m * s->nb, m / s->np,
                  vt + (size_t)m * n, vz + (size_t)m * n, NULL);
    for (int j = 0; j < n; j++) {
        synth_line(s, b, vt, n, j, 1, f->vx + (size_t)j * nx);
        synth_line(s, b, vz, n, j, 0, f->vz + (size_t)j * nx);
    }
    top_flow(s, b, dy, f, vt, vz); /* vt, vz are free again: np nm values each suffice */
    free(dy), free(vt), free(vz);
    return GEL_OK;
}

static void fill_gel(const gel2d *s, synth_buf *b, gel_fields *f)
{
    const double *y = gel2d_output_state(s);
    int nb = s->nb, nx = s->nx;
    double off = 0.5 * s->cfg.model.K * s->cfg.model.phi_p * s->cfg.model.phi_p;
    for (int j = 1; j <= s->ng; j++) {
        if (s->vux >= 0)
            synth_line(s, b, y, nb, jux(s, j), 1, f->ux + (size_t)j * nx);
        else
            memset(f->ux + (size_t)j * nx, 0, sizeof(double) * (size_t)nx);
        synth_line(s, b, y, nb, juz(s, j), 0, f->uz + (size_t)j * nx);
    }
    for (int i = 0; i < s->ng; i++) {
        double *row = f->p + (size_t)i * nx;
        synth_line(s, b, y, nb, jp(s, i), 0, row);
        for (int x = 0; x < nx; x++)
            row[x] -= off;
    }
    for (int k = 0; k < s->ch->n; k++) /* mobile species in every cell, bound ones in the gel */
        for (int j = 0; j < gel_fields_species_rows(f, k); j++)
            synth_line(s, b, y, nb, jsp(s, j, k), 0, f->sp[k] + (size_t)j * nx);
}

gel_status gel2d_fields(const gel2d *s, gel_fields *f, gel_error *err)
{
    gel_status st = gel_fields_alloc(f, s->nx, s->cfg.model.Lambda, &s->grid, s->ch, err);
    if (st != GEL_OK)
        return st;
    synth_buf b;
    if (!synth_buf_alloc(s, &b)) {
        synth_buf_free(&b);
        gel_fields_free(f);
        return gel_fail(err, GEL_ENOMEM, s->drv.t_out, "gel2d: out of memory");
    }
    f->t = s->drv.t_out;
    fill_gel(s, &b, f);
    st = fill_flow(s, &b, f, err);
    synth_buf_free(&b);
    if (st != GEL_OK)
        gel_fields_free(f);
    return st;
}

/* ---- advection of the mobile species by the lab-frame flow: div (c V) with V = q in the gel and the
 * Stokes flow above.
 *
 * q depends on du/dt, which the stage equations do not have as a function of the state, so
 * the flow is taken from the end of the last accepted step and frozen over the next one
 * (first order in that lag). It is small: the fluid speed stays below 0.02 U0, cell Peclet
 * numbers below 0.1, which is why central face values are stable and the preconditioner can
 * leave it out. Measured (docs/validation.md "The model each scene needs"): switching it off
 * (model.advection = 0) changes no output beyond its tolerance on the shipped scenes and
 * saves a share of the run time; a scene with faster flow would need it.
 * Conservative: face fluxes telescope and d/dx has no mean mode. */

/* Coefficients (np nm parts of n values, times i if asked) to the padded physical grid. */
static void synth_padded(const gel2d *s, const double *coef, int times_i, double *phys)
{
    int n = s->grid.n;
    for (int j = 0; j < n; j++) {
        fftw_complex *L = s->adv_spec + (size_t)j * nh(s);
        for (int m = 0; m < s->nm; m++) {
            double complex c = mode_coef(s, coef, (size_t)n, m, j);
            double re = creal(c), im = cimag(c);
            L[m] = times_i ? -im + I * re : re + I * im;
        }
        for (int m = s->nm; m < nh(s); m++)
            L[m] = 0;
    }
    fftw_execute_dft_c2r(s->adv_c2r, s->adv_spec, phys);
}

/* The flow at the end of the step just accepted, for the next step's advection. Without
 * advection nothing needs it (gel2d_fields takes the flow from the dense output), unless
 * solver.flow_every_step asks (to measure its cost: docs/validation.md "The model each scene needs"). */
void gel2d_update_flow(gel2d *s)
{
    if (!s->cfg.model.advection && !s->cfg.solver.flow_every_step) {
        s->adv_on = 0; /* no current flow: advection switched on live starts after a step */
        return;
    }
    int n = s->grid.n;
    double *vt = malloc(sizeof(double) * (size_t)(s->np * s->nm) * n);
    double *vz = malloc(sizeof(double) * (size_t)(s->np * s->nm) * n);
    double *vf = malloc(sizeof(double) * (size_t)(s->np * s->nm) * n);
    if (vt && vz && vf) {
        const double *y = ode_get_state(s->drv.integ), *dy = ode_get_derivative(s->drv.integ);
        for (int m = 0; m < s->np * s->nm; m++) { /* m: a mode part */
            vf[(size_t)m * n + n - 1] = 0; /* the lid: no flow through it */
            flow_part(s, y + (size_t)m * s->nb, dy + (size_t)m * s->nb, m / s->np, vt + (size_t)m * n,
                      vz + (size_t)m * n, vf + (size_t)m * n);
        }
        synth_padded(s, vt, 1, s->adv_vx);
        synth_padded(s, vf, 0, s->adv_vz);
        s->adv_on = 1;
    }
    free(vt), free(vz), free(vf);
}

/* Adds -div(q V) for q = mobile species k to f, with V frozen (s->adv_vx, s->adv_vz). */
static void advect_species(gel2d *s, const double *y, int k, double *f)
{
    int n = s->grid.n, np = s->nxp;
    for (int j = 0; j < n; j++) {
        fftw_complex *L = s->adv_spec + (size_t)j * nh(s);
        int idx = jsp(s, j, k);
        for (int m = 0; m < s->nm; m++)
            L[m] = mode_coef(s, y, (size_t)s->nb, m, idx);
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
            int idx = jsp(s, j, k);
            double w = s->grid.width[j];
            const fftw_complex *Fj = s->adv_spec + (size_t)j * nh(s);
            const fftw_complex *Fb = j > 0 ? s->adv_spec + (size_t)(j - 1) * nh(s) : NULL;
            for (int m = 0; m < s->nm; m++) {
                double k = kx(s, m);
                fftw_complex d = pass ? (Fj[m] - (Fb ? Fb[m] : 0)) / w : I * k * Fj[m];
                part(s, f, m, 0)[idx] -= scale * creal(d);
                if (s->np > 1)
                    part(s, f, m, 1)[idx] -= scale * cimag(d);
            }
        }
    }
}

void gel2d_advection(gel2d *s, const double *y, double *f)
{
    if (!s->adv_on || !s->cfg.model.advection)
        return;
    double t0 = gel_clock();
    for (int k = 0; k < s->ch->n_mobile; k++)
        advect_species(s, y, k, f);
    s->timing.transforms += gel_clock() - t0;
}
