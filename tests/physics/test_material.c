/* The material seam (material.h), proven by a toy material registered here: linear Biot with
 * a scaled modulus, a quadratic term and a strain-dependent permeability, marked non-linear
 * so that the column re-emits its mechanics at every Jacobian. Checks that a non-linear copy
 * of linear Biot runs as linear Biot does, the re-emitted Jacobian against differences, that
 * a callback refusing evaluations (GEL_RETRY) makes the integrator retry smaller and the run
 * go on, that it stops a fixed step, that a fatal one stops the run with the time and the
 * reason, and that a "linear" law which is not sigma_e = e is refused. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "support.h"

/* sigma_e = E (e + q e^2), k = 1 + kappa e; a strain in (fatal_lo, fatal_hi) is a fatal error
 * (a band the swelling crosses, away from the zero and rest strains the column starts from);
 * the stress evaluations numbered [fail_from, fail_to) are refused with GEL_RETRY. */
typedef struct {
    double E, q, kappa, fatal_lo, fatal_hi;
    long calls, fail_from, fail_to, refused;
} toy;

static toy *toy_of(const gel_material *m) { return (toy *)m->data; }

static gel_status toy_stress(const gel_material *m, const gel_elastic *el, double e, double *s,
                             double *ds, gel_error *err)
{
    (void)el;
    toy *t = toy_of(m);
    long n = t->calls++;
    if (e > t->fatal_lo && e < t->fatal_hi)
        return gel_fail(err, GEL_EINVAL, NAN, "toy: strain %.3g in the band", e);
    if (n >= t->fail_from && n < t->fail_to) {
        t->refused++;
        return gel_fail(err, GEL_RETRY, NAN, "toy: evaluation %ld refused", n);
    }
    *s = t->E * (e + t->q * e * e);
    *ds = t->E * (1.0 + 2.0 * t->q * e);
    return GEL_OK;
}

static gel_status toy_permeability(const gel_material *m, const gel_elastic *el, double e,
                                   double *k, double *dk, gel_error *err)
{
    (void)el, (void)err;
    *k = 1.0 + toy_of(m)->kappa * e;
    *dk = toy_of(m)->kappa;
    return GEL_OK;
}

static toy plain(void) { return (toy){ .E = 1.0, .fatal_lo = NAN, .fatal_hi = NAN, .fail_from = -1 }; }

static gel_material material(toy *t)
{
    return (gel_material){ .name = "toy", .linear = 0, .stress = toy_stress,
                           .permeability = toy_permeability, .data = t };
}

/* Runs cfg with the toy to t_end; returns the status, h at the end in *h. */
static gel_status run_toy(const gel_config *cfg, toy *t, double t_end, double *h, gel_stats *st,
                          gel_error *err)
{
    gel_material m = material(t);
    gel1d *s;
    gel_status r = gel1d_create_material(cfg, gel_chemistry_default(), &m, &s, err);
    if (r != GEL_OK)
        return r;
    r = gel1d_advance(s, t_end, err);
    gel_outputs o;
    gel1d_outputs_get(s, &o);
    *h = o.h;
    *st = *gel1d_stats(s);
    gel1d_free(&s);
    return r;
}

static double biot_height(const gel_config *cfg, double t_end)
{
    gel1d *s;
    gel_error err;
    gel_outputs o = { .h = NAN };
    if (gel1d_create(cfg, &s, &err) == GEL_OK && gel1d_advance(s, t_end, &err) == GEL_OK)
        gel1d_outputs_get(s, &o);
    gel1d_free(&s);
    return o.h;
}

static void check_biot_copy(const gel_config *cfg)
{
    toy t = plain();
    gel_stats st;
    gel_error err;
    double h;
    gel_status r = run_toy(cfg, &t, 1.0, &h, &st, &err);
    check(r == GEL_OK, "linear Biot marked non-linear runs to t = 1", r, "GEL_OK");
    double d = fabs(h - biot_height(cfg, 1.0));
    check(d <= 1e-12, "... |h - h(linear Biot)| at t = 1", d, "<= 1e-12 (the same laws)");
}

static void check_jacobian(const gel_config *cfg)
{
    toy t = plain();
    t.E = 1.5, t.q = 0.5, t.kappa = 2.0;
    gel_material m = material(&t);
    gel1d *s;
    gel_error err;
    if (gel1d_create_material(cfg, gel_chemistry_default(), &m, &s, &err) != GEL_OK ||
        gel1d_advance(s, 0.5, &err) != GEL_OK) {
        check(0, "toy material: run to t = 0.5", 0, err.msg);
        return;
    }
    double d = gel1d_jacobian_check(s);
    check(d >= 0 && d < 1e-6, "toy material: re-emitted vs finite-difference Jacobian", d, "< 1e-6");
    gel1d_free(&s);
}

/* A window of refused evaluations inside the run, then the same run without it. */
static void check_retry(const gel_config *cfg)
{
    toy clean = plain(), t = plain();
    t.fail_from = 3000, t.fail_to = 3003; /* a failing rhs stops at its first refusal */
    gel_stats s0, s1;
    gel_error err;
    double h0, h1;
    run_toy(cfg, &clean, 1.0, &h0, &s0, &err);
    gel_status r = run_toy(cfg, &t, 1.0, &h1, &s1, &err);
    check(r == GEL_OK, "GEL_RETRY from the material: the run reaches t = 1", r, "GEL_OK");
    check(t.refused > 0 && s1.newton_fails > s0.newton_fails,
          "... refused evaluations counted as retried steps", (double)(s1.newton_fails - s0.newton_fails),
          "> 0");
    check(fabs(h1 - h0) <= 1e-4, "... |h - h(no refusal)| at t = 1", fabs(h1 - h0),
          "<= 1e-4 (tolerance level)");

    gel_config fixed = *cfg;
    fixed.solver.fixed_dt = 1e-3;
    t = plain();
    t.fail_from = 3000, t.fail_to = 3003;
    r = run_toy(&fixed, &t, 1.0, &h1, &s1, &err);
    check(r == GEL_ESTEP && strstr(err.msg, "refused") && err.t > 0,
          "... with a fixed step: stops (GEL_ESTEP) with the time and the reason", r, "-5");
}

static void check_fatal(const gel_config *cfg)
{
    toy t = plain();
    t.fatal_lo = -0.07, t.fatal_hi = -0.06; /* h(0) = 0.906, the peak 0.985 */
    gel_stats st;
    gel_error err = { 0 };
    double h;
    gel_status r = run_toy(cfg, &t, 1.0, &h, &st, &err);
    check(r == GEL_EINVAL, "a fatal material failure stops the run with its status", r, "-1");
    check(err.t > 0 && err.t < 1.0, "... at the time it happened", err.t, "in (0, 1)");
    check(strstr(err.msg, "in the band") != NULL, "... with the material's reason", 0, err.msg);
}

static void check_linear_contract(const gel_config *cfg)
{
    toy t = plain();
    t.E = 2.0;
    gel_material m = material(&t);
    m.linear = 1;
    gel1d *s = NULL;
    gel_error err;
    gel_status r = gel1d_create_material(cfg, gel_chemistry_default(), &m, &s, &err);
    check(r == GEL_EINVAL && !s, "a linear law whose stress is not the strain is refused", r, "-1");
}

int main(void)
{
    gel_config cfg;
    gel_config_defaults(&cfg);
    check_biot_copy(&cfg);
    check_jacobian(&cfg);
    check_retry(&cfg);
    check_fatal(&cfg);
    check_linear_contract(&cfg);
    return checks_result();
}
