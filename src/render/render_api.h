/* The renderer as a loadable module. OSMesa brings LLVM, whose start-up costs ~50 ms in
 * every process that links it; gelview therefore loads the renderer (libgelview-render.so,
 * render_job.h behind a table of functions) only when a run renders, and a CSV-only run
 * starts in a few milliseconds. */
#ifndef RENDER_API_H
#define RENDER_API_H

#include "render_job.h"

enum { GV_RENDER_API_VERSION = 1 };

typedef struct {
    int version; /* GV_RENDER_API_VERSION of the module */
    gel_status (*job_open)(const render_job_opts *o, const gel_sim *s, render_job **out,
                           gel_error *err);
    gel_status (*job_advance)(render_job *j, gel_sim *s, double t_out, gel_error *err);
    gel_status (*job_close)(render_job **j, gel_error *err);
    long (*job_frames)(const render_job *j);
    gel_status (*snapshot)(const gel_sim *s, const char *path, const char *preset,
                           const char *version, gel_error *err);
} gv_render_api;

/* The module's one exported symbol. */
#define GV_RENDER_API_SYMBOL "gelview_render_api"
const gv_render_api *gelview_render_api(void);

#endif
