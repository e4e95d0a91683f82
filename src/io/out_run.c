#include "out_run.h"

#include <math.h>

void out_run_init(out_run *r, gel_sim *s, out_sinks *sinks, long first_row)
{
    *r = (out_run){ .sim = s, .sinks = sinks, .next_row = first_row,
                    .last_row = out_grid_last(&gel_sim_config(s)->run),
                    .last_done = first_row - 1 };
}

/* Each sink's wanted time at the current clock; returns the clock. */
static out_clock ask(const out_run *r, double *want)
{
    out_clock c = out_schedule_clock_last(&gel_sim_config(r->sim)->run, r->next_row,
                                          r->last_row, gel_sim_time(r->sim));
    for (int i = 0; i < r->sinks->n; i++)
        want[i] = r->sinks->ops[i]->next(r->sinks->self[i], &c);
    return c;
}

static out_run_result sink_failed(out_run *r, io_status st)
{
    r->status = st;
    return OUT_RUN_SINK;
}

/* The fields, if a due sink needs them: NULL with st IO_OK if none does. */
static io_status fields_for(out_run *r, const unsigned char *due, gel_fields *f, int *have)
{
    *have = 0;
    for (int i = 0; i < r->sinks->n && !*have; i++)
        *have = due[i] && r->sinks->ops[i]->needs_fields &&
                r->sinks->ops[i]->needs_fields(r->sinks->self[i], &r->stop);
    if (!*have || gel_sim_fields(r->sim, f, &r->gerr) == GEL_OK)
        return IO_OK;
    *have = 0;
    return io_fail(&r->err, IO_EFAIL, "fields at t = %.9g: %s", gel_sim_time(r->sim),
                   r->gerr.msg);
}

/* Hands the stop's snapshot to every due sink, in order, up to the first failure. */
static out_run_result hand_out(out_run *r, const unsigned char *due, int any)
{
    if (!any)
        return OUT_RUN_STOP;
    gel_outputs out;
    gel_fields f;
    int have;
    gel_sim_outputs(r->sim, &out);
    io_status st = fields_for(r, due, &f, &have);
    out_snapshot snap = { .at = r->stop, .out = &out, .stats = gel_sim_stats(r->sim),
                          .fields = have ? &f : NULL, .sim = r->sim };
    for (int i = 0; i < r->sinks->n && st == IO_OK; i++)
        if (due[i] && r->sinks->ops[i]->write)
            st = r->sinks->ops[i]->write(r->sinks->self[i], &snap, &r->err);
    if (have)
        gel_fields_free(&f);
    return st == IO_OK ? OUT_RUN_STOP : sink_failed(r, st);
}

out_run_result out_run_step(out_run *r)
{
    double want[OUT_SINKS_MAX];
    unsigned char due[OUT_SINKS_MAX];
    out_clock c = ask(r, want);
    if (!out_schedule_next(&c, want, r->sinks->n, &r->stop))
        return OUT_RUN_END;
    if (r->stop.t > c.now && gel_sim_advance(r->sim, r->stop.t, &r->gerr) != GEL_OK)
        return OUT_RUN_SOLVER;
    if (r->stop.row >= 0) {
        r->next_row++;
        r->last_done = r->stop.row;
        r->rows++;
    }
    int any = 0;
    for (int i = 0; i < r->sinks->n; i++)
        any |= due[i] = want[i] <= r->stop.t;  /* out_schedule_due, inlined: every stop */
    return hand_out(r, due, any);
}

int out_run_next(out_run *r, out_stop *stop)
{
    double want[OUT_SINKS_MAX];
    out_clock c = ask(r, want);
    return out_schedule_next(&c, want, r->sinks->n, stop);
}

void out_run_resync(out_run *r)
{
    const gel_run_opts *run = &gel_sim_config(r->sim)->run;
    r->next_row = out_grid_row_after(run, gel_sim_time(r->sim));
    r->last_row = out_grid_last(run);
}

out_run_result out_run_all(out_run *r)
{
    out_run_result res;
    while ((res = out_run_step(r)) == OUT_RUN_STOP)
        ;
    return res;
}

out_snapshot out_run_snapshot(const out_run *r, gel_outputs *out)
{
    gel_sim_outputs(r->sim, out);
    return (out_snapshot){ .at = r->stop, .out = out, .stats = gel_sim_stats(r->sim),
                           .sim = r->sim };
}
