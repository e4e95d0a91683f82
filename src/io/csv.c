#include "csv.h"

#include <stdio.h>

#include "output_table.h"

static int flushed(FILE *f)
{
    return fflush(f) == 0 && !ferror(f) ? 0 : -1;
}

int csv_write_header(FILE *f)
{
    size_t n;
    const gel_output_desc *t = gel_output_table(&n);
    for (size_t i = 0; i < n; i++)
        fprintf(f, "%s%s", t[i].name, i + 1 < n ? "," : "\n");
    return flushed(f);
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

int csv_write_row(FILE *f, const gel_outputs *o, const gel_stats *st)
{
    size_t n;
    const gel_output_desc *t = gel_output_table(&n);
    for (size_t i = 0; i < n; i++) {
        write_value(f, &t[i], o, st);
        fputc(i + 1 < n ? ',' : '\n', f);
    }
    return flushed(f);
}
