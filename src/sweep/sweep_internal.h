/* Shared by the sweep command's files: its options and the engines behind them. */
#ifndef SWEEP_INTERNAL_H
#define SWEEP_INTERNAL_H

#include <signal.h>

#include "io_error.h"
#include "sweep_plan.h"
#include "sweep_rows.h"

typedef enum { MODE_RUN, MODE_JOBS, MODE_SBATCH, MODE_COLLECT, MODE_POINT } sweep_mode;

typedef struct {
    sweep_mode mode;
    int argc;                  /* the command line after "gelview", for the record */
    char **argv;
    const char *file;          /* the sweep file */
    const char *result;        /* --point: its result file */
    const char *sets[SWEEP_MAX_AXES];  /* --point: KEY=VALUE of every axis */
    int n_sets;
    int threads;               /* points at once (0: every core) */
    int quiet;
    char csv[SWEEP_PATH_MAX];  /* the sweep's CSV */
    char parts[SWEEP_PATH_MAX + 8];  /* CSV.parts: the results of --jobs */
} sweep_opts;

/* Every point without a row in the CSV, in-process on o->threads threads, with progress on
 * stderr; SIGINT/SIGTERM stop it cleanly (IO_ESIGINT/IO_ESIGTERM). */
io_status sweep_local(const sweep_opts *o, const sweep_plan *pl, io_error *err);

/* --jobs and --sbatch (to stdout), --point and --collect. */
io_status sweep_jobs(const sweep_opts *o, const sweep_plan *pl, io_error *err);
io_status sweep_point_job(const sweep_opts *o, const sweep_plan *pl, io_error *err);
io_status sweep_collect(const sweep_opts *o, const sweep_plan *pl, io_error *err);

/* The sweep's record (provenance.h) beside its CSV, CSV.meta.json: the version, date,
 * command line, the sweep file's text, the base preset as applied ([set] included), the
 * axes, the solver settings and the columns with their units. */
io_status sweep_write_meta(const sweep_opts *o, const sweep_plan *pl, io_error *err);

/* Whether the CSV's record (if it has one that says) was made with pl's configuration
 * (config_id: the base preset with [set]): IO_OK, or IO_EINPUT for another sweep's rows. */
io_status sweep_check_meta(const sweep_opts *o, const sweep_plan *pl, io_error *err);

/* SIGINT/SIGTERM set the flag (a second one exits at once: rows on disk are whole). */
const volatile sig_atomic_t *sweep_signals_install(void);
void sweep_signals_restore(void);
io_status sweep_signal_status(io_error *err);

#endif
