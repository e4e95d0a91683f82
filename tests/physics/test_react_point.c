/* react_point on the default chemistry at one point (model.md's exchange, r phi* ~ 450): the
 * state after dt = 0.05 against classical RK4 with 20000 small steps (stable and accurate
 * there: 450 * 2.5e-6 << 2.8), conservation of c + b and a + beta, and a long step (dt = 5,
 * 2000 times the reaction time) that must end at the chemical equilibrium R = 0. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "react_point.h"
#include "species.h"
#include "support.h"

enum { N = GEL_SP_DEFAULT_COUNT };

static void rk4(const gel_chemistry *ch, const gel_model *m, double *v, double dt, int steps)
{
    double h = dt / steps, k[4][N], w[N];
    for (int s = 0; s < steps; s++) {
        for (int st = 0; st < 4; st++) {
            double c = st == 0 ? 0 : st == 3 ? h : 0.5 * h;
            for (int i = 0; i < N; i++)
                w[i] = v[i] + (st ? c * k[st - 1][i] : 0);
            ch->react(ch, m, w, k[st], NULL);
        }
        for (int i = 0; i < N; i++)
            v[i] += h / 6 * (k[0][i] + 2 * k[1][i] + 2 * k[2][i] + k[3][i]);
    }
}

int main(void)
{
    gel_config cfg;
    gel_config_defaults(&cfg);
    const gel_chemistry *ch = gel_chemistry_default();
    const react_point_opts o = { .rtol = 1e-9, .atol = 1e-13, .max_substeps = 10000 };
    /* acid has just arrived at a cell still loaded with copper */
    const double v0[N] = { [GEL_SP_C] = 0.0, [GEL_SP_A] = 0.004, [GEL_SP_B] = 0.018, [GEL_SP_BETA] = 0.0 };
    double v[N], ref[N], err_max = 0;
    gel_error err;
    memcpy(v, v0, sizeof v);
    memcpy(ref, v0, sizeof v);
    gel_status st = react_point_advance(ch, &cfg.model, v, 0.05, &o, &err);
    check(st == GEL_OK, "react_point over dt = 0.05", st, "GEL_OK");
    rk4(ch, &cfg.model, ref, 0.05, 20000);
    for (int i = 0; i < N; i++)
        err_max = fmax(err_max, fabs(v[i] - ref[i]));
    check(err_max < 1e-10, "max |v - v_RK4| after dt = 0.05", err_max, "< 1e-10");
    check(fabs(ref[GEL_SP_B] - v0[GEL_SP_B]) > 1e-3, "the exchange moved b (not a trivial test)",
          fabs(ref[GEL_SP_B] - v0[GEL_SP_B]), "> 1e-3");
    double dcu = fabs(v[GEL_SP_C] + v[GEL_SP_B] - v0[GEL_SP_C] - v0[GEL_SP_B]);
    double dacid = fabs(v[GEL_SP_A] + v[GEL_SP_BETA] - v0[GEL_SP_A] - v0[GEL_SP_BETA]);
    check(fmax(dcu, dacid) < 1e-15, "c + b and a + beta conserved", fmax(dcu, dacid), "< 1e-15");

    double R[N];
    memcpy(v, v0, sizeof v);
    st = react_point_advance(ch, &cfg.model, v, 5.0, &o, &err);
    ch->react(ch, &cfg.model, v, R, NULL);
    double rmax = 0;
    for (int i = 0; i < N; i++)
        rmax = fmax(rmax, fabs(R[i]));
    check(st == GEL_OK && rmax < 1e-9, "after dt = 5: |R| at the end (equilibrium)", rmax, "< 1e-9");
    printf("react_point: error %.2e vs RK4, |R| %.2e at equilibrium\n", err_max, rmax);
    return checks_result();
}
