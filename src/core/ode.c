#include "ode_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define METHOD_ROW(id, name_, adaptive_, needs_, work_, advance_, attempt_, tableau_, hist_) \
    [id] = { .name = name_, .adaptive = adaptive_, .needs = needs_, .work = work_,          \
             .advance = advance_, .attempt = attempt_, .tableau = tableau_, .history = hist_ },
static const ode_method_desc methods[ODE_METHOD_COUNT] = { ODE_METHODS(METHOD_ROW) };
#undef METHOD_ROW

#define HISTORY_FITS(id, name_, adaptive_, needs_, work_, advance_, attempt_, tableau_, hist_) \
    _Static_assert(hist_ <= ODE_HISTORY_MAX, name_ ": more history than ode_integrator holds");
ODE_METHODS(HISTORY_FITS)
#undef HISTORY_FITS

static const ode_method_desc *method_desc(int method)
{
    return method >= 0 && method < ODE_METHOD_COUNT ? &methods[method] : NULL;
}

ode_opts ode_opts_from(const gel_solver_opts *o)
{
    return (ode_opts){ .rtol = o->rtol, .atol = o->atol, .dt_init = o->dt_init,
                       .dt_max = o->dt_max, .dt_min = o->dt_min, .fixed_dt = o->fixed_dt,
                       .method = o->method };
}

static const double NEWTON_KAPPA = 0.1; /* Newton stops at this fraction of the tolerance */

static double *vec(int n) { return calloc((size_t)n, sizeof(double)); }

/* Every vector an integrator may hold, with the work flag that asks for it (0: always). */
#define ALL_VECTORS(it)                                                                       \
    { { &it->y, 0 }, { &it->Y, 0 }, { &it->y_old, 0 }, { &it->f_old, 0 }, { &it->k[0], 0 },   \
      { &it->k[ESDIRK_STAGES - 1], 0 }, { &it->z, ODE_WORK_NEWTON },                          \
      { &it->delta, ODE_WORK_NEWTON }, { &it->resid, ODE_WORK_NEWTON },                       \
      { &it->mz, ODE_WORK_NEWTON }, { &it->k[1], ODE_WORK_STAGE },                            \
      { &it->k[2], ODE_WORK_STAGE2 }, { &it->err, ODE_WORK_ERROR } }
typedef struct {
    double **v;
    unsigned work;
} work_vector;

/* What the method needs from the problem and the options. */
static gel_status check_method(const ode_problem *p, const ode_opts *o, gel_error *err)
{
    const ode_method_desc *m = method_desc(o->method);
    if (!m)
        return gel_fail(err, GEL_EINVAL, NAN, "solver.method = %d is not a method", o->method);
    if ((m->needs & ODE_NEEDS_SPLIT) &&
        (!p->rhs_part || !p->lin_transport.setup || !p->lin_transport.solve))
        return gel_fail(err, GEL_EINVAL, NAN,
                        "solver.method = %s needs a problem split into transport and reactions",
                        m->name);
    if ((m->needs & ODE_NEEDS_REACT_STEP) && !p->react_advance)
        return gel_fail(err, GEL_EINVAL, NAN,
                        "solver.method = %s needs the model's point-wise reaction step", m->name);
    if ((m->needs & ODE_NEEDS_IDENTITY_MASS) && p->mass)
        return gel_fail(err, GEL_EINVAL, NAN,
                        "solver.method = %s needs M = I (this problem has algebraic rows)",
                        m->name);
    if (!m->adaptive && !(o->fixed_dt > 0))
        return gel_fail(err, GEL_EINVAL, NAN, "solver.method = %s needs solver.fixed_dt > 0",
                        m->name);
    return GEL_OK;
}

