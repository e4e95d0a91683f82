/* Strong acid (1 M), 1D: the paper's Fig. 2a numbers (model.md "What the paper reports"),
 * conservation of copper and acid, and the analytic Jacobian at a mid-burst state. */
#include <math.h>
#include <stdio.h>

#include "support.h"

/* Decay time -1/slope of ln(h - h0) fitted by least squares over [t0, t1]. */
static double decay_time(const series *s, double t0, double t1)
{
    double h0 = s->row[0].h, sx = 0, sy = 0, sxx = 0, sxy = 0;
    int m = 0;
    for (int k = 0; k < s->n; k++) {
        double t = s->row[k].t, d = s->row[k].h - h0;
        if (t < t0 || t > t1 || d <= 0)
            continue;
        sx += t, sy += log(d), sxx += t * t, sxy += t * log(d), m++;
    }
    double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
    return -1.0 / slope;
}

static void check_paper_numbers(const series *s)
{
    int kmax = 0;
    for (int k = 0; k < s->n; k++)
        if (s->row[k].h > s->row[kmax].h)
            kmax = k;
    double h0 = s->row[0].h, h12 = s->row[s->n - 1].h;
    check(fabs(h0 - 0.9057) <= 1e-4, "h(0)", h0, "0.9057 +- 1e-4");
    check(fabs(s->row[kmax].h - 0.985) <= 1e-3, "peak h", s->row[kmax].h, "0.985 +- 0.001");
    check(fabs(s->row[kmax].t - 0.82) <= 0.02, "t of peak", s->row[kmax].t, "0.82 +- 0.02");
    check(fabs(h12 - h0) < 2e-3, "|h(12) - h(0)|", fabs(h12 - h0), "< 0.002");
    double b4 = s->row[400].bound_cu / s->row[0].bound_cu;
    check(b4 < 1e-3, "bound copper left at t = 4 (fraction)", b4, "< 1e-3: all released");
    /* Fig. S6's inverse slopes of ln(h - h0); the paper reads them off a plot with two
     * digits, and our fit windows are a choice, hence the tolerance. */
    double tr1 = decay_time(s, 1.2, 2.5), tr2 = decay_time(s, 6.0, 12.0);
    check(fabs(tr1 - 0.54) < 0.03, "tau_r1 (fit over 1.2..2.5)", tr1, "0.54 +- 0.03, > tau_D = 0.41");
    check(fabs(tr2 - 5.2) < 0.3, "tau_r2 (fit over 6..12)", tr2, "5.2 +- 0.3");
}

static void check_conservation(const series *s)
{
    double cu0 = s->row[0].cu_total, a0 = s->row[0].acid_total, dcu = 0, da = 0;
    for (int k = 0; k < s->n; k++) {
        dcu = fmax(dcu, fabs(s->row[k].cu_total - cu0) / cu0);
        da = fmax(da, fabs(s->row[k].acid_total - a0) / a0);
    }
    check(dcu <= 1e-10, "copper drift (relative)", dcu, "<= 1e-10");
    check(da <= 1e-10, "acid drift (relative)", da, "<= 1e-10");
}

static void check_jacobian(const gel_config *cfg)
{
    gel1d *s;
    gel_error err;
    if (gel1d_create(cfg, &s, &err) != GEL_OK || gel1d_advance(s, 0.5, &err) != GEL_OK) {
        check(0, "run to t = 0.5", 0, err.msg);
        return;
    }
    double d = gel1d_jacobian_check(s);
    check(d >= 0 && d < 1e-6, "analytic vs finite-difference Jacobian (row-relative)", d, "< 1e-6");
    gel1d_free(&s);
}

int main(void)
{
    gel_config cfg;
    gel_config_defaults(&cfg);
    series s;
    run_series(&cfg, 12.0, 0.01, &s);
    check_paper_numbers(&s);
    check_conservation(&s);
    check_jacobian(&cfg);
    printf("steps %ld, rejected %ld, Newton iterations %ld\n", s.stats.steps, s.stats.rejected,
           s.stats.newton_iters);
    series_free(&s);
    return checks_result();
}
