/* A three-mobile-species variant of the 1D column (docs/adding_a_species.md): the default
 * chemistry plus a passive tracer that diffuses like the acid and neither reacts nor
 * stresses the gel. Its total must stay what it was to round-off, the analytic Jacobian
 * must match differences with the extra unknowns in every cell, and the gel must not notice
 * it: h as the default model's. Not to the last bit: the integrator's norms (error test,
 * Newton's stopping test) average over all unknowns, the tracer's too, so adaptive runs take
 * other steps (h agrees to the tolerance) and fixed-step runs stop the stage solves at other
 * iterates (h agrees to the Newton tolerance, measured 1.4e-11). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "support.h"

enum { TR_C, TR_A, TR_TRACER, TR_B, TR_BETA, TR_COUNT };

/* The default reactions on the default species; the tracer has none. */
static void react_with_tracer(const gel_chemistry *ch, const gel_model *m, const double *v,
                              double *R, double *dR)
{
    static const int map[GEL_SP_DEFAULT_COUNT] = { [GEL_SP_C] = TR_C, [GEL_SP_A] = TR_A,
                                                   [GEL_SP_B] = TR_B, [GEL_SP_BETA] = TR_BETA };
    enum { N = GEL_SP_DEFAULT_COUNT };
    const gel_chemistry *def = gel_chemistry_default();
    double w[N], Rd[N], dRd[N * N];
    (void)ch;
    for (int k = 0; k < N; k++)
        w[k] = v[map[k]];
    def->react(def, m, w, Rd, dR ? dRd : NULL);
    R[TR_TRACER] = 0;
    for (int k = 0; k < N; k++)
        R[map[k]] = Rd[k];
    if (!dR)
        return;
    for (int q = 0; q < TR_COUNT * TR_COUNT; q++)
        dR[q] = 0;
    for (int i = 0; i < N; i++)
        for (int j = 0; j < N; j++)
            dR[map[i] * TR_COUNT + map[j]] = dRd[i * N + j];
}

static gel_chemistry tracer_chemistry(void)
{
    const gel_chemistry *def = gel_chemistry_default();
    gel_chemistry ch = { .n = TR_COUNT, .n_mobile = 3, .react = react_with_tracer };
    ch.sp[TR_C] = def->sp[GEL_SP_C];
    ch.sp[TR_A] = def->sp[GEL_SP_A];
    ch.sp[TR_B] = def->sp[GEL_SP_B];
    ch.sp[TR_BETA] = def->sp[GEL_SP_BETA];
    ch.sp[TR_TRACER] = (gel_species){ "tracer", "passive dye", "volume fraction", 1, "model.xi_a",
                                      "model.xi_a_sup", NULL, 0.0, 0, NULL };
    /* the default's dependency masks name default indices: restate them in this order */
    unsigned all = GEL_SP_BIT(TR_C) | GEL_SP_BIT(TR_A) | GEL_SP_BIT(TR_B) | GEL_SP_BIT(TR_BETA);
    unsigned sites = GEL_SP_BIT(TR_A) | GEL_SP_BIT(TR_BETA);
    ch.sp[TR_C].depends = ch.sp[TR_B].depends = all;
    ch.sp[TR_A].depends = ch.sp[TR_BETA].depends = sites;
    return ch;
}

/* A bump of dye in the supernatant just above the gel, and some inside it. */
static void seed_tracer(gel1d *s)
{
    const gel_grid1d *g = gel1d_grid(s);
    double *v = malloc(sizeof(double) * (size_t)g->n);
    gel_error err;
    if (!v)
        exit(1);
    for (int j = 0; j < g->n; j++)
        v[j] = 1e-3 * exp(-pow((g->center[j] - 1.5) / 1.0, 2));
    if (gel1d_species_set(s, TR_TRACER, v, &err) != GEL_OK)
        exit(1);
    free(v);
}

static double tracer_total(const gel1d *s)
{
    const gel_grid1d *g = gel1d_grid(s);
    double *v = malloc(sizeof(double) * (size_t)g->n), sum = 0;
    if (!v)
        exit(1);
    gel1d_species_get(s, TR_TRACER, v);
    for (int j = 0; j < g->n; j++)
        sum += g->width[j] * v[j];
    free(v);
    return sum;
}

static gel1d *create_or_die(const gel_config *cfg, const gel_chemistry *ch)
{
    gel1d *s;
    gel_error err;
    if (gel1d_create_chem(cfg, ch, &s, &err) != GEL_OK) {
        fprintf(stderr, "create: %s\n", err.msg);
        exit(1);
    }
    return s;
}

/* Runs the default and the tracer variant side by side to t_end; returns max |dh| and the
 * tracer's largest relative drift. */
static double compare_runs(const gel_config *cfg, const gel_chemistry *tr, double t_end,
                           double *drift, double *cu_drift)
{
    gel1d *d = create_or_die(cfg, gel_chemistry_default()), *s = create_or_die(cfg, tr);
    gel_error err;
    seed_tracer(s);
    double m0 = tracer_total(s), dh = 0, cu0 = 0;
    *drift = *cu_drift = 0;
    for (int k = 0; k <= (int)llround(t_end / 0.01); k++) {
        gel_outputs od, os;
        if (gel1d_advance(d, 0.01 * k, &err) != GEL_OK || gel1d_advance(s, 0.01 * k, &err) != GEL_OK)
            exit(1);
        gel1d_outputs_get(d, &od);
        gel1d_outputs_get(s, &os);
        cu0 = k == 0 ? os.cu_total : cu0;
        dh = fmax(dh, fabs(od.h - os.h));
        *drift = fmax(*drift, fabs(tracer_total(s) - m0) / m0);
        *cu_drift = fmax(*cu_drift, fabs(os.cu_total - cu0) / cu0);
    }
    gel1d_free(&d);
    gel1d_free(&s);
    return dh;
}

int main(void)
{
    gel_config cfg;
    gel_config_defaults(&cfg);
    gel_chemistry tr = tracer_chemistry();
    gel_error err;
    check(gel_chemistry_check(&tr, &err) == GEL_OK, "tracer chemistry passes the checks", 0, "GEL_OK");

    double drift, cu_drift, dh = compare_runs(&cfg, &tr, 2.0, &drift, &cu_drift);
    check(drift <= 1e-13, "adaptive: tracer total drift (relative)", drift, "<= 1e-13");
    check(cu_drift <= 1e-10, "adaptive: copper drift with the tracer (relative)", cu_drift, "<= 1e-10");
    check(dh <= 1e-5, "adaptive: max |h - h_default|", dh, "<= 1e-5 (tolerance level)");

    gel_config fixed = cfg;
    fixed.solver.fixed_dt = 1e-3;
    dh = compare_runs(&fixed, &tr, 0.5, &drift, &cu_drift);
    check(drift <= 1e-13, "fixed steps: tracer total drift (relative)", drift, "<= 1e-13");
    check(dh <= 1e-10, "fixed steps: max |h - h_default|", dh, "<= 1e-10 (Newton tolerance)");

    gel1d *s = create_or_die(&cfg, &tr);
    seed_tracer(s);
    if (gel1d_advance(s, 0.5, &err) != GEL_OK)
        exit(1);
    double jd = gel1d_jacobian_check(s);
    check(jd >= 0 && jd < 1e-6, "tracer chemistry: analytic vs finite-difference Jacobian", jd, "< 1e-6");
    gel1d_free(&s);
    return checks_result();
}
