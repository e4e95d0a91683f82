/* An output of a run as a sink (CSV, profiles, VTK, checkpoints, frames and the movie, the
 * summary, the panel's record, a test's toy): it is asked at every stop of the run when it
 * wants its next snapshot (out_schedule.h), whether it needs the fields then, and is handed
 * the snapshot when due; finish() ends a run that reached its end, close() ends every run.
 * The run loop (out_run.h) forms the fields once per stop, only if a due sink needs them.
 *
 * Before the run, size() and paths() let the driver check the disk space and the paths of
 * every output at once (main.c check_volume, check_paths, lock_outputs). Only next() and
 * write() are required; a NULL entry does nothing (size 0, no paths). */
#ifndef OUT_SINK_H
#define OUT_SINK_H

#include <stddef.h>

#include "gel_fields.h"
#include "gel_outputs.h"
#include "gel_stats.h"
#include "io_error.h"
#include "out_lock.h"
#include "out_paths.h"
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

/* A path an output writes, for out_paths_check and out_lock. */
typedef struct {
    out_path path;
    out_lock_mode lock;
} out_sink_path;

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
    /* The bytes it will write over the run of s, and what they are ("%.3g CSV rows"). */
    double (*size)(void *self, const gel_sim *s, char *what, size_t what_size);
    /* Its paths, at most max; returns their count. */
    int (*paths)(void *self, out_sink_path *p, int max);
} out_sink_ops;

enum { OUT_SINKS_MAX = 16, OUT_SINK_PATHS_MAX = 4 };

typedef struct {
    const out_sink_ops *ops[OUT_SINKS_MAX];
    void *self[OUT_SINKS_MAX];
    int n;
} out_sinks;

/* Registers a sink; at a stop they are handed their snapshots in the order registered.
 * Returns IO_OK, or IO_EFAIL when full (self is then closed). */
io_status out_sinks_add(out_sinks *set, const out_sink_ops *ops, void *self, io_error *err);

/* Sums size() over the set; what gets each sink's text, joined by ", ". */
double out_sinks_size(const out_sinks *set, const gel_sim *s, char *what, size_t what_size);
/* Every sink's paths, at most max; returns their count. */
int out_sinks_paths(const out_sinks *set, out_sink_path *p, int max);

/* finish() on every sink in order, up to the first error (returned). */
io_status out_sinks_finish(out_sinks *set, const out_snapshot *end, io_error *err);
/* close() on every sink (the set is then empty); the first error is returned. */
io_status out_sinks_close(out_sinks *set, io_error *err);

#endif
