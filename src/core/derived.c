#include "derived.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Fit windows (tau): tau_r1 after the copper is released (t > 1) and before the paper's
 * "diffusive contribution ceases at t ~ 4", tau_r2 over the last half of the run. Neither
 * is a straight section of ln(h - h0): the local time scale -(h - h0)/(dh/dt) moves by
 * 30 % over the first window and doubles over the second (README "Paper against
 * gelview"), so the fitted values depend on these windows. */
static const double PI = 3.14159265358979323846;

static const double FIT_WINDOW[DERIVED_FITS][2] = { { 1.2, 2.5 }, { 6.0, 12.0 } };
static const double RELEASED[DERIVED_RELEASE] = { 0.5, 0.9, 0.99 };
static const double FRONT_WINDOW[2] = { 0.5, 1.0 };
static const double FRONT_TIMES[3] = DERIVED_FRONT_TIMES;
/* A flux below this (U0) has no sign worth counting; a curvature below this (1/H) is the
 * flat initial film. */
static const double QZ_FLOOR = 1e-9, KAPPA_FLOOR = 1e-12;

typedef struct { double n, t, y, tt, ty; } lsq;

static void lsq_add(lsq *s, double t, double y)
{
    s->n += 1, s->t += t, s->y += y, s->tt += t * t, s->ty += t * y;
}

static double lsq_slope(const lsq *s)
{
    double d = s->n * s->tt - s->t * s->t;
    return s->n >= 2 && d > 0 ? (s->n * s->ty - s->t * s->y) / d : NAN;
}

/* What a sample leaves for the next one. */
typedef struct {
    gel_probe p;
    double kappa, x_left, x_right;
} sample;

struct gel_derived {
    int dim;
    double event_t, p_offset;
    double t_last;             /* the run's end: the last step may pass it */
    long k_next;               /* next grid index to sample */
    int have_prev, seg;
    sample prev;
    derived_result r;
    lsq fit[DERIVED_FITS], front[2];
    int qz_sign, kappa_was_negative;
    double qz_last_t, qz_last;
    int have_coarse[DERIVED_PHASES];  /* the coarse loops, started DERIVED_COARSE_DT / */
    double coarse_h[DERIVED_PHASES];  /* DERIVED_PHASES apart */
    double coarse_p[DERIVED_PHASES], dw_phase[DERIVED_PHASES];
    /* 2D: the profile on np = 2 nm points, and its trigonometric tables */
    int nm, np;
    double *cs, *sn, *prof;
};

gel_status gel_derived_create(const gel_config *cfg, gel_derived **out, gel_error *err)
{
    gel_derived *d = calloc(1, sizeof *d);
    *out = NULL;
    if (!d)
        return gel_fail(err, GEL_ENOMEM, NAN, "derived: out of memory");
    d->dim = cfg->dimension;
    d->event_t = cfg->event.time;
    d->t_last = cfg->run.t_end;
    d->p_offset = 0.5 * cfg->model.K * cfg->model.phi_p * cfg->model.phi_p;
    derived_result *r = &d->r;
    r->dimension = d->dim;
    r->h_peak = -INFINITY;
    r->t_leave_centre = NAN;
    r->t_flow_reversal = NAN;
    for (int i = 0; i < DERIVED_RELEASE; i++) {
        r->release_fraction[i] = RELEASED[i];
        r->t_release[i] = NAN;
    }
    for (int i = 0; i < 3; i++)
        r->front_x_right_at[i] = NAN;
    for (int q = 0; q < DERIVED_FITS; q++)
        r->fit[q] = (derived_fit){ .t_from = FIT_WINDOW[q][0], .t_to = FIT_WINDOW[q][1],
                                   .tau_local_min = INFINITY, .tau_local_max = -INFINITY };
    r->front_window[0] = FRONT_WINDOW[0];
    r->front_window[1] = FRONT_WINDOW[1];
    r->range_max = -INFINITY;
    *out = d;
    return GEL_OK;
}

void gel_derived_free(gel_derived **pd)
{
    if (!*pd)
        return;
    free((*pd)->cs), free((*pd)->sn), free((*pd)->prof);
    free(*pd);
    *pd = NULL;
}

/* ---- the 2D profile */

static gel_status profile_tables(gel_derived *d, const gel_probe *p, gel_error *err)
{
    if (d->nm == p->nm)
        return GEL_OK;
    free(d->cs), free(d->sn), free(d->prof);
    d->nm = p->nm;
    d->np = 2 * p->nm;
    size_t n = (size_t)d->nm * (size_t)d->np;
    d->cs = malloc(sizeof(double) * n);
    d->sn = malloc(sizeof(double) * n);
    d->prof = malloc(sizeof(double) * (size_t)d->np);
    if (!d->cs || !d->sn || !d->prof) {
        d->nm = 0;
        return gel_fail(err, GEL_ENOMEM, p->t, "derived: out of memory");
    }
    for (int m = 0; m < d->nm; m++)
        for (int j = 0; j < d->np; j++) {
            double a = 2.0 * PI * m * j / d->np;
            d->cs[(size_t)m * d->np + j] = cos(a);
            d->sn[(size_t)m * d->np + j] = sin(a);
        }
    return GEL_OK;
}

static void synth_profile(gel_derived *d, const gel_probe *p)
{
    for (int j = 0; j < d->np; j++)
        d->prof[j] = 1.0;
    for (int m = 0; m < d->nm; m++) {
        double w = m ? 2.0 : 1.0, re = w * p->h_re[m], im = w * p->h_im[m];
        const double *c = d->cs + (size_t)m * d->np, *s = d->sn + (size_t)m * d->np;
        for (int j = 0; j < d->np; j++)
            d->prof[j] += re * c[j] - im * s[j];
    }
}

/* h_x (order 1) or h_xx (order 2) at x; cos and sin of m k_1 x by the angle-addition
 * recurrence (nm terms, drift ~nm x 1e-16). */
static double profile_derivative(const gel_probe *p, double x, int order)
{
    double k1 = 2.0 * PI / p->Lambda, c1 = cos(k1 * x), s1 = sin(k1 * x), c = 1, s = 0, v = 0;
    for (int m = 1; m < p->nm; m++) {
        double cn = c * c1 - s * s1;
        s = s * c1 + c * s1;
        c = cn;
        double k = k1 * m, re = 2.0 * p->h_re[m], im = 2.0 * p->h_im[m];
        v += order == 1 ? -k * (re * s + im * c) : -k * k * (re * c - im * s);
    }
    return v;
}

/* The maximum of h over grid points [j0, j1), refined by Newton on h_x = 0 (kept within a
 * grid spacing of the grid's maximum). */
static double profile_argmax(const gel_derived *d, const gel_probe *p, int j0, int j1)
{
    int jm = j0;
    for (int j = j0; j < j1; j++)
        if (d->prof[j] > d->prof[jm])
            jm = j;
    double dx = p->Lambda / d->np, x0 = jm * dx, x = x0;
    for (int it = 0; it < 20; it++) {
        double h2 = profile_derivative(p, x, 2);
        if (!(h2 < 0))
            break;
        double step = profile_derivative(p, x, 1) / h2;
        x -= step;
        if (fabs(step) < 1e-12 * p->Lambda)
            break;
    }
    return fabs(x - x0) <= dx ? x : x0;
}

/* ---- one sample */

static void take_peak(double *h_peak, double *t_peak, const sample *a, const gel_probe *b)
{
    if (b->h > *h_peak) {
        *h_peak = b->h;
        *t_peak = b->t;
    }
    if (a && a->p.dhdt > 0 && b->dhdt <= 0) { /* dh/dt linear between the two samples */
        double dt = b->t - a->p.t, s = a->p.dhdt / (a->p.dhdt - b->dhdt);
        double h = a->p.h + 0.5 * a->p.dhdt * s * dt;
        if (h > *h_peak) {
            *h_peak = h;
            *t_peak = a->p.t + s * dt;
        }
    }
}

static double crossing(double ta, double va, double tb, double vb)
{
    return ta + (tb - ta) * va / (va - vb);
}

static void take_scalars(gel_derived *d, const gel_probe *p, const sample *a)
{
    derived_result *r = &d->r;
    if (!a) {
        r->h0 = p->h;
        r->b0 = p->bound_cu;
    }
    int seg = !isnan(d->event_t) && p->t >= d->event_t;
    if (!a || seg != d->seg) {
        d->seg = seg;
        r->n_segments = seg + 1;
        r->seg[seg] = (derived_segment){ .t_start = p->t, .h_start = p->h, .h_peak = p->h,
                                         .t_peak = p->t };
    }
    double t_peak = r->t_peak;
    take_peak(&r->h_peak, &r->t_peak, a, p);
    if (r->t_peak != t_peak)
        r->b_at_peak = p->bound_cu; /* at the sample: within DERIVED_DT of the peak */
    take_peak(&r->seg[seg].h_peak, &r->seg[seg].t_peak, a && a->p.t >= r->seg[seg].t_start ? a : NULL, p);
    for (int i = 0; a && i < DERIVED_RELEASE; i++) {
        double thr = (1.0 - RELEASED[i]) * r->b0;
        if (isnan(r->t_release[i]) && a->p.bound_cu > thr && p->bound_cu <= thr)
            r->t_release[i] = crossing(a->p.t, a->p.bound_cu - thr, p->t, p->bound_cu - thr);
    }
    if (!a || p->dhdt > r->strain_rate_max)
        r->strain_rate_max = p->dhdt; /* scaled in gel_derived_result */
    r->t_end = p->t;
    r->h_end = p->h;
}

/* Fits and the coarse loop read the grid samples only (evenly weighted). */
static void take_grid(gel_derived *d, const gel_probe *p, long k)
{
    derived_result *r = &d->r;
    double dh = p->h - r->h0;
    for (int q = 0; q < DERIVED_FITS; q++) {
        derived_fit *f = &r->fit[q];
        if (p->t < f->t_from - 1e-12 || p->t > f->t_to + 1e-12 || !(dh > 0))
            continue;
        lsq_add(&d->fit[q], p->t, log(dh));
        double loc = -dh / p->dhdt;
        f->tau_local_min = fmin(f->tau_local_min, loc);
        f->tau_local_max = fmax(f->tau_local_max, loc);
        f->samples++;
    }
    long every = lround(DERIVED_COARSE_DT / DERIVED_DT), shift = every / DERIVED_PHASES;
    for (int q = 0; q < DERIVED_PHASES; q++) {
        if (k % every != q * shift)
            continue;
        if (d->have_coarse[q])
            d->dw_phase[q] -= 0.5 * (d->coarse_p[q] + p->p_avg) * (p->h - d->coarse_h[q]);
        d->have_coarse[q] = 1;
        d->coarse_h[q] = p->h;
        d->coarse_p[q] = p->p_avg;
    }
}

static void take_flow_sign(gel_derived *d, const gel_probe *p)
{
    derived_result *r = &d->r;
    r->qz_max_abs = fmax(r->qz_max_abs, fabs(p->qz));
    if (!(fabs(p->qz) > QZ_FLOOR))
        return;
    int sign = p->qz > 0 ? 1 : -1;
    if (p->qz > r->qz_up_max) {
        r->qz_up_max = p->qz;
        r->t_flow_reversal = NAN; /* a new upward maximum: the reversal is after it */
    }
    if (!d->qz_sign)
        r->flow_first_sign = sign;
    if (d->qz_sign > 0 && sign < 0 && isnan(r->t_flow_reversal) && r->qz_up_max > 0)
        r->t_flow_reversal = crossing(d->qz_last_t, d->qz_last, p->t, p->qz);
    if (d->qz_sign && sign != d->qz_sign) {
        if (r->n_flow_signs < DERIVED_SIGNS)
            r->t_flow_sign[r->n_flow_signs] = crossing(d->qz_last_t, d->qz_last, p->t, p->qz);
        r->n_flow_signs++;
    }
    d->qz_sign = sign;
    d->qz_last_t = p->t;
    d->qz_last = p->qz;
}

static void take_film(gel_derived *d, const gel_probe *p, const sample *a, sample *now, long k)
{
    derived_result *r = &d->r;
    synth_profile(d, p);
    double lo = d->prof[0], hi = d->prof[0];
    for (int j = 1; j < d->np; j++)
        lo = fmin(lo, d->prof[j]), hi = fmax(hi, d->prof[j]);
    if (hi - lo > r->range_max) {
        r->range_max = hi - lo;
        r->t_range_max = p->t;
    }
    take_flow_sign(d, p);
    now->kappa = profile_derivative(p, 0.5 * p->Lambda, 2);
    d->kappa_was_negative |= now->kappa < -KAPPA_FLOOR;
    if (a && isnan(r->t_leave_centre) && d->kappa_was_negative && a->kappa < 0 && now->kappa >= 0)
        r->t_leave_centre = crossing(a->p.t, a->kappa, p->t, now->kappa);
    now->x_left = now->x_right = NAN;
    if (isnan(r->t_leave_centre))
        return;
    now->x_left = profile_argmax(d, p, 0, d->np / 2);
    now->x_right = profile_argmax(d, p, d->np / 2 + 1, d->np);
    if (k < 0)
        return;
    if (p->t >= FRONT_WINDOW[0] - 1e-12 && p->t <= FRONT_WINDOW[1] + 1e-12) {
        lsq_add(&d->front[0], p->t, now->x_left);
        lsq_add(&d->front[1], p->t, now->x_right);
    }
    for (int i = 0; i < 3; i++)
        if (k == lround(FRONT_TIMES[i] / DERIVED_DT))
            r->front_x_right_at[i] = now->x_right / p->Lambda;
}

static gel_status take(gel_derived *d, const gel_probe *p, long k, gel_error *err)
{
    const sample *a = d->have_prev ? &d->prev : NULL;
    sample now = { .p = *p };
    take_scalars(d, p, a);
    if (k >= 0)
        take_grid(d, p, k);
    if (p->nm > 0) {
        gel_status st = profile_tables(d, p, err);
        if (st != GEL_OK)
            return st;
        take_film(d, p, a, &now, k);
    }
    now.p.h_re = now.p.h_im = NULL; /* the probe's arrays change with the next one */
    d->prev = now;
    d->have_prev = 1;
    return GEL_OK;
}

/* -integral of p_avg dh over the step: the integrand is a cubic times a quadratic, which
 * three Gauss-Legendre points integrate exactly. */
static void take_work(gel_derived *d, double t0, double t1, gel_probe_fn eval, void *ctx)
{
    static const double x[3] = { -0.7745966692414834, 0.0, 0.7745966692414834 };
    static const double w[3] = { 5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0 };
    double half = 0.5 * (t1 - t0), sum = 0;
    for (int i = 0; i < 3; i++) {
        gel_probe p;
        eval(ctx, t0 + half * (1.0 + x[i]), &p);
        sum += w[i] * p.p_avg * p.dhdt;
    }
    d->r.dw -= half * sum;
}

gel_status gel_derived_step(gel_derived *d, double t0, double t1, gel_probe_fn eval, void *ctx,
                            gel_error *err)
{
    gel_probe p;
    gel_status st = GEL_OK;
    if (d->have_prev && t0 >= d->t_last)
        return GEL_OK;
    t1 = fmin(t1, d->t_last);
    if (t1 > t0)
        take_work(d, t0, t1, eval, ctx);
    long k = d->k_next;
    for (; st == GEL_OK && (double)k * DERIVED_DT <= t1; k++) {
        double t = (double)k * DERIVED_DT;
        eval(ctx, t, &p);
        st = take(d, &p, k, err);
    }
    d->k_next = k;
    if (st == GEL_OK && (double)(k - 1) * DERIVED_DT != t1 && t1 > t0) {
        eval(ctx, t1, &p);
        st = take(d, &p, -1, err);
    }
    return st;
}

void gel_derived_result(const gel_derived *d, derived_result *out)
{
    derived_result r = d->r;
    for (int q = 0; q < DERIVED_FITS; q++) {
        r.fit[q].tau = -1.0 / lsq_slope(&d->fit[q]);
        if (r.t_end > r.fit[q].t_from)
            r.fit[q].t_to = fmin(r.fit[q].t_to, r.t_end);
    }
    r.dw_coarse = d->dw_phase[0];
    r.dw_coarse_min = r.dw_coarse_max = d->dw_phase[0];
    for (int q = 1; q < DERIVED_PHASES; q++) {
        r.dw_coarse_min = fmin(r.dw_coarse_min, d->dw_phase[q]);
        r.dw_coarse_max = fmax(r.dw_coarse_max, d->dw_phase[q]);
    }
    for (int q = 0; q < r.n_segments; q++)
        r.seg[q].swelling = r.seg[q].h_peak - r.seg[q].h_start;
    r.dw_without_offset = r.dw - d->p_offset * (r.h_end - r.h0);
    double joules = SI_H_M * SI_PBAR_PA * SI_L_M * SI_L_M;
    r.dW_uJ = r.dw * joules * 1e6;
    r.power_mW_per_kg = r.dw * joules / (SI_DRY_MASS_KG * SI_CYCLE_TAU * SI_TAU_S) * 1e3;
    r.strain_peak = (r.h_peak - r.h0) / r.h0;
    /* a peak at t = 0 is no swelling yet: its mean rate is not reached (0/0 otherwise) */
    r.strain_rate_mean = r.t_peak > 0 ? r.strain_peak / (r.t_peak * SI_TAU_S) : NAN;
    r.strain_rate_max = r.strain_rate_max / r.h0 / SI_TAU_S;
    r.front_speed_left = lsq_slope(&d->front[0]);
    r.front_speed_right = lsq_slope(&d->front[1]);
    if (d->dim != 2) {
        r.range_max = r.t_range_max = NAN;
        r.front_speed_left = r.front_speed_right = NAN;
    }
    *out = r;
}
