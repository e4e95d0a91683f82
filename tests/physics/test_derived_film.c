/* The 2D film's derived quantities (derived.h) at the strong-acid preset's settings (nx =
 * 176, the reduced film without advection) and, for the flow, the full Biot film, against
 * the values docs/validation.md "Paper against gelview" table gives: the time the height maximum
 * leaves the centre, the reversal of the interface flow at x = Lambda/2, the right front's
 * position and speed, the lateral height range (also the weak preset's), and the mirror
 * symmetry of the fronts. */
#include <math.h>
#include <stdio.h>

#include "derived.h"
#include "film_support.h"
#include "sim.h"
#include "support.h"

static derived_result run_film(int full, int weak, double t_end)
{
    gel_config cfg = weak ? film_weak(128) : film_strong(176);
    cfg.model.lateral_mechanics = cfg.model.advection = full;
    cfg.run.t_end = t_end;
    return run_derived(&cfg);
}

int main(void)
{
    derived_result r = run_film(0, 0, 1.0);
    check_near("reduced film: centre-band peak h", r.h_peak, 1.01323, 1e-4);
    check_near("reduced film: t of the peak", r.t_peak, 0.3136, 2e-3);
    check_near("reduced film: maximum leaves the centre at", r.t_leave_centre, 0.345, 3e-3);
    check_near("reduced film: interface flow turns down at", r.t_flow_reversal, 0.241, 3e-3);
    check_near("reduced film: right front at t = 0.5, x/Lambda", r.front_x_right_at[0], 0.5181, 5e-4);
    check_near("reduced film: right front at t = 1, x/Lambda", r.front_x_right_at[2], 0.591, 2e-3);
    check_near("reduced film: front speed over 0.5-1, H/tau", r.front_speed_right, 269, 4);
    check(fabs(r.front_speed_left + r.front_speed_right) < 1e-6 * r.front_speed_right,
          "reduced film: fronts mirror-symmetric (left + right speed)",
          r.front_speed_left + r.front_speed_right, "0");
    check_near("reduced film: lateral range max", r.range_max, 0.0932, 3e-4);
    r = run_film(1, 0, 0.4);
    check_near("full film: interface flow turns down at", r.t_flow_reversal, 0.311, 4e-3);
    check_near("full film: maximum leaves the centre at", r.t_leave_centre, 0.345, 3e-3);
    r = run_film(0, 1, 9.5); /* the weak preset (nx = 128) past its largest lateral range */
    check_near("weak film: lateral range max", r.range_max, 0.00745, 5e-5);
    check_near("weak film: its time", r.t_range_max, 8.89, 0.02);
    return checks_result();
}
