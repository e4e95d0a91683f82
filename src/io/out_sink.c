#include "out_sink.h"

#include <stdio.h>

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

double out_sinks_size(const out_sinks *set, const gel_sim *s, char *what, size_t what_size)
{
    double bytes = 0;
    size_t len = 0;
    what[0] = '\0';
    for (int i = 0; i < set->n; i++) {
        char one[96] = "";
        if (!set->ops[i]->size)
            continue;
        bytes += set->ops[i]->size(set->self[i], s, one, sizeof one);
        if (one[0] && len < what_size)
            len += (size_t)snprintf(what + len, what_size - len, "%s%s", len ? ", " : "", one);
    }
    return bytes;
}

int out_sinks_paths(const out_sinks *set, out_sink_path *p, int max)
{
    int n = 0;
    for (int i = 0; i < set->n; i++)
        if (set->ops[i]->paths)
            n += set->ops[i]->paths(set->self[i], p + n, max - n);
    return n;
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
