/* Every solver.method on a small stiff problem built here, against a tight ESDIRK solution:
 * a 1D reaction-diffusion pair u' = D u_xx + R, v' = -R with R = -r u (1 - v) + s v
 * (Neumann ends), as an ODE and as an index-1 DAE that carries p = u v as an algebraic
 * unknown (0 = u v - p, R = -r (u - p) + s v: the same u, v). v starts at the reactions'
 * equilibrium with u: a fast initial layer would keep every order pre-asymptotic at these
 * steps (the reactions stay stiff in the Jacobian). Checks the measured order of
 * each method, that forward Euler beyond its stability limit fails with the time, that
 * Crank-Nicolson keeps a very stiff decay oscillating undamped while the L-stable methods
 * damp it, that methods refuse problems they cannot solve, and that a BDF2 snapshot resumes
 * exactly. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ode.h"
#include "react_point.h"
#include "support.h"

enum { NP = 16, NMAX = 3 * NP };
static const double DIFF = 1.0, R_RATE = 20.0, S_RATE = 5.0, T_END = 0.4;

typedef struct rd rd;
typedef struct {
    rd *p;
    int transport; /* 1: the matrix of the transport part only */
    double A[NMAX * NMAX], work[NMAX * NMAX];
} dense_lin;

struct rd {
    int dae, n;
    dense_lin full, transport;
};

static int iu(int i) { return i; }
static int iv(int i) { return NP + i; }
static int ip(int i) { return 2 * NP + i; }

static double lap(const double *y, int i)
{
    double l = i > 0 ? y[iu(i - 1)] : y[iu(i)], r = i + 1 < NP ? y[iu(i + 1)] : y[iu(i)];
    return DIFF * (l - 2 * y[iu(i)] + r) * NP * NP;
}

static double rate(const rd *p, const double *y, int i)
{
    double u = y[iu(i)], v = y[iv(i)], uv = p->dae ? y[ip(i)] : u * v;
    return -R_RATE * (u - uv) + S_RATE * v;
}

/* part < 0: all of f; else an ode_part. Algebraic rows belong to the transport. */
static void eval(const rd *p, int part, const double *y, double *f)
{
    memset(f, 0, sizeof(double) * (size_t)p->n);
    for (int i = 0; i < NP; i++) {
        double R = part == ODE_PART_TRANSPORT ? 0 : rate(p, y, i);
        f[iu(i)] = (part == ODE_PART_REACTION ? 0 : lap(y, i)) + R;
        f[iv(i)] = -R;
        if (p->dae)
            f[ip(i)] = y[iu(i)] * y[iv(i)] - y[ip(i)];
    }
}

static gel_status rhs(void *ctx, const double *y, double *f, gel_error *err)
{
    (void)err;
    eval(ctx, -1, y, f);
    return GEL_OK;
}

static gel_status rhs_part(void *ctx, ode_part part, const double *y, double *f, gel_error *err)
{
    (void)err;
    eval(ctx, (int)part, y, f);
    return GEL_OK;
}

static gel_status mass(void *ctx, const double *x, double *Mx, gel_error *err)
{
    (void)err;
    const rd *p = ctx;
    for (int i = 0; i < p->n; i++)
        Mx[i] = i < 2 * NP ? x[i] : 0;
    return GEL_OK;
}

/* J of the part by columns: the derivatives are simple enough to write down. */
static void jacobian(const rd *p, int transport, const double *y, double *J)
{
    int n = p->n;
    memset(J, 0, sizeof(double) * (size_t)(n * n));
    for (int i = 0; i < NP; i++) {
        double h2 = DIFF * NP * NP;
        J[iu(i) * n + iu(i)] -= h2 * ((i > 0) + (i + 1 < NP));
        if (i > 0)
            J[iu(i) * n + iu(i - 1)] += h2;
        if (i + 1 < NP)
            J[iu(i) * n + iu(i + 1)] += h2;
        if (p->dae) {
            J[ip(i) * n + iu(i)] = y[iv(i)], J[ip(i) * n + iv(i)] = y[iu(i)], J[ip(i) * n + ip(i)] = -1;
        }
        if (transport)
            continue;
        double du = p->dae ? -R_RATE : -R_RATE * (1 - y[iv(i)]);
        double dv = p->dae ? S_RATE : R_RATE * y[iu(i)] + S_RATE;
        J[iu(i) * n + iu(i)] += du, J[iu(i) * n + iv(i)] += dv;
        J[iv(i) * n + iu(i)] -= du, J[iv(i) * n + iv(i)] -= dv;
        if (p->dae)
            J[iu(i) * n + ip(i)] += R_RATE, J[iv(i) * n + ip(i)] -= R_RATE;
    }
}

