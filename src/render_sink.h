/* The loaded renderer's job (render_api.h) as a sink of the run loop (io/out_sink.h): the
 * driver's side of the module boundary, where snapshots cross and the simulation does not. */
#ifndef RENDER_SINK_H
#define RENDER_SINK_H

#include "out_sink.h"
#include "render_api.h"

typedef struct {
    const gv_render_api *api;
    render_job *job;  /* the caller's, to close after the run */
} render_sink;

/* Registers r (kept by the caller for the run's life) in set. */
io_status render_sink_add(out_sinks *set, render_sink *r, io_error *err);

#endif