gel_status ode_create(const ode_problem *p, const ode_opts *o, gel_stats *stats,
                      ode_integrator **out, gel_error *err)
{
    *out = NULL;
    gel_status st = check_method(p, o, err);
    if (st != GEL_OK)
        return st;
    ode_integrator *it = calloc(1, sizeof *it);
    if (!it)
        return gel_fail(err, GEL_ENOMEM, NAN, "integrator: out of memory");
    it->prob = *p;
    it->opts = *o;
    it->method = method_desc(o->method);
    it->stats = stats;
    it->guess_floor = INFINITY;
    int ok = 1;
    work_vector all[] = ALL_VECTORS(it);
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
        if ((all[i].work & it->method->work) == all[i].work)
            ok &= (*all[i].v = vec(p->n)) != NULL;
    for (int j = 0; j < it->method->history; j++)
        ok &= (it->hist[j] = vec(p->n)) != NULL;
    ok &= (it->block_norm = vec(p->norm_blocks > 1 ? p->norm_blocks : 1)) != NULL;
    if (!ok) {
        ode_free(&it);
        return gel_fail(err, GEL_ENOMEM, NAN, "integrator: out of memory");
    }
    *out = it;
    return GEL_OK;
}

void ode_free(ode_integrator **pit)
{
    ode_integrator *it = *pit;
    if (!it)
        return;
    work_vector all[] = ALL_VECTORS(it);
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
        free(*all[i].v);
    for (int j = 0; j < ODE_HISTORY_MAX; j++)
        free(it->hist[j]);
    free(it->block_norm);
    free(it);
    *pit = NULL;
}

gel_status ode_eval(ode_integrator *it, int part, const double *y, double *f)
{
    it->stats->rhs_evals++;
    it->cb_err.msg[0] = '\0'; /* a callback that fails without a reason gets its status's */
    if (part == ODE_PART_ALL)
        return it->prob.rhs(it->prob.ctx, y, f, &it->cb_err);
    return it->prob.rhs_part(it->prob.ctx, (ode_part)part, y, f, &it->cb_err);
}

gel_status ode_callback_error(const ode_integrator *it, gel_status st, gel_status retry_code,
                              gel_error *err)
{
    gel_status code = st == GEL_RETRY ? retry_code : st;
    const char *why = it->cb_err.msg[0] ? it->cb_err.msg : gel_status_name(st);
    if (st != GEL_RETRY)
        return gel_fail(err, code, it->t, "%s", why);
    if (code == GEL_ESTEP)
        return gel_fail(err, code, it->t, "%s: the model asks for a smaller step than "
                        "solver.fixed_dt = %.3g", why, it->opts.fixed_dt);
    return gel_fail(err, code, it->t, "%s, at a state already accepted", why);
}

/* Weighted RMS norm over one block of components, weights from the larger of two states.
 * The mask and the max are kept out of the libm call and the loop's branches: this norm
 * runs once per Newton iteration, a visible share of a column run. A NaN in a state gives a
 * NaN norm. */
static double block_wrms(const ode_integrator *it, int lo, int hi, const double *v,
                         const double *y1, const double *y2)
{
    double s = 0, atol = it->opts.atol, rtol = it->opts.rtol;
    const unsigned char *mask = it->prob.norm_mask;
    for (int i = lo; i < hi; i++) {
        double a1 = fabs(y1[i]), a2 = fabs(y2[i]);
        double w = v[i] / (atol + rtol * (a2 > a1 ? a2 : a1));
        s += mask && !mask[i] ? 0.0 : w * w;
    }
    return sqrt(s / (hi - lo));
}

/* The largest block norm: blocks (Fourier modes) that are nearly zero must not dilute the
 * error of the ones that carry the solution. */
double ode_wrms(const ode_integrator *it, const double *v, const double *y1, const double *y2)
{
    int blocks = it->prob.norm_blocks > 1 ? it->prob.norm_blocks : 1, size = it->prob.n / blocks;
    int nt = blocks > 1 ? ode_threads(it) : 1;
    double worst = 0, *norm = it->block_norm;
    /* the blocks' norms (over the threads), then their largest in order */
    ODE_FOR(nt, b, blocks, norm[b] = block_wrms(it, b * size, (b + 1) * size, v, y1, y2));
    for (int b = 0; b < blocks; b++)
        worst = fmax(worst, norm[b]);
    return worst;
}

