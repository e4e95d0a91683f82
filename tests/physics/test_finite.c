/* The finite-strain column (docs/finite_strain.md) against what needs no reference run: the
 * exact large-strain consolidation series and its convergence order in cells, the analytic
 * Jacobian against differences, h(0) = lambda0 from sigma_e(lambda0) = -gamma phi_star/2, copper
 * and acid conserved to round-off, h = sum of the cells' stretches, a uniform concentration
 * staying uniform while every cell moves, finite - linear = O(eps^2) at small strain, and a
 * stretch <= 0 refused with GEL_RETRY. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "geometry.h"
#include "support.h"

static gel_config finite_config(void)
{
    gel_config cfg;
    gel_config_defaults(&cfg);
    cfg.model.mechanics = GEL_MECH_FINITE;
    cfg.grid.gel_cells = 32, cfg.grid.sup_cells = 76; /* the 1D presets' grid */
    return cfg;
}

static gel1d *create(const gel_config *cfg, const gel_material *mat)
{
    gel1d *s = NULL;
    gel_error err = { 0 };
    gel_status st = mat ? gel1d_create_material(cfg, gel_chemistry_default(), mat, &s, &err)
                        : gel1d_create(cfg, &s, &err);
    if (st != GEL_OK) {
        fprintf(stderr, "create: %s\n", err.msg);
        exit(1);
    }
    return s;
}

static void advance(gel1d *s, double t, const char *what)
{
    gel_error err = { 0 };
    gel_status st = gel1d_advance(s, t, &err);
    if (st != GEL_OK)
        check(0, what, st, err.msg);
}

/* ---- the consolidation test law: neo-Hookean stress, k = lambda / sigma_e'(lambda), so that
 * dlambda/dt = d^2 lambda/dZ^2 exactly */

static gel_status consolidation_k(const gel_material *m, const gel_elastic *el, double e,
                                  double *k, double *dk, gel_error *err)
{
    (void)m;
    double s, ds, lam = 1.0 + e, li = 1.0 / lam;
    gel_status st = gel_material_neo_hookean()->stress(NULL, el, e, &s, &ds, err);
    if (st != GEL_OK)
        return st;
    double dds = -li * li * li * (2.0 * el->m + el->l * (3.0 - 2.0 * log(lam)));
    *k = lam / ds;
    *dk = (ds - lam * dds) / (ds * ds);
    return GEL_OK;
}

static gel_status consolidation_stress(const gel_material *m, const gel_elastic *el, double e,
                                       double *s, double *ds, gel_error *err)
{
    (void)m;
    return gel_material_neo_hookean()->stress(NULL, el, e, s, ds, err);
}

static const gel_material consolidation = {
    .name = "consolidation", .linear = 0, .stress = consolidation_stress,
    .permeability = consolidation_k,
};

/* h(t) of dlambda/dt = lambda_ZZ, lambda_Z(0) = 0, lambda(1) = 1, lambda = li at t = 0. */
static double consolidation_h(double li, double t)
{
    double sum = 0;
    for (int n = 0; n < 200; n++) {
        double k = (2 * n + 1) * 1.57079632679489661923; /* pi/2 */
        sum += 2.0 / (k * k) * exp(-k * k * t);
    }
    return 1.0 + (li - 1.0) * sum;
}

/* A column of cfg's chemistry switched off, with uniform stretch li, copper c0 everywhere. */
static gel1d *moving_column(int cells, double li, double c0, const gel_material *mat)
{
    gel_config cfg = finite_config();
    cfg.grid.gel_cells = cells;
    cfg.model.r = 0, cfg.model.nu = 0, cfg.model.chi = 0, cfg.front.phi_i = 0;
    cfg.solver.rtol = 1e-9, cfg.solver.atol = 1e-13;
    gel1d *s = create(&cfg, mat);
    const gel_grid1d *g = gel1d_grid(s);
    size_t n = gel1d_field_size(s, GEL_FIELD_C);
    double *v = calloc(n, sizeof(double));
    gel_error err;
    for (int j = 0; j < g->n_gel; j++)
        v[j] = (li - 1.0) * g->face[j + 1];
    gel1d_field_set(s, GEL_FIELD_U, v, &err);
    memset(v, 0, sizeof(double) * (size_t)g->n_gel);
    gel1d_field_set(s, GEL_FIELD_B, v, &err);
    for (size_t j = 0; j < n; j++)
        v[j] = c0;
    gel1d_field_set(s, GEL_FIELD_C, v, &err);
    free(v);
    return s;
}

