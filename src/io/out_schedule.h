/* When a run stops to hand out snapshots: the output grid (row k at k * run.output_dt, the
 * last row exactly run.t_end) merged with the times the outputs (out_sink.h) ask for. Pure
 * arithmetic, no state of its own: the run loop (out_run.h) keeps the next row's index.
 *
 * A stop is never after the next row: a sink asks for a time at or before the next row
 * (a stop there), or after it (not before that row; INFINITY: no more). The run ends after
 * its last row, whatever the sinks still want. */
#ifndef OUT_SCHEDULE_H
#define OUT_SCHEDULE_H

#include "gel_config.h"

/* Where the run is when the sinks are asked for their next time. */
typedef struct {
    double now;     /* the simulation's time */
    double t_row;   /* the next row's time */
    long row;       /* the next row's index */
    long last_row;  /* the index of the run's last row (its time is t_end) */
} out_clock;

/* A stop of the run: its time and, if it is a row, the row's index (else -1). */
typedef struct {
    double t;
    long row;
    int last;       /* the run's last row */
} out_stop;

/* Row k's time: k * output_dt exactly as the product (no accumulated drift), the last row
 * t_end itself (a multiple within 1e-9 output_dt of t_end is that row). Returns 0 past the
 * last row. */
int out_grid_time(const gel_run_opts *r, long k, double *t);
/* The index of the last row. */
long out_grid_last(const gel_run_opts *r);
/* The first row after time t (t on the grid: the next one; the panel's live changes may
 * change output_dt between rows). */
long out_grid_row_after(const gel_run_opts *r, double t);

/* The clock at time now before row `row` (row past the last: t_row is INFINITY). */
out_clock out_schedule_clock(const gel_run_opts *r, long row, double now);
/* The same with the last row's index given (out_grid_last of r, kept by the run loop). */
out_clock out_schedule_clock_last(const gel_run_opts *r, long row, long last, double now);

/* The next stop, given the sinks' wanted times (want[i], from their next() at clock c): the
 * earliest of the next row and every want at or before it; a want at or before now is a stop
 * at now. Returns 0 when no row remains (the run is over). */
int out_schedule_next(const out_clock *c, const double *want, int n, out_stop *stop);

/* Whether a sink that wants time `want` is due at the stop. */
int out_schedule_due(double want, const out_stop *stop);

#endif