double ode_error_norm(const ode_integrator *it, const double *e, const double *y1, const double *y2)
{
    double norm = ode_wrms(it, e, y1, y2);
    if (!it->prob.output_error || isnan(norm)) /* fmax would drop a NaN */
        return norm;
    return fmax(norm, it->prob.output_error(it->prob.ctx, e, y1, y2, it->opts.rtol, it->opts.atol));
}

/* The first step: fixed_dt, else dt_init, else an estimate from the state's scale and
 * rate. A dt_init above the estimate is a guess that may be too bold: the step that fails
 * with it is retried smaller, down to the estimate (guess_floor). */
static double initial_step(ode_integrator *it)
{
    it->guess_floor = INFINITY;
    if (it->opts.fixed_dt > 0)
        return it->opts.fixed_dt;
    double d0 = ode_wrms(it, it->y, it->y, it->y), d1 = ode_wrms(it, it->k[0], it->y, it->y);
    double dt = (d0 > 1e-5 && d1 > 1e-5) ? 0.01 * d0 / d1 : 1e-6;
    dt = fmin(dt, 1e-3); /* no error history yet: a small first step costs little */
    if (!(it->opts.dt_init > 0))
        return dt;
    it->guess_floor = dt;
    return it->opts.dt_init;
}

void ode_restart(ode_integrator *it, const double *y, double t)
{
    memcpy(it->y, y, sizeof(double) * (size_t)it->prob.n);
    it->t = it->t_old = t;
    memcpy(it->y_old, y, sizeof(double) * (size_t)it->prob.n);
    it->fsal = 0;
    it->have_jac = 0;
    it->gdt_factored = 0;
    it->eta = 1.0;
    /* A failure leaves fsal unset: the next step evaluates again and reports it. */
    it->fsal = ode_eval(it, ODE_PART_ALL, it->y, it->k[0]) == GEL_OK;
    it->dt = initial_step(it);
    memcpy(it->f_old, it->k[0], sizeof(double) * (size_t)it->prob.n);
}

void ode_set_opts(ode_integrator *it, const ode_opts *o)
{
    int method = it->opts.method;
    it->opts = *o;
    it->opts.method = method;
    if (o->fixed_dt > 0)
        it->dt = o->fixed_dt;
}

/* M x into out (a copy when M = I). */
static gel_status apply_mass(ode_integrator *it, const double *x, double *out)
{
    if (it->prob.mass)
        return it->prob.mass(it->prob.ctx, x, out, &it->cb_err);
    memcpy(out, x, sizeof(double) * (size_t)it->prob.n);
    return GEL_OK;
}

/* The Newton correction's right-hand side -(M (Y - z) - gdt f(Y) - ex), f(Y) in resid. */
static gel_status newton_residual(ode_integrator *it, const ode_newton_sys *ns, double gdt)
{
    int n = it->prob.n, nt = ode_threads(it);
    double *d = it->delta;
    const double *Y = it->Y, *z = it->z, *mz = it->mz, *f = it->resid, *ex = ns->ex;
    ODE_FOR(nt, i, n, d[i] = Y[i] - z[i]);
    gel_status st = apply_mass(it, it->delta, it->mz);
    if (st != GEL_OK)
        return st;
    if (ex)
        ODE_FOR(nt, i, n, d[i] = -(mz[i] - gdt * f[i] - ex[i]));
    else
        ODE_FOR(nt, i, n, d[i] = -(mz[i] - gdt * f[i]));
    return GEL_OK;
}

/* f(Y) and the Newton correction's right-hand side; a callback's fatal failure goes to err
 * with the time, GEL_RETRY stays for the caller. */