static gel_status setup(void *ctx, const double *y, int new_jac, double gdt, gel_stats *st,
                        gel_error *err)
{
    (void)new_jac, (void)err;
    dense_lin *l = ctx;
    int n = l->p->n;
    jacobian(l->p, l->transport, y, l->A);
    for (int i = 0; i < n * n; i++)
        l->A[i] *= -gdt;
    for (int i = 0; i < n; i++)
        l->A[i * n + i] += l->p->dae && i >= 2 * NP ? 0 : 1;
    st->factorizations++;
    return GEL_OK;
}

static gel_status solve(void *ctx, const double *Y, double gdt, double *b, gel_stats *st,
                        gel_error *err)
{
    (void)Y, (void)gdt, (void)err;
    dense_lin *l = ctx;
    memcpy(l->work, l->A, sizeof(double) * (size_t)(l->p->n * l->p->n));
    dense_solve(l->work, b, l->p->n);
    st->solves++;
    return GEL_OK;
}

/* The reactions at one point as a chemistry, for react_point in the Strang step. */
static void point_rate(const gel_chemistry *ch, const gel_model *m, const double *v, double *R,
                       double *dR)
{
    (void)ch, (void)m;
    double Ru = -R_RATE * v[0] * (1 - v[1]) + S_RATE * v[1];
    R[0] = Ru, R[1] = -Ru;
    if (dR) {
        dR[0] = -R_RATE * (1 - v[1]), dR[1] = R_RATE * v[0] + S_RATE;
        dR[2] = -dR[0], dR[3] = -dR[1];
    }
}

static const gel_chemistry point_chem = { .n = 2, .n_mobile = 1, .react = point_rate };

static gel_status react_advance(void *ctx, double *y, double dt, gel_error *err)
{
    (void)ctx;
    gel_model m = { 0 };
    const react_point_opts o = { .rtol = 1e-11, .atol = 1e-13, .max_substeps = 10000 };
    for (int i = 0; i < NP; i++) {
        double v[2] = { y[iu(i)], y[iv(i)] };
        gel_status st = react_point_advance(&point_chem, &m, v, dt, &o, err);
        if (st != GEL_OK)
            return st;
        y[iu(i)] = v[0], y[iv(i)] = v[1];
    }
    return GEL_OK;
}

static ode_problem problem(rd *p, int dae)
{
    p->dae = dae;
    p->n = dae ? 3 * NP : 2 * NP;
    p->full = (dense_lin){ .p = p, .transport = 0 };
    p->transport = (dense_lin){ .p = p, .transport = 1 };
    return (ode_problem){
        .n = p->n, .ctx = p, .rhs = rhs, .mass = dae ? mass : NULL,
        .lin = { .ctx = &p->full, .setup = setup, .solve = solve },
        .rhs_part = dae ? NULL : rhs_part,
        .lin_transport = { .ctx = &p->transport, .setup = setup, .solve = solve },
        .react_advance = dae ? NULL : react_advance,
    };
}

static void initial(int dae, double *y)
{
    for (int i = 0; i < NP; i++) {
        double x = (i + 0.5) / NP;
        y[iu(i)] = 0.5 + 0.4 * cos(3.14159265358979 * x);
        y[iv(i)] = R_RATE * y[iu(i)] / (R_RATE * y[iu(i)] + S_RATE); /* R = 0: no fast start */
        if (dae)
            y[ip(i)] = y[iu(i)] * y[iv(i)];
    }
}

static ode_opts opts(int method, double fixed_dt)
{
    return (ode_opts){ .rtol = 1e-10, .atol = 1e-12, .dt_min = 1e-14, .fixed_dt = fixed_dt,
                       .method = method };
}

/* Runs to T_END (dt = 0: adaptive ESDIRK); y gets the state there. */
static gel_status run(int method, int dae, double dt, double *y, gel_error *err)
{
    rd p;
    gel_stats stats = { 0 };
    ode_problem pr = problem(&p, dae);
    ode_opts o = opts(method, dt);
    ode_integrator *it;
    gel_status st = ode_create(&pr, &o, &stats, &it, err);
    if (st != GEL_OK)
        return st;
    initial(dae, y);
    ode_restart(it, y, 0.0);
    while (st == GEL_OK && ode_get_time(it) < T_END * (1 - 1e-14))
        st = ode_step(it, T_END, err);
    memcpy(y, ode_get_state(it), sizeof(double) * (size_t)p.n);
    ode_free(&it);
    return st;
}

