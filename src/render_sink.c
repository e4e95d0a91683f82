#include "render_sink.h"

#include <math.h>

static double sink_next(void *self, const out_clock *c)
{
    render_sink *r = self;
    return r->api->job_next(r->job, c->now, c->t_row);
}

static int sink_needs_fields(void *self, const out_stop *at)
{
    const render_sink *r = self;
    return r->api->job_needs_fields(r->job, at->t);
}

/* A frame that cannot be made fails the run, as a failed step does. */
static io_status sink_write(void *self, const out_snapshot *snap, io_error *err)
{
    render_sink *r = self;
    gel_error gerr;
    render_snap rs = { .out = snap->out, .fields = snap->fields };
    if (r->api->job_write(r->job, &rs, &gerr) == GEL_OK)
        return IO_OK;
    return io_fail(err, IO_EFAIL, "run failed at t = %.9g: %s", isnan(gerr.t) ? snap->at.t : gerr.t,
                   gerr.msg[0] ? gerr.msg : gel_status_name(gerr.code));
}

static const out_sink_ops RENDER_SINK = { .name = "--frames", .next = sink_next,
                                          .needs_fields = sink_needs_fields,
                                          .write = sink_write };

io_status render_sink_add(out_sinks *set, render_sink *r, io_error *err)
{
    return out_sinks_add(set, &RENDER_SINK, r, err);
}
