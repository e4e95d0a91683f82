#include "support.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim.h"

static int failures;

void run_series(const gel_config *cfg, double t_end, double dt, series *out)
{
    gel1d *s;
    gel_error err;
    if (gel1d_create(cfg, &s, &err) != GEL_OK) {
        fprintf(stderr, "gel1d_create: %s\n", err.msg);
        exit(1);
    }
    out->n = (int)llround(t_end / dt) + 1;
    out->dt = dt;
    out->row = calloc((size_t)out->n, sizeof *out->row);
    if (!out->row)
        exit(1);
    for (int k = 0; k < out->n; k++) {
        if (gel1d_advance(s, k * dt, &err) != GEL_OK) {
            fprintf(stderr, "run failed at t = %g: %s\n", err.t, err.msg);
            exit(1);
        }
        gel1d_outputs_get(s, &out->row[k]);
    }
    out->stats = *gel1d_stats(s);
    gel1d_free(&s);
}

void series_free(series *s)
{
    free(s->row);
    s->row = NULL;
}

double series_max_dh(const series *a, const series *b)
{
    double m = 0;
    int n = a->n < b->n ? a->n : b->n;
    for (int k = 0; k < n; k++)
        m = fmax(m, fabs(a->row[k].h - b->row[k].h));
    return m;
}

int check(int ok, const char *what, double got, const char *bound)
{
    printf("%-4s %s = %.6g (want %s)\n", ok ? "ok" : "FAIL", what, got, bound);
    if (!ok)
        failures++;
    return ok;
}

int checks_result(void) { return failures ? 1 : 0; }

void check_near(const char *what, double got, double want, double tol)
{
    char bound[64];
    snprintf(bound, sizeof bound, "%.6g +- %.2g", want, tol);
    check(fabs(got - want) <= tol, what, got, bound);
}

void dense_solve(double *a, double *b, int n)
{
    for (int c = 0; c < n; c++) {
        int p = c;
        for (int r = c + 1; r < n; r++)
            if (fabs(a[r * n + c]) > fabs(a[p * n + c]))
                p = r;
        for (int q = 0; q < n; q++) {
            double t = a[c * n + q];
            a[c * n + q] = a[p * n + q];
            a[p * n + q] = t;
        }
        double t = b[c];
        b[c] = b[p];
        b[p] = t;
        for (int r = c + 1; r < n; r++) {
            double g = a[r * n + c] / a[c * n + c];
            for (int q = c; q < n; q++)
                a[r * n + q] -= g * a[c * n + q];
            b[r] -= g * b[c];
        }
    }
    for (int c = n - 1; c >= 0; c--) {
        for (int q = c + 1; q < n; q++)
            b[c] -= a[c * n + q] * b[q];
        b[c] /= a[c * n + c];
    }
}

gel_config converged_config(const gel_config *cfg)
{
    gel_config f = *cfg;
    f.grid.gel_cells *= 4;
    f.grid.sup_cells *= 4;
    f.grid.sup_first /= 4;
    f.solver.rtol *= 1e-3;
    f.solver.atol *= 1e-3;
    return f;
}

derived_result run_derived(const gel_config *cfg)
{
    gel_sim *s;
    gel_derived *d;
    gel_error err;
    derived_result r;
    memset(&r, 0, sizeof r);
    if (gel_sim_create(cfg, &s, &err) != GEL_OK || gel_derived_create(cfg, &d, &err) != GEL_OK) {
        check(0, "create", 0, err.msg);
        return r;
    }
    if (gel_sim_track(s, d, &err) != GEL_OK || gel_sim_advance(s, cfg->run.t_end, &err) != GEL_OK)
        check(0, "run", 0, err.msg);
    gel_derived_result(d, &r);
    gel_derived_free(&d);
    gel_sim_free(&s);
    return r;
}