static double max_diff(const double *a, const double *b, int n)
{
    double d = 0;
    for (int i = 0; i < n; i++)
        d = fmax(d, fabs(a[i] - b[i]));
    return d;
}

/* The order from the errors at T_END / steps and T_END / (2 steps), against ref. */
static void check_order(int method, int dae, int steps, double lo, double hi, const double *ref)
{
    double y1[NMAX], y2[NMAX], e[2];
    gel_error err = { 0 };
    for (int k = 0; k < 2; k++) {
        double *y = k ? y2 : y1;
        if (run(method, dae, T_END / (steps << k), y, &err) != GEL_OK) {
            check(0, err.msg, err.t, "no failure");
            return;
        }
        e[k] = max_diff(y, ref, 2 * NP);
    }
    double order = log2(e[0] / e[1]);
    char what[96];
    snprintf(what, sizeof what, "%s%s: order (errors %.2e, %.2e)", ode_method_name(method),
             dae ? " on the DAE" : "", e[0], e[1]);
    check(order > lo && order < hi, what, order, "near the method's order");
    printf("%s %.2f\n", what, order);
}

static void check_orders(void)
{
    double ref[NMAX], ref_dae[NMAX];
    gel_error err = { 0 };
    if (!check(run(ODE_ESDIRK32, 0, 0, ref, &err) == GEL_OK, "reference run", err.t, "ok") ||
        !check(run(ODE_ESDIRK32, 1, 0, ref_dae, &err) == GEL_OK, "DAE reference run", err.t, "ok"))
        return;
    check(max_diff(ref, ref_dae, 2 * NP) < 1e-8, "ODE and DAE references agree",
          max_diff(ref, ref_dae, 2 * NP), "< 1e-8");
    check_order(ODE_BDF1, 0, 20, 0.8, 1.3, ref);
    check_order(ODE_BDF2, 0, 20, 1.8, 2.4, ref);
    check_order(ODE_CN, 0, 20, 1.8, 2.4, ref);
    check_order(ODE_IMEX, 0, 20, 1.8, 2.4, ref);
    check_order(ODE_STRANG, 0, 20, 1.8, 2.4, ref);
    check_order(ODE_EULER, 0, 400, 0.8, 1.3, ref);
    check_order(ODE_ESDIRK32, 0, 40, 2.6, 3.6, ref);
    check_order(ODE_BDF1, 1, 20, 0.8, 1.3, ref);
    check_order(ODE_BDF2, 1, 20, 1.8, 2.4, ref);
    check_order(ODE_CN, 1, 20, 1.8, 2.4, ref);
    check_order(ODE_ESDIRK32, 1, 40, 2.6, 3.6, ref);
}

/* 4 D NP^2 = 1024 is the largest diffusion eigenvalue: dt = 3e-3 is beyond 2/1024. */
static void check_euler_blowup(void)
{
    double y[NMAX];
    gel_error err = { 0 };
    gel_status st = run(ODE_EULER, 0, 3e-3, y, &err);
    check(st == GEL_ENAN, "forward Euler beyond 2/|lambda|: status GEL_ENAN", st, "-6");
    check(st != GEL_OK && err.t > 0 && err.t < T_END, "... with the time of the blow-up", err.t,
          "in (0, T)");
    check(run(ODE_EULER, 0, 1.5e-3, y, &err) == GEL_OK, "forward Euler within the limit runs",
          0, "ok");
}

/* y' = -1e4 y with dt = 0.01 (z = -100): CN's factor (1 + z/2)/(1 - z/2) = -0.96. */
typedef struct { double lambda, a; } decay;
static gel_status decay_rhs(void *ctx, const double *y, double *f, gel_error *err)
{
    (void)err;
    f[0] = -((decay *)ctx)->lambda * y[0];
    return GEL_OK;
}
static gel_status decay_setup(void *ctx, const double *y, int nj, double gdt, gel_stats *st, gel_error *e)
{
    (void)y, (void)nj, (void)st, (void)e;
    decay *d = ctx;
    d->a = 1 + gdt * d->lambda;
    return GEL_OK;
}
static gel_status decay_solve(void *ctx, const double *Y, double gdt, double *b, gel_stats *st,
                              gel_error *e)
{
    (void)Y, (void)gdt, (void)st, (void)e;
    b[0] /= ((decay *)ctx)->a;
    return GEL_OK;
}

