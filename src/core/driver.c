#include "driver.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

gel_status gel_driver_init(gel_driver *d, const gel_driver_parts *parts, int n, double event_time,
                           gel_stats *stats, gel_error *err)
{
    *d = (gel_driver){ .parts = *parts, .stats = stats, .n = n, .event_time = event_time,
                       .event_pending = !isnan(event_time) };
    d->y_out = calloc((size_t)n, sizeof(double));  /* an initial state may set only some */
    d->y_work = calloc((size_t)n, sizeof(double));
    if (!d->y_out || !d->y_work)
        return gel_fail(err, GEL_ENOMEM, NAN, "driver: out of memory");
    return GEL_OK;
}

void gel_driver_free(gel_driver *d)
{
    free(d->y_out);
    free(d->y_work);
    d->y_out = d->y_work = NULL;
}

void gel_driver_restart(gel_driver *d, const double *y, double t)
{
    ode_restart(d->integ, y, t);
    if (d->parts.restarted)
        d->parts.restarted(d->parts.ctx);
    if (y != d->y_out)
        memcpy(d->y_out, y, sizeof(double) * (size_t)d->n);
    d->t_out = t;
    d->y_out_fresh = 1;
    d->parts.outputs_changed(d->parts.ctx);
}

void gel_driver_keep_output_state(gel_driver *d)
{
    if (!d->y_out_fresh) {
        ode_interpolate(d->integ, d->t_out, d->y_out);
        d->y_out_fresh = 1;
    }
}

const double *gel_driver_state(gel_driver *d)
{
    gel_driver_keep_output_state(d);
    return d->y_out;
}

/* The output time moves to t; its state is formed now unless the parts read it lazily. */
static void move_output(gel_driver *d, double t)
{
    if (d->parts.lazy_output) {
        if (t != d->t_out) {
            d->t_out = t;
            d->y_out_fresh = 0;
        }
    } else {
        ode_interpolate(d->integ, t, d->y_out);
        d->t_out = t;
        d->y_out_fresh = 1;
    }
}

/* The output time moves to where the integrator stands (the end of its last step). */
static gel_status stop_here(gel_driver *d, gel_error *err)
{
    double t = ode_get_time(d->integ);
    d->y_out_fresh = 0;
    move_output(d, t);
    d->parts.outputs_changed(d->parts.ctx);
    return gel_fail(err, GEL_EINTR, d->t_out, "stopped on request at t = %.9g", d->t_out);
}

static gel_status step_to(gel_driver *d, double t_target, double t_stop, gel_error *err)
{
    while (ode_get_time(d->integ) < t_target) {
        if (d->stop && *d->stop && ode_get_time(d->integ) > d->t_out)
            return stop_here(d, err);
        if (d->parts.lazy_output)
            gel_driver_keep_output_state(d);
        gel_status st = ode_step(d->integ, t_stop, err);
        if (d->parts.stepped)
            d->parts.stepped(d->parts.ctx, st);
        if (st != GEL_OK)
            return st;
        if (d->hook) {
            ode_step_points p = ode_get_last_step(d->integ);
            d->hook(d->hook_ctx, p.t_old, p.t);
        }
    }
    return GEL_OK;
}

/* The acid replacement of model.md, applied by the parts to the integrator's state; the
 * integrator restarts there. */
static gel_status apply_event(gel_driver *d, gel_error *err)
{
    memcpy(d->y_work, ode_get_state(d->integ), sizeof(double) * (size_t)d->n);
    gel_status st = d->parts.event(d->parts.ctx, d->y_work, err);
    if (st != GEL_OK)
        return st;
    gel_driver_restart(d, d->y_work, d->event_time);
    d->event_pending = 0;
    return GEL_OK;
}

gel_status gel_driver_advance(gel_driver *d, double t_out, gel_error *err)
{
    if (!(t_out >= d->t_out))
        return gel_fail(err, GEL_EINVAL, d->t_out, "advance: t_out = %g is before t = %g", t_out,
                        d->t_out);
    gel_status st = GEL_OK;
    if (d->event_pending && t_out >= d->event_time) {
        st = step_to(d, d->event_time, d->event_time, err);
        if (st == GEL_OK)
            st = apply_event(d, err);
        if (st != GEL_OK)
            return st;
    }
    double t_stop = d->event_pending ? d->event_time : INFINITY;
    if ((st = step_to(d, t_out, t_stop, err)) != GEL_OK)
        return st;
    move_output(d, t_out);
    d->parts.outputs_changed(d->parts.ctx);
    return GEL_OK;
}

/* ---- checkpoints */

static size_t head_size(const gel_driver *d)
{
    return 2 + (d->parts.snap_head ? d->parts.snap_head(d->parts.ctx) : 0);
}

size_t gel_driver_snapshot_size(const gel_driver *d)
{
    return head_size(d) + GEL_STATS_PACKED + ode_snapshot_size(d->integ) +
           (d->parts.snap_tail ? d->parts.snap_tail(d->parts.ctx) : 0);
}

void gel_driver_snapshot_save(gel_driver *d, double *buf)
{
    size_t head = head_size(d), integ = head + GEL_STATS_PACKED;
    buf[0] = d->t_out;
    buf[1] = d->event_pending;
    gel_stats_pack(d->stats, buf + head);
    ode_snapshot_save(d->integ, buf + integ);
    if (d->parts.snap_save)
        d->parts.snap_save(d->parts.ctx, buf + 2, buf + integ + ode_snapshot_size(d->integ));
}

void gel_driver_snapshot_load(gel_driver *d, const double *buf)
{
    size_t head = head_size(d), integ = head + GEL_STATS_PACKED;
    d->t_out = buf[0];
    d->event_pending = buf[1] != 0;
    gel_stats_unpack(d->stats, buf + head);
    ode_snapshot_load(d->integ, buf + integ);
    if (d->parts.snap_load)
        d->parts.snap_load(d->parts.ctx, buf + 2, buf + integ + ode_snapshot_size(d->integ));
    d->y_out_fresh = 0;
    if (!d->parts.lazy_output)
        gel_driver_keep_output_state(d);
    d->parts.outputs_changed(d->parts.ctx);
}
