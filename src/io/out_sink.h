/* An output of a run as a sink (CSV, profiles, VTK, checkpoints, frames and the movie, the
 * summary, the panel's record, a test's toy): it is asked at every stop of the run when it
 * wants its next snapshot (out_schedule.h), whether it needs the fields then, and is handed
 * the snapshot when due; finish() ends a run that reached its end, close() ends every run.
 * The run loop (out_run.h) forms the fields once per stop, only if a due sink needs them.
 * Only next() is required; a NULL entry does nothing.
 *
 * What an output is before the run (the paths it writes, how they are locked, the bytes it
 * will write) is the driver's: a row of main.c's OUTPUTS, checked before any sink exists. */
#ifndef OUT_SINK_H
#define OUT_SINK_H

#include <stddef.h>

#include "gel_fields.h"
#include "gel_outputs.h"
#include "gel_stats.h"
#include "io_error.h"
#include "out_schedule.h"
#include "sim.h"

/* What a due sink gets at a stop. fields is NULL unless a due sink asked for them. sim is
 * the state itself, for what saves it (checkpoints: gel_sim_snapshot_save); a sink never
 * advances or changes it. */
typedef struct {
    out_stop at;
    const gel_outputs *out;
    const gel_stats *stats;
    const gel_fields *fields;
    gel_sim *sim;
} out_snapshot;

typedef struct {
    const char *name;  /* the option, for messages: "--csv" */
    /* The time it wants next at clock c (out_schedule.h: at or before c->t_row, or later). */
    double (*next)(void *self, const out_clock *c);
    /* Whether it needs the fields at this stop (NULL: never). */
    int (*needs_fields)(void *self, const out_stop *at);
    io_status (*write)(void *self, const out_snapshot *snap, io_error *err);
    /* After the last stop of a run that reached its end: flush, finish (NULL: nothing). */
    io_status (*finish)(void *self, const out_snapshot *end, io_error *err);
    /* Ends the output and frees self, after any run (NULL: nothing to free). */
    io_status (*close)(void *self, io_error *err);
} out_sink_ops;

enum { OUT_SINKS_MAX = 16 };

typedef struct {
    const out_sink_ops *ops[OUT_SINKS_MAX];
    void *self[OUT_SINKS_MAX];
    int n;
} out_sinks;

/* The entries most sinks share: a snapshot at every output row; the fields always; only
 * at the end of the run (finish). */
double out_sink_every_row(void *self, const out_clock *c);
int out_sink_fields_always(void *self, const out_stop *at);
double out_sink_at_the_end(void *self, const out_clock *c);

/* Registers a sink; at a stop they are handed their snapshots in the order registered.
 * Returns IO_OK, or IO_EFAIL when full (self is then closed). */
io_status out_sinks_add(out_sinks *set, const out_sink_ops *ops, void *self, io_error *err);

/* finish() on every sink in order, up to the first error (returned). */
io_status out_sinks_finish(out_sinks *set, const out_snapshot *end, io_error *err);
/* close() on every sink (the set is then empty); the first error is returned. */
io_status out_sinks_close(out_sinks *set, io_error *err);

#endif