/* The ratio y_20 / y_0 and whether every step flipped the sign with |ratio| > 0.9. */
static double decay_run(int method, int *undamped_flips)
{
    decay d = { .lambda = 1e4 };
    gel_stats stats = { 0 };
    gel_error err = { 0 };
    ode_problem p = { .n = 1, .ctx = &d, .rhs = decay_rhs,
                      .lin = { .ctx = &d, .setup = decay_setup, .solve = decay_solve } };
    ode_opts o = opts(method, 0.01);
    o.rtol = 1e-3, o.atol = 1e-6;
    ode_integrator *it;
    double y0 = 1.0, prev = y0;
    if (ode_create(&p, &o, &stats, &it, &err) != GEL_OK)
        return NAN;
    ode_restart(it, &y0, 0);
    *undamped_flips = 1;
    for (int k = 0; k < 20; k++) {
        if (ode_step(it, INFINITY, &err) != GEL_OK)
            break;
        double y = ode_get_state(it)[0];
        *undamped_flips &= y / prev < -0.9;
        prev = y;
    }
    ode_free(&it);
    return prev / y0;
}

static void check_stiff_decay(void)
{
    int flips;
    double r = decay_run(ODE_CN, &flips);
    check(flips, "CN on z = -100: sign flips every step, |factor| > 0.9", r, "undamped");
    check(fabs(r) > 0.3, "CN: |y_20 / y_0| (0.96^20 = 0.44)", fabs(r), "> 0.3");
    const int damped[] = { ODE_BDF1, ODE_BDF2, ODE_ESDIRK32 };
    for (int i = 0; i < 3; i++) {
        r = decay_run(damped[i], &flips);
        char what[64];
        snprintf(what, sizeof what, "%s damps z = -100: |y_20 / y_0|", ode_method_name(damped[i]));
        check(fabs(r) < 1e-10, what, fabs(r), "< 1e-10");
    }
}

/* A check that refuses the next `refuse` steps (GEL_RETRY): ode_step takes each back and
 * retries at a quarter. The decay comes first: decay_rhs reads the context as one. */
typedef struct {
    decay d;
    int refuse;
} refusing;

static gel_status refusing_check(void *ctx, double t, const double *y, gel_error *err)
{
    (void)y;
    refusing *r = ctx;
    return r->refuse-- > 0 ? gel_fail(err, GEL_RETRY, t, "refused by the check") : GEL_OK;
}

/* Status of one step of y' = -y from dt = 0.01 with two refusals; *dt its length. */
static gel_status refused_step(int method, double fixed_dt, double *dt, gel_stats *stats,
                               gel_error *err)
{
    refusing r = { .d = { .lambda = 1.0 }, .refuse = 2 };
    ode_problem p = { .n = 1, .ctx = &r, .rhs = decay_rhs, .check = refusing_check,
                      .lin = { .ctx = &r.d, .setup = decay_setup, .solve = decay_solve } };
    ode_opts o = opts(method, fixed_dt);
    o.rtol = 1e-3, o.atol = 1e-6, o.dt_init = 0.01;
    ode_integrator *it;
    double y0 = 1.0;
    if (ode_create(&p, &o, stats, &it, err) != GEL_OK)
        return GEL_EINVAL;
    ode_restart(it, &y0, 0);
    gel_status st = ode_step(it, INFINITY, err);
    ode_step_points last = ode_get_last_step(it);
    *dt = last.t - last.t_old;
    ode_free(&it);
    return st;
}

static void check_take_back(void)
{
    gel_stats stats = { 0 };
    gel_error err = { 0 };
    double dt;
    gel_status st = refused_step(ODE_ESDIRK32, 0, &dt, &stats, &err);
    check(st == GEL_OK && dt == 0.01 / 16, "check's GEL_RETRY twice: the step retried at 1/16",
          dt, "0.000625");
    check(stats.steps == 1 && stats.newton_fails == 2, "... one step kept, two retries counted",
          (double)stats.newton_fails, "2");
    stats = (gel_stats){ 0 };
    st = refused_step(ODE_BDF2, 0.01, &dt, &stats, &err);
    check(st == GEL_ESTEP && strstr(err.msg, "refused by the check"),
          "... with a fixed step: GEL_ESTEP with the check's reason", st, "-5");
}

