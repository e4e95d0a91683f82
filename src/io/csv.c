#include "csv.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "output_table.h"

static io_status flushed(FILE *f, const char *name, io_error *err)
{
    if (fflush(f) == 0 && !ferror(f))
        return IO_OK;
    return io_fail(err, IO_EFAIL, "cannot write %s: %s", name, strerror(errno));
}

io_status csv_write_header(FILE *f, const char *name, io_error *err)
{
    size_t n;
    const gel_output_desc *t = gel_output_table(&n);
    for (size_t i = 0; i < n; i++)
        fprintf(f, "%s%s", t[i].name, i + 1 < n ? "," : "\n");
    return flushed(f, name, err);
}

/* One value in its column's format (the table's conversions are literal printf formats). */
static void write_value(FILE *f, const gel_output_desc *d, const gel_outputs *o,
                        const gel_stats *st)
{
    const void *v = gel_output_value(d, o, st);
    if (d->type == GEL_OUT_LONG)
        fprintf(f, d->format, *(const long *)v);
    else
        fprintf(f, d->format, *(const double *)v);
}

io_status csv_write_row(FILE *f, const char *name, const gel_outputs *o, const gel_stats *st,
                        io_error *err)
{
    size_t n;
    const gel_output_desc *t = gel_output_table(&n);
    for (size_t i = 0; i < n; i++) {
        write_value(f, &t[i], o, st);
        fputc(i + 1 < n ? ',' : '\n', f);
    }
    return flushed(f, name, err);
}
