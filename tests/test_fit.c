/* The fit's Jacobian (fit_lm.h): central differences through the base run's replayed steps,
 * at the preset's tolerance, against central differences of adaptive runs at rtol 1e-8
 * (the reference), for gamma, chi and r on strong_acid_1d's h and bound_cu to t = 3; and what
 * plain differences of two adaptive runs at the preset's tolerance give instead. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fit_lm.h"

enum { N = 3, POINTS = 60 };
static int failures;

static void check(int ok, const char *what, double got, double limit)
{
    printf("%s %s: %.3g (limit %.3g)\n", ok ? "ok" : "FAIL", what, got, limit);
    failures += !ok;
}

static void write_files(const char *dir, const char *rtol_set)
{
    char path[512];
    snprintf(path, sizeof path, "%s/data.csv", dir);
    FILE *f = fopen(path, "w");
    fputs("t,h,sigma_h,bound_cu,sigma_bound_cu\n", f);
    for (int i = 1; i <= POINTS; i++)
        fprintf(f, "%g,0.9,0.002,0.01,0.0002\n", 0.05 * i);
    fclose(f);
    snprintf(path, sizeof path, "%s/j.fit", dir);
    f = fopen(path, "w");
    fprintf(f, "[fit]\npreset = %s/strong_acid_1d\ndata = data.csv\n[set]\nrun.t_end = 3\n%s"
            "[free]\nmodel.gamma = 1:20\nmodel.chi = 0.5:10\nmodel.r = 1000:100000\n",
            PRESET_DIR, rtol_set);
    fclose(f);
}

static int load(const char *dir, const char *rtol_set, fit_spec *s, fit_data *d)
{
    char path[512];
    io_error err;
    write_files(dir, rtol_set);
    snprintf(path, sizeof path, "%s/j.fit", dir);
    if (fit_spec_load(s, path, 0, &err) != IO_OK || fit_data_load(d, s->data_path, &err) != IO_OK) {
        printf("FAIL load: %s\n", err.msg);
        return 0;
    }
    return 1;
}

/* Central differences of adaptive runs (no replay), relative step rel. */
static void adaptive_jacobian(const fit_problem *p, const double *x, double rel, double *jac)
{
    long m = fit_data_residuals(p->data);
    for (int k = 0; k < N; k++) {
        fit_job j[2];
        memset(j, 0, sizeof j);
        for (int side = 0; side < 2; side++) {
            memcpy(j[side].x, x, sizeof(double) * N);
            j[side].x[k] = x[k] * (1 + (side ? rel : -rel));
            fit_eval(p, &j[side]);
            if (j[side].failed)
                printf("FAIL run: %s\n", j[side].reason);
            failures += j[side].failed;
        }
        for (long i = 0; i < m; i++) {
            int s = i < p->data->n ? FIT_H : FIT_BOUND_CU;
            long t = i % p->data->n;
            jac[k * m + i] = (j[1].sample[s][t] - j[0].sample[s][t]) / (j[1].x[k] - j[0].x[k]);
        }
        fit_job_free(&j[0]);
        fit_job_free(&j[1]);
    }
}

/* The largest over columns and series of |J - ref| x / max |ref x| (sensitivities to a
 * relative change), the scale each series' over all columns (bound copper does not depend
 * on gamma and chi: those columns are ~0). */
static double column_error(const double *J, const double *ref, const double *x, long m,
                           long n_pts)
{
    double worst = 0;
    for (long s0 = 0; s0 < m; s0 += n_pts) {
        double scale = 0;
        for (int k = 0; k < N; k++)
            for (long i = s0; i < s0 + n_pts; i++)
                scale = fmax(scale, fabs(ref[k * m + i] * x[k]));
        for (int k = 0; k < N; k++)
            for (long i = s0; i < s0 + n_pts; i++)
                worst = fmax(worst, fabs(J[k * m + i] - ref[k * m + i]) * x[k] / scale);
    }
    return worst;
}

int main(void)
{
    char dir[] = "/tmp/test_fit_XXXXXX";
    if (!mkdtemp(dir))
        return 1;
    static fit_spec s, tight;
    fit_data d, dt;
    if (!load(dir, "", &s, &d) || !load(dir, "solver.rtol = 1e-8\nsolver.atol = 1e-12\n", &tight, &dt))
        return 1;
    long m = fit_data_residuals(&d);
    double x[N] = { 5.2389, 2.6194, 12500 };
    double *J = malloc(sizeof(double) * (size_t)(4 * m * N)), *J5 = J + m * N,
           *ref = J5 + m * N, *plain = ref + m * N;
    io_error err;
    fit_problem p = { .spec = &s, .data = &d, .shows = GEL_SHOWS_H | GEL_SHOWS_B };
    fit_problem pt = { .spec = &tight, .data = &dt, .shows = p.shows };
    if (fit_jacobian(&p, x, 1e-4, 1, J, &err) != IO_OK ||
        fit_jacobian(&p, x, 1e-5, 1, J5, &err) != IO_OK) {
        printf("FAIL jacobian: %s\n", err.msg);
        return 1;
    }
    adaptive_jacobian(&pt, x, 1e-3, ref);
    adaptive_jacobian(&p, x, 1e-5, plain);
    double e = column_error(J, ref, x, m, d.n), e5 = column_error(J, J5, x, m, d.n),
           ep = column_error(plain, ref, x, m, d.n);
    check(e < 5e-3, "replayed-step Jacobian against adaptive rtol 1e-8 differences", e, 5e-3);
    check(e5 < 1e-4, "replayed-step Jacobian: relative step 1e-4 against 1e-5", e5, 1e-4);
    printf("info plain differences of adaptive runs at rtol 1e-4 (step 1e-5): %.3g\n", ep);
    check(ep > 10 * e, "plain adaptive differences are worse than replayed ones", ep, 10 * e);
    free(J);
    fit_data_free(&d);
    fit_data_free(&dt);
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    if (system(cmd) != 0)
        return 1;
    return failures ? 1 : 0;
}
