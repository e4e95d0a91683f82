/* CSV time series of a run: one header line, then one row per output time, with the columns
 * of the output table (output_table.h: names, units, formats).
 * Every row is flushed as it is written, so a run that fails or is killed leaves every row
 * up to that point on disk. */
#ifndef CSV_H
#define CSV_H

#include <stdio.h>

#include "gel_outputs.h"

/* Write the header line / one row, then fflush. Return 0, or -1 on a write error (errno set). */
int csv_write_header(FILE *f);
int csv_write_row(FILE *f, const gel_outputs *o, const gel_stats *st);

#endif
