/* What the headless run loop does besides the CSV: profiles (--profiles), VTK files (--vtk),
 * checkpoints (--checkpoint, --checkpoint-every), stopping cleanly on SIGINT/SIGTERM, and
 * continuing a run from a checkpoint (--resume). The driver (main.c) calls, in this order:
 *
 *     run_hooks_open()       after gel_sim_create, before any output file is opened
 *     run_hooks_resumed()    whether the run continues a checkpoint (then row first_row, even
 *                            row 0, is in the CSV already or belongs to no new CSV)
 *     run_hooks_first_row()  the row to continue after (0 for a new run: write row 0)
 *     run_hooks_csv()        a resumed run's CSV, opened for appending (NULL: open as usual)
 *     run_hooks_add_sinks()  its outputs as sinks of the run loop (out_run.h)
 *     run_hooks_close()
 *
 * Like every io function these never print and never exit: they return an io_status with
 * one line in an io_error (io_error.h).
 *
 * Checkpoints are written every N output rows (row k with k % N == 0, default N = 100), at
 * the last row of the run, and after the row during which SIGINT or SIGTERM arrived; the
 * signal handlers (installed only when checkpointing) only set a flag, and the run then
 * stops with IO_ESIGINT or IO_ESIGTERM (gelview exits 130 or 143).
 *
 * --resume FILE refuses (IO_EINPUT) a checkpoint that is corrupt (bad magic, version, length
 * or checksum) or whose configuration differs from the one given now (naming the first key
 * that differs; run.t_end and render.* may differ). It continues from the checkpoint's row,
 * checkpointing to FILE unless --checkpoint names another file. The CSV:
 *   a file the checkpoint knows (the interrupted run's): it must still start with the bytes
 *     the checkpoint was written after (CRC-32, else IO_EINPUT); it is truncated to them and
 *     the new rows are appended, so that it reads as one uninterrupted run;
 *   a file that does not exist, or "-": a header, then the rows after the checkpoint's;
 *   an existing file when the checkpoint was written without one: refused (IO_EINPUT). */
#ifndef RUN_HOOKS_H
#define RUN_HOOKS_H

#include <signal.h>
#include <stddef.h>
#include <stdio.h>

#include "csv.h"
#include "io_error.h"
#include "out_sink.h"
#include "preset.h"
#include "sim.h"

typedef struct {
    const char *vtk_dir;           /* --vtk DIR (NULL: none) */
    const char *vtk_every;         /* --vtk-every N: an output every N rows (NULL: the rows
                                      nearest render.frame_every apart, run_hooks_vtk_every) */
    const char *checkpoint;        /* --checkpoint FILE (NULL: the --resume file, if any) */
    const char *checkpoint_every;  /* --checkpoint-every N (NULL: 100) */
    const char *resume;            /* --resume FILE (NULL: a new run) */
    const char *csv;               /* --csv: a path, "-" or NULL */
    const char *profiles;          /* --profiles FILE (NULL: none): profiles.h, at every row;
                                      a resumed run cuts it back to the checkpoint's time */
    const char *provenance;        /* the run's record for the VTK field data (NULL: none) */
} run_hooks_opts;

typedef struct run_hooks run_hooks;

/* The VTK cadence in output rows: --vtk-every N (1 if its text is bad: run_hooks_open refuses
 * it), else (o NULL or no --vtk-every) render.frame_every / run.output_dt rounded, at least 1,
 * so that ParaView gets the movie's frame times. */
long run_hooks_vtk_every(const run_hooks_opts *o, const gel_config *cfg);

/* The simulation of p->cfg, built before any output exists: a configuration the solver
 * refuses (GEL_EINVAL) is bad input blamed on the preset (IO_EINPUT); any other failure is
 * "PREFIXrun failed at t = 0: reason" (IO_EFAIL). Shared by the headless run and the panel. */
io_status run_sim_create(const preset *p, const char *prefix, gel_sim **s, io_error *err);

/* Checks the options, and for --resume reads and checks the checkpoint against p->cfg (the
 * preset with --set and --until now), loads it into s and prepares the CSV. Returns IO_OK,
 * IO_EINPUT (bad input: nothing was written) or IO_EFAIL, with one line in err. */
io_status run_hooks_open(const run_hooks_opts *o, const preset *p, gel_sim *s,
                         run_hooks **out, io_error *err);

long run_hooks_first_row(const run_hooks *h);
int run_hooks_resumed(const run_hooks *h);
FILE *run_hooks_csv(run_hooks *h);

/* The outputs of h as sinks of the run loop (out_run.h), after the CSV's (csv: its rows,
 * NULL without a CSV; flushed before a checkpoint): --profiles at every row, --vtk every
 * vtk_every rows and at the last (both from the stop's one snapshot of the fields), and the
 * checkpoint after every row: written every N rows, at the last, and after a signal, when
 * its write returns IO_ESIGINT/IO_ESIGTERM (the run loop then stops). h (NULL: nothing) is
 * the caller's to close, after the run. */
io_status run_hooks_add_sinks(run_hooks *h, out_sinks *set, csv_out *csv, io_error *err);

/* The flag the signal handlers set (NULL without --checkpoint: no handlers), for
 * gel_sim_set_stop_flag, so that a long row stops between two steps. */
const volatile sig_atomic_t *run_hooks_stop_flag(const run_hooks *h);

/* After an advance stopped on that flag (GEL_EINTR) past row k, the last row written: the
 * checkpoint of the state where the solver stopped, filed under row k (a resumed run
 * continues from there to row k + 1). Returns the signal's status with its message. */
io_status run_hooks_interrupted(run_hooks *h, gel_sim *s, long k, csv_out *csv, io_error *err);

/* Restores the signal handlers; closes nothing of the caller's (the CSV from run_hooks_csv
 * is the caller's to close). */
void run_hooks_close(run_hooks **h);

#endif