static void check_refusals(void)
{
    rd p;
    gel_stats stats = { 0 };
    gel_error err = { 0 };
    ode_integrator *it;
    ode_problem dae = problem(&p, 1);
    ode_opts o = opts(ODE_IMEX, 0.01);
    check(ode_create(&dae, &o, &stats, &it, &err) == GEL_EINVAL && !it,
          "imex on a problem without split callbacks: GEL_EINVAL", 0, "refused");
    check(strstr(err.msg, "split into transport and reactions") != NULL,
          "... saying it needs the split", 0, "message");
    o.method = ODE_EULER;
    check(ode_create(&dae, &o, &stats, &it, &err) == GEL_EINVAL, "euler with a singular M: GEL_EINVAL", 0, "refused");
    ode_problem ode = problem(&p, 0);
    ode.react_advance = NULL;
    o.method = ODE_STRANG;
    check(ode_create(&ode, &o, &stats, &it, &err) == GEL_EINVAL, "strang without react_advance: GEL_EINVAL", 0, "refused");
    o = opts(ODE_BDF2, 0.0);
    check(ode_create(&ode, &o, &stats, &it, &err) == GEL_EINVAL, "bdf2 without fixed_dt: GEL_EINVAL", 0, "refused");
}

/* Ten BDF2 steps, a snapshot, ten more; a second integrator loaded from the snapshot must
 * take the same ten steps bit for bit (BDF2's history is the last step's start). */
static void check_snapshot(void)
{
    rd p;
    gel_stats stats = { 0 };
    gel_error err = { 0 };
    ode_problem pr = problem(&p, 1);
    ode_opts o = opts(ODE_BDF2, 0.01);
    ode_integrator *a, *b;
    double y[NMAX], ya[NMAX], buf[6 + 4 * NMAX];
    if (ode_create(&pr, &o, &stats, &a, &err) != GEL_OK || ode_create(&pr, &o, &stats, &b, &err) != GEL_OK)
        exit(1);
    initial(1, y);
    ode_restart(a, y, 0);
    ode_restart(b, y, 0);
    for (int k = 0; k < 20; k++) {
        if (k == 10)
            ode_snapshot_save(a, buf);
        ode_step(a, INFINITY, &err);
    }
    memcpy(ya, ode_get_state(a), sizeof ya);
    const gel_stats *st = ode_get_stats(a);
    check(ode_get_method(a) == ODE_BDF2 && st->steps == 20 && st->factorizations > st->steps,
          "bdf2: a Jacobian at every Newton iterate (factorizations per step)",
          (double)st->factorizations / (double)st->steps, "> 1");
    ode_snapshot_load(b, buf);
    for (int k = 0; k < 10; k++)
        ode_step(b, INFINITY, &err);
    check(memcmp(ya, ode_get_state(b), sizeof(double) * (size_t)p.n) == 0,
          "bdf2 resumed from a snapshot: same state bit for bit", max_diff(ya, ode_get_state(b), p.n), "0");
    ode_free(&a);
    ode_free(&b);
}

/* The method table: every name finds its code, and its properties are the ones the drivers
 * rely on (only esdirk32 adapts; imex and strang need the split). */
static void check_table(void)
{
    int found = 0, adaptive = 0, split = 0;
    for (int m = 0; m < ODE_METHOD_COUNT; m++) {
        found += ode_method_find(ode_method_name(m)) == m &&
                 strcmp(ode_method_names[m].name, ode_method_name(m)) == 0 &&
                 ode_method_names[m].value == m;
        adaptive += ode_method_adaptive(m) << m;
        split += ode_method_needs_split(m) << m;
    }
    check(found == ODE_METHOD_COUNT && !ode_method_names[ODE_METHOD_COUNT].name &&
          ode_method_find("rk45") < 0 && !ode_method_name(ODE_METHOD_COUNT),
          "method table: names and codes agree", found, "all");
    check(adaptive == 1 << ODE_ESDIRK32 && split == (1 << ODE_IMEX | 1 << ODE_STRANG) &&
          ode_method_find("strang") == 5 && ode_method_find("bdf2") == 2,
          "method table: adaptive and split rows, codes of old presets", adaptive, "esdirk32");
}

int main(void)
{
    check_table();
    check_orders();
    check_euler_blowup();
    check_stiff_decay();
    check_refusals();
    check_take_back();
    check_snapshot();
    return checks_result();
}
