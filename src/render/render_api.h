/* The renderer as a loadable module. OSMesa brings LLVM, whose start-up is many times a
 * whole column run, in every process that links it; gelview therefore loads the renderer
 * (libgelview-render.so, render_job.h behind a table of functions) only when a run renders,
 * so that a CSV-only run starts at once. */
#ifndef RENDER_API_H
#define RENDER_API_H

#include <stddef.h>

#include "gel_config.h"
#include "gel_error.h"
#include "gel_fields.h"
#include "gel_outputs.h"
#include "grid1d.h"
#include "render_job.h"

enum { GV_RENDER_API_VERSION = 4 };

/* The module holds no solver: the driver's run loop hands it snapshots (render_snap: the
 * outputs and the fields) and the run's configuration, and it fills gel_error for the
 * driver. These are all that cross, so the two sides must lay them out alike: each side
 * lists the sizes and offsets as its compiler saw them, and a module built by another
 * version of gelview, or with other types, is refused. Add a type here when it starts to
 * cross. */
#define GV_RENDER_LAYOUT \
    sizeof(gel_config), offsetof(gel_config, model), offsetof(gel_config, front), \
    offsetof(gel_config, event), offsetof(gel_config, grid), offsetof(gel_config, solver), \
    offsetof(gel_config, run), offsetof(gel_config, render), \
    sizeof(gel_model), sizeof(gel_acid_front), sizeof(gel_event), sizeof(gel_grid_opts), \
    sizeof(gel_solver_opts), sizeof(gel_run_opts), sizeof(gel_render_opts), \
    sizeof(gel_grid1d), sizeof(gel_outputs), offsetof(gel_outputs, t), offsetof(gel_outputs, h), \
    sizeof(gel_error), offsetof(gel_error, t), offsetof(gel_error, msg), \
    sizeof(render_job_opts), offsetof(render_job_opts, version), \
    sizeof(render_snap), offsetof(render_snap, fields), \
    sizeof(gel_fields), offsetof(gel_fields, chem), offsetof(gel_fields, sp), sizeof(gel_chemistry)

typedef struct {
    const char *version;   /* the gelview version the module was built with */
    int api;               /* GV_RENDER_API_VERSION */
    int n_layout;
    const size_t *layout;  /* GV_RENDER_LAYOUT */
} gv_render_stamp;

typedef struct {
    int version;   /* GV_RENDER_API_VERSION of the module: first in every version */
    const gv_render_stamp *stamp;
    gel_status (*job_open)(const render_job_opts *o, const gel_config *cfg, double t0,
                           render_job **out, gel_error *err);
    double (*job_next)(render_job *j, double now, double t_row);
    int (*job_needs_fields)(const render_job *j, double t);
    gel_status (*job_write)(render_job *j, const render_snap *s, gel_error *err);
    gel_status (*job_close)(render_job **j, gel_error *err);
    long (*job_frames)(const render_job *j);
    gel_status (*snapshot)(const gel_config *cfg, const render_snap *s, const char *path,
                           const char *preset, const char *version, gel_error *err);
    /* ffmpeg and its encoder for --movie, before the run (sink.h) */
    gel_status (*movie_check)(const char *movie, gel_error *err);
} gv_render_api;

/* The module's one exported symbol. */
#define GV_RENDER_API_SYMBOL "gelview_render_api"
const gv_render_api *gelview_render_api(void);

#endif
