#include "out_sink.h"

#include <math.h>
#include <stdio.h>

double out_sink_every_row(void *self, const out_clock *c)
{
    (void)self;
    return c->t_row;
}

int out_sink_fields_always(void *self, const out_stop *at)
{
    (void)self;
    (void)at;
    return 1;
}

double out_sink_at_the_end(void *self, const out_clock *c)
{
    (void)self;
    (void)c;
    return INFINITY;
}

io_status out_sinks_add(out_sinks *set, const out_sink_ops *ops, void *self, io_error *err)
{
    if (set->n == OUT_SINKS_MAX) {
        io_error ignored;
        if (ops->close)
            ops->close(self, &ignored);
        return io_fail(err, IO_EFAIL, "%s: more than %d outputs", ops->name, OUT_SINKS_MAX);
    }
    set->ops[set->n] = ops;
    set->self[set->n++] = self;
    return IO_OK;
}

io_status out_sinks_finish(out_sinks *set, const out_snapshot *end, io_error *err)
{
    io_status st;
    for (int i = 0; i < set->n; i++)
        if (set->ops[i]->finish && (st = set->ops[i]->finish(set->self[i], end, err)))
            return st;
    return IO_OK;
}

io_status out_sinks_close(out_sinks *set, io_error *err)
{
    io_status first = IO_OK;
    io_error e;
    for (int i = 0; i < set->n; i++) {
        io_status st = set->ops[i]->close ? set->ops[i]->close(set->self[i], &e) : IO_OK;
        if (st && !first) {
            first = st;
            *err = e;
        }
    }
    set->n = 0;
    return first;
}
