/* The table of a run's outputs, as the parameter table is of its inputs: one row per CSV
 * column, in CSV order, with its unit, meaning and how it is computed. It drives the CSV
 * header and rows (src/io/csv.c), the column list of `gelview --help` and the check that
 * README.md lists every column with its unit (tests/test_outputs.c), so a new column is one
 * row here plus its field in gel_outputs or gel_stats.
 *
 * Units (model.md): lengths in H, time in tau, concentrations as volume fractions, pressures
 * in pbar; an integral over z of a volume fraction is in volume fraction x H. */
#ifndef OUTPUT_TABLE_H
#define OUTPUT_TABLE_H

#include <stddef.h>

#include "gel_outputs.h"
#include "gel_stats.h"

typedef enum { GEL_OUT_FROM_OUTPUTS, GEL_OUT_FROM_STATS } gel_output_source;
typedef enum { GEL_OUT_DOUBLE, GEL_OUT_LONG } gel_output_type;

typedef struct {
    const char *name;      /* CSV column */
    const char *unit;
    const char *meaning;   /* one line */
    const char *computed;  /* how it is computed, 1D and 2D */
    const char *format;    /* printf conversion of one value in a CSV row */
    gel_output_source source;
    gel_output_type type;
    size_t offset;         /* of the value in gel_outputs or gel_stats */
} gel_output_desc;

/* The table; *count gets the number of rows. */
const gel_output_desc *gel_output_table(size_t *count);

/* The address of row d's value: a double or a long (d->type) in o or st (d->source). */
const void *gel_output_value(const gel_output_desc *d, const gel_outputs *o,
                             const gel_stats *st);

#endif
