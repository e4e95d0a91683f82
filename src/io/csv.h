/* CSV time series of a run: one header line, then one row per output time, with the columns
 * of the output table (output_table.h: names, units, formats).
 * Every row is formatted whole and written with one write(2) on the stream's descriptor (the
 * FILE's own buffer is flushed first and then left empty: use no other stdio output on f), so
 * a run that fails or is killed leaves every row up to that point on disk; a write that fails
 * part way (a full disk) cuts a regular file back to its last whole row. */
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
/* A comment line "# text" (one line of text): the control panel marks its restarts and live
 * changes with them; readers skip them (pandas: comment='#'). The headless run writes none. */
io_status csv_write_comment(FILE *f, const char *name, const char *text, io_error *err);

/* Writes len bytes of text to f's descriptor as one piece (what a row is written with). A
 * failure (a full disk) cuts a regular file back to where it ended before, so that it holds
 * whole rows only. */
io_status csv_write_whole(FILE *f, const char *name, const char *text, size_t len,
                          io_error *err);

#endif