static gel_status newton_rhs(ode_integrator *it, const ode_newton_sys *ns, double gdt,
                             gel_error *err)
{
    gel_status st = ode_eval(it, ns->part, it->Y, it->resid);
    if (st == GEL_OK)
        st = newton_residual(it, ns, gdt);
    return st < 0 ? ode_callback_error(it, st, st, err) : st;
}

/* Newton for M (Y - z) - gdt f(Y) - ex = 0, starting from it->Y: simplified (the matrix as
 * set up, which may lag gdt by up to 30 %: ESDIRK) or full (J at every iterate). */
int ode_newton(ode_integrator *it, const ode_newton_sys *ns, double gdt, gel_error *err,
               gel_status *st)
{
    int n = it->prob.n;
    double prev = 0, eta = fmax(it->eta, 1e-10);
    double kappa = ns->kappa > 0 ? ns->kappa : NEWTON_KAPPA;
    eta = pow(eta, 0.8);
    for (int m = 0; m < ns->max_iters; m++) {
        if (ns->full && m > 0 &&
            (*st = ns->lin->setup(ns->lin->ctx, it->Y, 1, gdt, it->stats, err)) != GEL_OK)
            return 0;
        if ((*st = newton_rhs(it, ns, gdt, err)) != GEL_OK)
            return 0;
        *st = ns->lin->solve(ns->lin->ctx, it->Y, gdt, it->delta, it->stats, err);
        if (*st != GEL_OK)
            return 0;
        it->stats->newton_iters++;
        double *Y = it->Y;
        const double *d = it->delta;
        ODE_FOR(ode_threads(it), i, n, Y[i] += d[i]);
        double dn = ode_wrms(it, it->delta, it->Y, it->y);
        if (!isfinite(dn))
            return 0;
        if (m > 0) {
            double theta = dn / prev;
            if (theta >= 0.9)
                return 0;
            eta = theta / (1.0 - theta);
        }
        if (eta * dn <= kappa || dn == 0.0) {
            it->eta = eta;
            if (m + 1 > it->max_iters)
                it->max_iters = m + 1;
            return 1;
        }
        prev = dn;
    }
    return 0;
}

void ode_accept(ode_integrator *it, double dt)
{
    int n = it->prob.n;
    it->t_old = it->t;
    memcpy(it->y_old, it->y, sizeof(double) * (size_t)n);
    memcpy(it->f_old, it->k[0], sizeof(double) * (size_t)n);
    it->t += dt;
    memcpy(it->y, it->Y, sizeof(double) * (size_t)n);
    memcpy(it->k[0], it->k[ESDIRK_STAGES - 1], sizeof(double) * (size_t)n);
    it->fsal = 1;
    it->jac_age++;
    it->stats->steps++;
    it->stats->dt = dt;
}

double ode_clamp_step(const ode_integrator *it, double dt)
{
    return it->opts.dt_max > 0 ? fmin(dt, it->opts.dt_max) : dt;
}

/* A fixed-step method's step: the size of solver.fixed_dt, clipped to t_stop. */
gel_status ode_fixed_step(ode_integrator *it, double t_stop, gel_error *err)
{
    if (!(it->opts.fixed_dt > 0))
        return gel_fail(err, GEL_EINVAL, it->t, "solver.method = %s needs solver.fixed_dt > 0",
                        it->method->name);
    gel_status st = ode_start_derivative(it, err);
    if (st != GEL_OK)
        return st;
    double dt = fmin(ode_clamp_step(it, it->dt), t_stop - it->t);
    it->max_iters = 0;
    st = it->method->attempt(it, dt, err);
    if (st != GEL_OK)
        return st;
    ode_accept(it, dt);
    return GEL_OK;
}

gel_status ode_start_derivative(ode_integrator *it, gel_error *err)
{
    if (it->fsal)
        return GEL_OK;
    gel_status st = ode_eval(it, ODE_PART_ALL, it->y, it->k[0]);
    if (st != GEL_OK)
        return ode_callback_error(it, st, GEL_EDOMAIN, err);
    it->fsal = 1;
    return GEL_OK;
}

