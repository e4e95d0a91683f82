/* The derived quantities (derived.h): exact cases on synthetic probes (peak, release
 * times, decay fit, hysteresis integral, flow sign changes, the centre's curvature and the
 * lateral range), then the shipped 1D presets against the values the README's "Paper against
 * gelview" table gives, with the tolerances stated there.
 * usage: test_derived STRONG_1D WEAK_1D */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "derived.h"
#include "preset.h"
#include "sim.h"
#include "support.h"

static const double PI = 3.14159265358979323846;

/* h = 0.9 + 0.05 sin(pi t / 2), p_avg = -cos(pi t / 2), bound copper 0.018 (1 - t / 2),
 * q_z = cos(pi t); 2D: one mode, re_1 = 0.01 (t - 0.3), so the centre is the maximum
 * until t = 0.3. */
static double modes_re[2], modes_im[2];

static void synthetic(void *ctx, double t, gel_probe *p)
{
    int film = *(const int *)ctx;
    *p = (gel_probe){ .t = t, .h = 0.9 + 0.05 * sin(PI * t / 2),
                      .dhdt = 0.05 * PI / 2 * cos(PI * t / 2), .bound_cu = 0.018 * (1 - t / 2),
                      .p_avg = -cos(PI * t / 2), .qz = cos(PI * t) };
    if (film) {
        modes_re[1] = 0.01 * (t - 0.3);
        *p = (gel_probe){ .t = p->t, .h = p->h, .dhdt = p->dhdt, .bound_cu = p->bound_cu,
                          .p_avg = p->p_avg, .qz = p->qz, .nm = 2, .Lambda = 2500,
                          .h_re = modes_re, .h_im = modes_im };
    }
}

static void run_synthetic(int film, derived_result *r)
{
    gel_config cfg;
    gel_config_defaults(&cfg);
    cfg.dimension = film ? 2 : 1;
    cfg.run.t_end = 2;
    gel_derived *d;
    gel_error err;
    if (gel_derived_create(&cfg, &d, &err) != GEL_OK) {
        check(0, "gel_derived_create", 0, err.msg);
        return;
    }
    gel_derived_step(d, 0, 0, synthetic, &film, &err);
    for (int k = 0; k < 137; k++) /* uneven steps that end past t_end */
        gel_derived_step(d, k * 0.0147, (k + 1) * 0.0147, synthetic, &film, &err);
    gel_derived_result(d, r);
    gel_derived_free(&d);
}

static void check_synthetic(void)
{
    derived_result r;
    run_synthetic(0, &r);
    check(fabs(r.h_peak - 0.95) < 1e-10, "synthetic: peak h", r.h_peak, "0.95");
    check(fabs(r.t_peak - 1) < 1e-6, "synthetic: t of the peak", r.t_peak, "1 +- 1e-6");
    check(fabs(r.t_release[0] - 1) < 1e-9 && fabs(r.t_release[2] - 1.98) < 1e-9,
          "synthetic: 50 % and 99 % released at", r.t_release[0], "1 and 1.98");
    /* -integral of p dh = 0.05 pi/2 integral_0^2 cos^2(pi t / 2) dt */
    check(fabs(r.dw - 0.025 * PI) < 1e-9, "synthetic: dw", r.dw, "0.025 pi");
    check(fabs(r.dw_without_offset - (r.dw - 0.8 * (r.h_end - r.h0))) < 1e-15,
          "synthetic: dw without K phi_p^2/2", r.dw_without_offset, "dw - 0.8 (h_end - h0)");
    check(fabs(r.t_end - 2) < 1e-15, "synthetic: read up to t_end", r.t_end, "2");
    run_synthetic(1, &r);
    check(r.n_flow_signs == 2 && fabs(r.t_flow_sign[0] - 0.5) < 1e-6 &&
              fabs(r.t_flow_sign[1] - 1.5) < 1e-6,
          "synthetic: q_z = cos(pi t) changes sign at", r.t_flow_sign[0], "0.5 and 1.5");
    check(fabs(r.t_flow_reversal - 0.5) < 1e-6, "synthetic: reversal", r.t_flow_reversal, "0.5");
    check(fabs(r.t_leave_centre - 0.3) < 1e-9, "synthetic: maximum leaves the centre",
          r.t_leave_centre, "0.3");
    check(fabs(r.range_max - 4 * 0.01 * 1.7) < 1e-9, "synthetic: lateral range", r.range_max,
          "4 |re_1(2)| = 0.068");
}

/* ---- the 1D scenes: the shipped presets */

static derived_result run_preset(const char *path)
{
    gel_config cfg;
    preset_error e;
    derived_result r;
    memset(&r, 0, sizeof r);
    if (preset_config_load(path, &cfg, &e) != IO_OK) {
        check(0, "preset", 0, e.msg);
        return r;
    }
    return run_derived(&cfg);
}

static void check_strong(const char *path)
{
    derived_result r = run_preset(path);
    check_near("strong 1D: h(0)", r.h0, 0.9057, 1e-4);
    check_near("strong 1D: peak h", r.h_peak, 0.98507, 5e-5);
    check_near("strong 1D: t of the peak", r.t_peak, 0.819, 1e-3);
    check_near("strong 1D: 90 % of the bound copper released at", r.t_release[1], 0.793, 1e-3);
    check_near("strong 1D: tau_r1 (1.2 - 2.5)", r.fit[0].tau, 0.543, 2e-3);
    check_near("strong 1D: tau_r2 (6 - 12)", r.fit[1].tau, 5.22, 0.03);
    check(r.fit[1].tau_local_max > 2 * r.fit[1].tau_local_min, "strong 1D: no straight section "
          "late (local time scale max / min)", r.fit[1].tau_local_max / r.fit[1].tau_local_min,
          "> 2");
    check_near("strong 1D: dw", r.dw, 1.172e-3, 1e-5);
    check_near("strong 1D: dw, loop sampled 0.12 apart", r.dw_coarse, 6.82e-4, 1e-5);
    check_near("strong 1D: power density, mW/kg", r.power_mW_per_kg, 22.9, 0.2);
    check_near("strong 1D: mean strain rate, 1/s", r.strain_rate_mean, 0.0428, 2e-4);
    check_near("strong 1D: max strain rate, 1/s", r.strain_rate_max, 0.0713, 3e-4);
}

static void check_weak(const char *path)
{
    derived_result r = run_preset(path);
    check(r.n_segments == 2, "weak 1D: acid steps", r.n_segments, "2");
    check_near("weak 1D: swelling of the first step, H", r.seg[0].swelling, 1.275e-3, 1e-5);
    check_near("weak 1D: swelling of the second step, H", r.seg[1].swelling, 5.732e-3, 2e-5);
    check_near("weak 1D: dw", r.dw, 1.984e-3, 1e-5);
    check_near("weak 1D: dw without K phi_p^2/2 in p_avg", r.dw_without_offset, -1.582e-4, 2e-6);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: test_derived STRONG_1D WEAK_1D (the presets)\n");
        return 2;
    }
    check_synthetic();
    check_strong(argv[1]);
    check_weak(argv[2]);
    return checks_result();
}
