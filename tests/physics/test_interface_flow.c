/* The vertical fluid flux at the gel's surface over x = Lambda/2 (the CSV's qz_interface),
 * which the README's flow reversal rests on: at the default tolerance it must follow a
 * tight-tolerance run to within 5 % of its largest value, with the same sign changes and the
 * same reversal (up, then down).
 * Formed from the derivative of the dense output (-d_z p' + du_z/dt) it missed the tight
 * run by half its largest value at the default tolerance (README); from the discrete mass
 * balance it needs no such difference.
 * A coarse film (nx = 64) to t = 0.5 keeps this fast; both mechanics are checked, the full
 * Biot film (whose flux has a du_x/dt term) and the reduced film the presets run. */
#include <math.h>
#include <stdio.h>

#include "film_support.h"
#include "support.h"

enum { ROWS = 51 }; /* t = 0, 0.01, ..., 0.5 */

static void run_flux(gel_config cfg, double rtol, double *qz)
{
    cfg.solver.rtol = rtol;
    gel2d *s = film_create_or_die(&cfg);
    for (int k = 0; k < ROWS; k++) {
        film_advance_or_die(s, 0.01 * k);
        gel_outputs o;
        gel2d_outputs_get(s, &o);
        qz[k] = o.qz_interface;
    }
    gel2d_free(&s);
}

static int sign_changes(const double *qz)
{
    int n = 0;
    for (int k = 1; k < ROWS; k++)
        n += qz[k] * qz[k - 1] < 0;
    return n;
}

/* The reversal: q_z turns from up to down after its largest upward value (rows linearly
 * interpolated). */
static double reversal(const double *qz)
{
    int kmax = 0;
    for (int k = 0; k < ROWS; k++)
        if (qz[k] > qz[kmax])
            kmax = k;
    for (int k = kmax + 1; k < ROWS; k++)
        if (qz[k] <= 0)
            return 0.01 * (k - 1 + qz[k - 1] / (qz[k - 1] - qz[k]));
    return NAN;
}

static void check_mechanics(int lateral, const char *name)
{
    gel_config cfg = film_strong(64);
    cfg.model.lateral_mechanics = lateral;
    double qd[ROWS], qt[ROWS], peak = 0, diff = 0;
    run_flux(cfg, cfg.solver.rtol, qd);
    run_flux(cfg, 1e-7, qt);
    for (int k = 0; k < ROWS; k++) {
        peak = fmax(peak, fabs(qt[k]));
        diff = fmax(diff, fabs(qd[k] - qt[k]));
    }
    char what[128];
    snprintf(what, sizeof what, "%s: max |q_z(default) - q_z(rtol 1e-7)| / max |q_z|", name);
    check(diff <= 0.05 * peak, what, diff / peak, "<= 0.05");
    snprintf(what, sizeof what, "%s: sign changes of q_z, default minus tight", name);
    check(sign_changes(qd) == sign_changes(qt), what, sign_changes(qd) - sign_changes(qt), "0");
    snprintf(what, sizeof what, "%s: |t of the reversal, default - tight|", name);
    check(fabs(reversal(qd) - reversal(qt)) < 2e-3, what, fabs(reversal(qd) - reversal(qt)),
          "< 2e-3");
    snprintf(what, sizeof what, "%s: t of the reversal (tight)", name);
    check(reversal(qt) > 0.15 && reversal(qt) < 0.5, what, reversal(qt), "in (0.15, 0.5)");
}

int main(void)
{
    check_mechanics(1, "full film");
    check_mechanics(0, "reduced film");
    return checks_result();
}