/* The check asked for a smaller step: back to the start of the last one, which becomes a
 * step of length zero (no dense output, no history for BDF2 or the predictor). */
static gel_status take_back(ode_integrator *it, gel_error *err)
{
    double dt = it->t - it->t_old;
    snprintf(it->cb_err.msg, sizeof it->cb_err.msg, "%s", err ? err->msg : "the model's check");
    if (it->opts.fixed_dt > 0 || 0.25 * dt < it->opts.dt_min)
        return gel_fail(err, GEL_ESTEP, it->t_old, "%s: the model asks for a step below %.3g",
                        it->cb_err.msg, it->opts.fixed_dt > 0 ? dt : it->opts.dt_min);
    int n = it->prob.n;
    it->t = it->t_old;
    memcpy(it->y, it->y_old, sizeof(double) * (size_t)n);
    memcpy(it->k[0], it->f_old, sizeof(double) * (size_t)n);
    it->stats->steps--;
    it->stats->newton_fails++;
    it->dt = 0.25 * dt;
    return GEL_OK;
}

/* A GEL_RETRY the method passed on (react_advance's, inside a fixed step) as an error. */
static gel_status no_retry(ode_integrator *it, gel_status st, gel_error *err)
{
    if (st <= 0)
        return st;
    snprintf(it->cb_err.msg, sizeof it->cb_err.msg, "%s", err ? err->msg : "the model");
    return ode_callback_error(it, st, GEL_ESTEP, err);
}

void ode_set_step_times(ode_integrator *it, const double *t, size_t n)
{
    it->frozen = t;
    it->n_frozen = t ? n : 0;
    it->frozen_next = 0;
}

gel_status ode_step(ode_integrator *it, double t_stop, gel_error *err)
{
    for (;;) {
        gel_status st = it->method->advance(it, t_stop, err);
        if (st != GEL_OK || !it->prob.check)
            return no_retry(it, st, err);
        st = it->prob.check(it->prob.ctx, it->t, it->y, err);
        if (st != GEL_RETRY)
            return st;
        if ((st = take_back(it, err)) != GEL_OK)
            return st;
    }
}

/* ---- getters */

double ode_get_time(const ode_integrator *it) { return it->t; }
const double *ode_get_state(const ode_integrator *it) { return it->y; }
const double *ode_get_derivative(const ode_integrator *it) { return it->k[0]; }
const gel_stats *ode_get_stats(const ode_integrator *it) { return it->stats; }
ode_method ode_get_method(const ode_integrator *it) { return (ode_method)it->opts.method; }

ode_step_points ode_get_last_step(const ode_integrator *it)
{
    return (ode_step_points){ .t_old = it->t_old, .t = it->t, .y_old = it->y_old,
                              .f_old = it->f_old, .y = it->y, .f = it->k[0] };
}

/* ---- dense output */

void ode_hermite_weights(const ode_integrator *it, double t_out, double w[4])
{
    double h = it->t - it->t_old;
    if (h <= 0 || t_out >= it->t) {
        w[0] = w[1] = w[3] = 0;
        w[2] = 1;
        return;
    }
    double s = (t_out - it->t_old) / h, s2 = s * s, s3 = s2 * s;
    w[0] = 2 * s3 - 3 * s2 + 1;
    w[1] = h * (s3 - 2 * s2 + s);
    w[2] = -2 * s3 + 3 * s2;
    w[3] = h * (s3 - s2);
}

void ode_interpolate(const ode_integrator *it, double t_out, double *y_out)
{
    double w[4];
    ode_hermite_weights(it, t_out, w);
    const double *y0 = it->y_old, *f0 = it->f_old, *y1 = it->y, *f1 = it->k[0];
    ODE_FOR(ode_threads(it), i, it->prob.n,
            y_out[i] = w[0] * y0[i] + w[1] * f0[i] + w[2] * y1[i] + w[3] * f1[i]);
}