/* The largest |h - exact| over t = 0.1 .. 0.5 on cells gel cells (after the initial layer
 * of the jump to lambda(1) = 1, which the grid resolves at first order). */
static double consolidation_error(int cells, double li)
{
    gel1d *s = moving_column(cells, li, 0.0, &consolidation);
    double worst = 0;
    for (int k = 10; k <= 50; k++) {
        advance(s, 0.01 * k, "consolidation: run");
        gel_outputs o;
        gel1d_outputs_get(s, &o);
        worst = fmax(worst, fabs(o.h - consolidation_h(li, 0.01 * k)));
    }
    gel1d_free(&s);
    return worst;
}

static void test_consolidation(void)
{
    double li[2] = { 0.6, 1.5 };
    for (int q = 0; q < 2; q++) {
        double e16 = consolidation_error(16, li[q]), e32 = consolidation_error(32, li[q]);
        double e64 = consolidation_error(64, li[q]);
        printf("consolidation from lambda %.2f: max |h - series| %.3g, %.3g, %.3g on 16, 32, 64 cells\n",
               li[q], e16, e32, e64);
        check(e64 < 5e-5, "consolidation: |h - series| on 64 cells", e64, "< 5e-5");
        double order = log2(e32 / e64);
        check(order > 1.9 && order < 2.5, "consolidation: convergence order in cells (32 -> 64)",
              order, "in (1.9, 2.5): second order");
    }
}

/* Copper stays uniform at c0 in every cell of gel and supernatant while they move. */
static void test_uniform_stays_uniform(void)
{
    const double c0 = 1e-3;
    gel1d *s = moving_column(32, 0.6, c0, gel_material_neo_hookean());
    advance(s, 0.3, "uniform copper: run");
    gel_outputs o;
    gel1d_outputs_get(s, &o);
    size_t n = gel1d_field_size(s, GEL_FIELD_C);
    double *c = malloc(sizeof(double) * n), worst = 0;
    gel1d_field_get(s, GEL_FIELD_C, c);
    for (size_t j = 0; j < n; j++)
        worst = fmax(worst, fabs(c[j] - c0));
    printf("uniform copper: h 0.6 -> %.4f, max |c - c0| = %.3g\n", o.h, worst);
    check(o.h > 0.85, "uniform copper: the gel swells (h at t = 0.3)", o.h, "> 0.85");
    check(worst <= 1e-15, "uniform copper: max |c - c0| in gel and supernatant", worst, "<= 1e-15");
    free(c);
    gel1d_free(&s);
}

/* lambda0 with sigma_e(lambda0) = -gamma phi_star/2, by bisection on the law as written. */
static double lambda0(const gel_config *cfg)
{
    double m, l, target = -cfg->model.gamma * cfg->model.phi_star / 2, lo = 0.5, hi = 1.0;
    gel_elastic_moduli(cfg->model.poisson, &m, &l);
    for (int it = 0; it < 200; it++) {
        double x = 0.5 * (lo + hi), sig = (m * (x * x - 1) + l * log(x)) / x;
        *(sig < target ? &lo : &hi) = x;
    }
    return 0.5 * (lo + hi);
}

