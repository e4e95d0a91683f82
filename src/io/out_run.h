/* The one run loop: advances the simulation to the schedule's next stop (out_schedule.h) and
 * hands each due sink (out_sink.h) its snapshot, the fields formed once per stop and only if
 * a due sink needs them. The headless run, the sweep's points and the panel's worker step
 * their runs through it; none of them advances the simulation itself. */
#ifndef OUT_RUN_H
#define OUT_RUN_H

#include "out_sink.h"

typedef enum {
    OUT_RUN_STOP,    /* a stop was made and its snapshots handed out */
    OUT_RUN_END,     /* no row remains: the run is over */
    OUT_RUN_SOLVER,  /* the advance failed: gerr (GEL_EINTR: stopped by the stop flag) */
    OUT_RUN_SINK     /* a sink failed or asked to stop: status and err */
} out_run_result;

typedef struct {
    gel_sim *sim;
    out_sinks *sinks;
    long next_row;   /* the row the next stops lead to */
    long last_row;   /* the run's last row (its configuration's, at init and resync) */
    long last_done;  /* the last row reached (first_row - 1 before any) */
    long rows;       /* rows handed out */
    out_stop stop;   /* the last stop made */
    io_status status;
    io_error err;    /* OUT_RUN_SINK's */
    gel_error gerr;  /* OUT_RUN_SOLVER's */
} out_run;

/* A run of s from row first_row (0: a new run; a resumed one continues after its row k:
 * k + 1) into sinks (the caller's, possibly empty). */
void out_run_init(out_run *r, gel_sim *s, out_sinks *sinks, long first_row);

/* The next stop, without making it (the panel paces its stops); 0: no row remains. */
int out_run_next(out_run *r, out_stop *stop);

/* After a live change of the configuration: the next row is the first after the current
 * time, the last row the new configuration's (run.output_dt, run.t_end may have changed). */
void out_run_resync(out_run *r);

/* One stop: the next time the schedule gives, the snapshots handed out. */
out_run_result out_run_step(out_run *r);

/* Steps to the end or the first failure; returns the last result. */
out_run_result out_run_all(out_run *r);

/* The snapshot at the current time without fields, as finish() gets it. */
out_snapshot out_run_snapshot(const out_run *r, gel_outputs *out);

#endif
