/* CSV time series of a run: one header line, then one row per output time, with the columns
 * of the output table (output_table.h: names, units, formats).
 * Every row is flushed as it is written, so a run that fails or is killed leaves every row
 * up to that point on disk. */
#ifndef CSV_H
#define CSV_H

#include <stdio.h>

#include "gel_outputs.h"
#include "io_error.h"

/* Write the header line / one row to f, then fflush. IO_OK, or IO_EFAIL with "cannot write
 * NAME: reason" in err (name: how f is called in messages). */
io_status csv_write_header(FILE *f, const char *name, io_error *err);
io_status csv_write_row(FILE *f, const char *name, const gel_outputs *o, const gel_stats *st,
                        io_error *err);

#endif