/* The strong scene: h(0), the Jacobian mid-burst, conservation and h = sum of stretches. */
static void test_strong(void)
{
    gel_config cfg = finite_config();
    gel1d *s = create(&cfg, NULL);
    gel_outputs o0, o;
    gel1d_outputs_get(s, &o0);
    check_near("h(0) = lambda0 (the paper's gamma: 0.912739)", o0.h, lambda0(&cfg), 1e-9);
    check_near("bound_cu(0) = lambda0 phi_star/2", o0.bound_cu, lambda0(&cfg) * 0.018, 1e-12);
    double worst_cu = 0, worst_acid = 0, worst_h = 0;
    const gel_grid1d *g = gel1d_grid(s);
    double *u = malloc(sizeof(double) * (size_t)g->n_gel);
    for (int k = 1; k <= 40; k++) {
        advance(s, 0.05 * k, "strong: run");
        gel1d_outputs_get(s, &o);
        worst_cu = fmax(worst_cu, fabs(o.cu_total - o0.cu_total));
        worst_acid = fmax(worst_acid, fabs(o.acid_total - o0.acid_total));
        gel1d_field_get(s, GEL_FIELD_U, u);
        double h = 0, lo = 0;
        for (int i = 0; i < g->n_gel; i++) { /* sum of w lambda, cell by cell */
            h += g->width[i] * (1.0 + (u[i] - lo) / g->width[i]);
            lo = u[i];
        }
        worst_h = fmax(worst_h, fabs(h - o.h));
        if (k == 10) {
            double d = gel1d_jacobian_check(s);
            printf("strong, t = 0.5: Jacobian against differences %.3g\n", d);
            check(d >= 0 && d < 1e-6, "strong, t = 0.5: analytic vs difference Jacobian", d, "< 1e-6");
        }
    }
    printf("strong to t = 2: copper drift %.3g, acid drift %.3g, |h - sum w lambda| %.3g\n",
           worst_cu, worst_acid, worst_h);
    check(worst_cu <= 1e-15, "copper total conserved", worst_cu, "<= 1e-15 (of 0.0164)");
    check(worst_acid <= 2e-14, "acid total conserved", worst_acid, "<= 2e-14 (of 4.44)");
    check(worst_h <= 1e-15, "h = sum of w lambda on the grid", worst_h, "<= 1e-15");
    free(u);
    gel1d_free(&s);
}

/* max |h_finite - h_linear| over t <= 1 with gamma, chi, nu scaled by eps. */
static double small_strain_gap(double eps)
{
    gel_config cfg = finite_config();
    cfg.model.gamma *= eps, cfg.model.chi *= eps, cfg.model.nu *= eps;
    cfg.solver.rtol = 1e-9, cfg.solver.atol = 1e-14;
    series fin, lin;
    run_series(&cfg, 1.0, 0.02, &fin);
    cfg.model.mechanics = GEL_MECH_LINEAR;
    run_series(&cfg, 1.0, 0.02, &lin);
    double d = series_max_dh(&fin, &lin);
    series_free(&fin);
    series_free(&lin);
    return d;
}

static void test_small_strain(void)
{
    double d1 = small_strain_gap(0.1), d2 = small_strain_gap(0.05);
    double order = log2(d1 / d2);
    printf("small strain: max |h_finite - h_linear| %.3g (eps 0.1), %.3g (0.05), order %.3f\n",
           d1, d2, order);
    check(order > 1.9 && order < 2.1, "finite - linear scales as eps^2", order, "2 +- 0.1");
}

static void test_jacobian_large(void)
{
    gel1d *s = moving_column(16, 0.6, 2e-3, &consolidation);
    advance(s, 0.05, "consolidation: run");
    double d = gel1d_jacobian_check(s);
    check(d >= 0 && d < 1e-6, "consolidation at t = 0.05: analytic vs difference Jacobian", d, "< 1e-6");
    gel1d_free(&s);
}

/* The neo-Hookean law counting the evaluations it refuses (lambda <= 0). */
static gel_status counting_stress(const gel_material *m, const gel_elastic *el, double e,
                                  double *s, double *ds, gel_error *err)
{
    gel_status st = gel_material_neo_hookean()->stress(NULL, el, e, s, ds, err);
    if (st == GEL_RETRY)
        ++*(long *)m->data;
    return st;
}

static gel_status unit_k(const gel_material *m, const gel_elastic *el, double e, double *k,
                         double *dk, gel_error *err)
{
    (void)m;
    return gel_material_neo_hookean()->permeability(NULL, el, e, k, dk, err);
}

/* A column with bound copper b0 suddenly loaded on it (chemistry off), to t_end with cfg's
 * method; the run's status, its error and the smallest stretch at the end. */