double ode_interpolate_component(const ode_integrator *it, double t_out, int i)
{
    double w[4];
    ode_hermite_weights(it, t_out, w);
    return w[0] * it->y_old[i] + w[1] * it->f_old[i] + w[2] * it->y[i] + w[3] * it->k[0][i];
}

void ode_hermite_derivative_weights(const ode_integrator *it, double t_out, double w[4])
{
    double h = it->t - it->t_old;
    if (h <= 0) { /* just after a restart: the stored derivative */
        w[0] = w[1] = w[2] = 0;
        w[3] = 1;
        return;
    }
    double s = fmin(fmax((t_out - it->t_old) / h, 0.0), 1.0);
    w[0] = (6 * s * s - 6 * s) / h;
    w[1] = 3 * s * s - 4 * s + 1;
    w[2] = -w[0];
    w[3] = 3 * s * s - 2 * s;
}

void ode_interpolate_derivative(const ode_integrator *it, double t_out, double *dy)
{
    double h = it->t - it->t_old;
    int n = it->prob.n;
    if (h <= 0) {
        memcpy(dy, it->k[0], sizeof(double) * (size_t)n);
        return;
    }
    double w[4];
    ode_hermite_derivative_weights(it, t_out, w);
    for (int i = 0; i < n; i++)
        dy[i] = w[0] * it->y_old[i] + w[1] * it->f_old[i] + w[2] * it->y[i] + w[3] * it->k[0][i];
}

/* ---- snapshots: the last step's end points, then the method's older history */

enum { SNAP_SCALARS = 6, SNAP_VECTORS = 4 };

size_t ode_snapshot_size(const ode_integrator *it)
{
    return SNAP_SCALARS + (SNAP_VECTORS + (size_t)it->method->history) * (size_t)it->prob.n;
}

void ode_snapshot_save(ode_integrator *it, double *buf)
{
    size_t n = (size_t)it->prob.n;
    buf[0] = it->t;
    buf[1] = it->dt;
    buf[2] = it->t_old;
    buf[3] = it->eta;
    buf[4] = it->max_iters;
    buf[5] = it->fsal;
    memcpy(buf + SNAP_SCALARS, it->y, sizeof(double) * n);
    memcpy(buf + SNAP_SCALARS + n, it->y_old, sizeof(double) * n);
    memcpy(buf + SNAP_SCALARS + 2 * n, it->f_old, sizeof(double) * n);
    memcpy(buf + SNAP_SCALARS + 3 * n, it->k[0], sizeof(double) * n);
    double *hist = buf + SNAP_SCALARS + SNAP_VECTORS * n;
    for (int j = 0; j < it->method->history; j++)
        memcpy(hist + (size_t)j * n, it->hist[j], sizeof(double) * n);
    it->have_jac = 0;
    it->gdt_factored = 0;
}

void ode_snapshot_load(ode_integrator *it, const double *buf)
{
    size_t n = (size_t)it->prob.n;
    it->t = buf[0];
    it->dt = buf[1];  /* a step the run chose, no guess: failed solves end the run */
    it->guess_floor = INFINITY;
    it->t_old = buf[2];
    it->eta = buf[3];
    it->max_iters = (int)buf[4];
    it->fsal = (int)buf[5];
    memcpy(it->y, buf + SNAP_SCALARS, sizeof(double) * n);
    memcpy(it->y_old, buf + SNAP_SCALARS + n, sizeof(double) * n);
    memcpy(it->f_old, buf + SNAP_SCALARS + 2 * n, sizeof(double) * n);
    memcpy(it->k[0], buf + SNAP_SCALARS + 3 * n, sizeof(double) * n);
    const double *hist = buf + SNAP_SCALARS + SNAP_VECTORS * n;
    for (int j = 0; j < it->method->history; j++)
        memcpy(it->hist[j], hist + (size_t)j * n, sizeof(double) * n);
    it->have_jac = 0;
    it->gdt_factored = 0;
}
