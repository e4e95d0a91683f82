/* The run driver every discretization shares (the column, the film): the integrator, the
 * output time and state, the acid event, the stop flag, the step hook and the checkpoint's
 * header. A discretization embeds one gel_driver, creates its integrator, and gives the
 * driver its own few parts (gel_driver_parts); the driver owns the rest of the run's life:
 *
 *     advance to t_out: steps to the event (if any), applies it, restarts there, steps on,
 *         forms the output state (now, or lazily when first read) and refreshes the outputs;
 *     restart at (y, t);  stop between two steps when the flag is set;
 *     snapshot: [t_out, event pending, the parts' head, the stats], the integrator, the
 *         parts' tail. */
#ifndef DRIVER_H
#define DRIVER_H

#include <signal.h>
#include <stddef.h>

#include "gel_error.h"
#include "gel_probe.h"
#include "gel_stats.h"
#include "ode.h"

typedef struct {
    void *ctx;
    /* The output state or time changed (a restart, an output time, a stop, a load): refresh
     * what is computed from it. */
    void (*outputs_changed)(void *ctx);
    /* Called by a restart before outputs_changed: caches of the old state are stale. NULL:
     * nothing. */
    void (*restarted)(void *ctx);
    /* The acid event on the state y at the event's time (the driver restarts there). */
    gel_status (*event)(void *ctx, double *y, gel_error *err);
    /* After every step the integrator took, with its status, before the step hook. NULL:
     * nothing. */
    void (*stepped)(void *ctx, gel_status st);
    /* 1: the output state is formed from the dense output when first read (gel_driver_state)
     * or before the integrator leaves its step; 0: at every output time. */
    int lazy_output;
    /* Checkpoint extras: head values after the event flag, tail values after the
     * integrator's (counts, and their save/load; NULL when none). */
    size_t (*snap_head)(const void *ctx);
    size_t (*snap_tail)(const void *ctx);
    void (*snap_save)(void *ctx, double *head, double *tail);
    void (*snap_load)(void *ctx, const double *head, const double *tail);
} gel_driver_parts;

typedef struct {
    gel_driver_parts parts;
    ode_integrator *integ;          /* the discretization's, freed by it */
    gel_stats *stats;               /* the integrator's counters */
    int n;
    double *y_out;                  /* the state at t_out (when y_out_fresh) */
    double *y_work;                 /* scratch state for the event */
    double t_out;
    int y_out_fresh;
    int event_pending;
    double event_time;
    const volatile sig_atomic_t *stop;
    gel_step_hook hook;
    void *hook_ctx;
} gel_driver;

/* Allocates the states of n values (y_out holds the initial state once given to
 * gel_driver_restart). event_time: NaN for no event. */
gel_status gel_driver_init(gel_driver *d, const gel_driver_parts *parts, int n, double event_time,
                           gel_stats *stats, gel_error *err);
void gel_driver_free(gel_driver *d);

/* The integrator restarts at (y, t), which becomes the output state. */
void gel_driver_restart(gel_driver *d, const double *y, double t);
gel_status gel_driver_advance(gel_driver *d, double t_out, gel_error *err);
/* The state at t_out (formed now if it was not). */
const double *gel_driver_state(gel_driver *d);
/* Forms the output state if it was not (before anything changes the integrator's step). */
void gel_driver_keep_output_state(gel_driver *d);

size_t gel_driver_snapshot_size(const gel_driver *d);
void gel_driver_snapshot_save(gel_driver *d, double *buf);
void gel_driver_snapshot_load(gel_driver *d, const double *buf);

#endif