static gel_status loaded(double b0, int method, double fixed_dt, gel_error *err, double *lam_min,
                         long *refused)
{
    *refused = 0;
    const gel_material counting = { .name = "counting neo-Hookean", .stress = counting_stress,
                                    .permeability = unit_k, .data = refused };
    gel_config cfg = finite_config();
    cfg.grid.gel_cells = 16;
    cfg.model.r = 0, cfg.model.nu = 0, cfg.model.chi = 0, cfg.front.phi_i = 0;
    cfg.solver.method = method, cfg.solver.fixed_dt = fixed_dt;
    gel1d *s = create(&cfg, &counting);
    const gel_grid1d *g = gel1d_grid(s);
    double *v = malloc(sizeof(double) * (size_t)g->n_gel);
    for (int j = 0; j < g->n_gel; j++)
        v[j] = 0.0; /* unstrained */
    gel1d_field_set(s, GEL_FIELD_U, v, err);
    for (int j = 0; j < g->n_gel; j++)
        v[j] = b0;
    gel1d_field_set(s, GEL_FIELD_B, v, err);
    gel_status r = gel1d_advance(s, 0.05, err);
    gel1d_field_get(s, GEL_FIELD_U, v);
    *lam_min = INFINITY;
    for (int j = 0, lo = 0; j < g->n_gel; j++, lo = 1)
        *lam_min = fmin(*lam_min, 1.0 + (v[j] - (lo ? v[j - 1] : 0.0)) / g->width[j]);
    free(v);
    gel1d_free(&s);
    return r;
}

/* gamma b0 = 1.05 pbar on an unstrained column: the top cells compress to lambda 0.1 within
 * 0.05 tau, and stages that overshoot ask for lambda <= 0. */
static void test_collapse(void)
{
    gel_error err = { 0 };
    double lam;
    long refused;
    gel_status r = loaded(0.2, 0, 0.0, &err, &lam, &refused);
    printf("loaded column, esdirk32: status %d, min stretch %.3g, %ld evaluations at lambda <= 0 "
           "refused\n", r, lam, refused);
    check(r == GEL_OK && lam > 0, "a stretch <= 0 is retried: the adaptive run goes on", r, "GEL_OK");
    check(refused > 0, "... after the law refused stretches <= 0", (double)refused, "> 0");
    r = loaded(0.4, 6, 1e-3, &err, &lam, &refused);
    printf("loaded column, euler at 1e-3: status %d at t = %g: %s\n", r, err.t, err.msg);
    check(r != GEL_OK && err.t >= 0 && strstr(err.msg, "stretch"),
          "a fixed step that asks for lambda <= 0 stops with the time and the reason", r, err.msg);
}

static void test_retry(void)
{
    gel_elastic el = { 1.0 / 3, 1.0 / 3 };
    double sig, dsig;
    gel_error err = { 0 };
    gel_status st = gel_material_neo_hookean()->stress(NULL, &el, -1.0, &sig, &dsig, &err);
    check(st == GEL_RETRY && strstr(err.msg, "stretch"), "stretch 0: GEL_RETRY with a reason", st,
          "GEL_RETRY");
    gel_config cfg = finite_config();
    cfg.dimension = 2;
    check(gel_config_check(&cfg, NULL, NULL) != GEL_OK, "finite on a film is refused", 0, "an error");
}

/* The snapshot draws the current geometry: the supernatant's cells start at h, the lid stays. */
static void test_current_geometry(void)
{
    gel_config cfg = finite_config();
    void *disc = NULL;
    gel_error err;
    gel_fields f;
    if (gel_geometry_column.create(&cfg, gel_chemistry_default(), &disc, &err) != GEL_OK ||
        gel_geometry_column.fields(disc, &f, &err) != GEL_OK) {
        check(0, "current geometry: the column's fields", 0, err.msg);
        return;
    }
    const gel_grid1d *z = &f.z;
    double h = 1.0 + f.uz[z->n_gel], lam_s = (z->face[z->n] - h) / (z->face[z->n] - 1.0);
    double z_sup = gel_fields_current_z(&f, z->n_gel, 0), want = h + (z->center[z->n_gel] - 1) * lam_s;
    check(f.finite == 1, "current geometry: the snapshot is marked finite", f.finite, "1");
    check_near("current geometry: first supernatant centre at h + (Z - 1) lambda_s", z_sup, want, 1e-14);
    check_near("current geometry: top gel centre at lambda0 Z", gel_fields_current_z(&f, z->n_gel - 1, 0),
               h * z->center[z->n_gel - 1], 1e-14);
    gel_fields_free(&f);
    gel_geometry_column.free(&disc);
}

int main(void)
{
    test_current_geometry();
    test_retry();
    test_collapse();
    test_strong();
    test_jacobian_large();
    test_uniform_stays_uniform();
    test_consolidation();
    test_small_strain();
    return checks_result();
}
