/* One point of a sweep: a full run of its configuration in the calling thread (the core has
 * no global state, so threads may run points side by side), and its row of the sweep's CSV:
 *
 *   the axis values (exact: the shortest text that reads back to the same double), status
 *   (ok or failed), h0, h_peak, t_peak, swelling = h_peak - h0, t_release_50/90/99 (bound
 *   copper 50/90/99 % released), h_end, dw (hysteresis work), tau_r1, tau_r2 (the decay
 *   fits), strain_peak, strain_rate_mean, strain_rate_max, dW_uJ, power_mW_per_kg (the SI's
 *   sample figures), swelling_2 and t_peak_2 (the
 *   second acid step after an event: its h_peak - h at the event), in a sweep that can run
 *   a 2D film also t_max_leaves_centre, t_flow_reversal, qz_up_max, flow_sign_changes,
 *   range_max and t_range_max (h being the centre band's), then steps, rejected, reason
 *
 * with the derived quantities of derived.h (the definitions of --summary) at 10 significant
 * digits, an undefined one empty, and the reason of a failed point quoted. */
#ifndef SWEEP_POINT_H
#define SWEEP_POINT_H

#include <signal.h>

#include "derived.h"
#include "io_error.h"
#include "sweep_plan.h"

enum { SWEEP_ROW_MAX = 2048 };

typedef struct {
    int failed;
    derived_result r;
    long steps, rejected;
    char reason[IO_MSG_MAX];
} sweep_outcome;

/* Runs the point with values v to run.t_end through the same output times as a headless
 * run. IO_OK: *o is its result (a failed run included); IO_ESIGINT: *stop was set and the
 * run stopped early (no result). */
io_status sweep_run_point(const sweep_plan *pl, const double *v,
                          const volatile sig_atomic_t *stop, sweep_outcome *o);

typedef struct {
    const char *name, *unit;
} sweep_column;

/* The columns after the axes (status ... reason) with their units, in CSV order, into out
 * (at most max); returns how many pl's CSV has (the film's only if a point can be 2D). */
size_t sweep_quantities(const sweep_plan *pl, sweep_column *out, size_t max);

/* Resolves p's auto model options for what a row of pl shows (its quantity columns: heights
 * and times, release times, the hysteresis work, the film's flow), as every point's run does;
 * desc gets the model in words, for the sweep's record. */
void sweep_choose_model(const sweep_plan *pl, preset *p, char *desc, size_t size);

/* The bit of the quantity column `name` for sweep_plan.quantities (0: no such column, or one
 * that is always written: status, steps, rejected, reason); *known gets the names. */
unsigned long sweep_quantity_bit(const char *name, char *known, size_t size);

/* The header line and one row, each ending in a newline. */
void sweep_row_header(const sweep_plan *pl, char *buf, size_t size);
void sweep_row_format(const sweep_plan *pl, const double *v, const sweep_outcome *o,
                      char *buf, size_t size);
/* The point a row (one line, with its newline) belongs to: its index, or -1 if it is none of
 * pl's or not a whole row (every field counted and read: the status, numbers or empty
 * quantities, whole step counts, a quoted reason for a failed point only). */
long sweep_row_point(const sweep_plan *pl, const char *row);

#endif
