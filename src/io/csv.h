/* CSV time series of a run: one header line, then one row per output time, with the columns
 * of the output table (output_table.h: names, units, formats).
 * Every row is formatted whole and written with one write(2) on the stream's descriptor (the
 * FILE's own buffer is flushed first and then left empty: use no other stdio output on f), so
 * a run that fails or is killed leaves every row up to that point on disk; a write that fails
 * part way (a full disk) cuts a regular file back to its last whole row. A headless run
 * gathers its rows into blocks instead (csv_out below). */
#ifndef CSV_H
#define CSV_H

#include <stdio.h>

#include "gel_outputs.h"
#include "out_sink.h"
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

/* What snprintf(buf, size, format, x) writes and returns, faster for the table's "%.Ng" and
 * "%.Ne" (printf's exact conversion dominated a 1D run's time); any other format goes to
 * snprintf. */
int csv_format_double(char *buf, size_t size, const char *format, double x);

/* A headless run's rows, gathered and written in blocks of whole rows with one write(2)
 * each: when the block is full, at least every CSV_FLUSH_SECONDS of wall time, and at
 * csv_out_flush (every stop: the end, a failure, a checkpoint). Until csv_out_close, a
 * SIGINT or SIGTERM that finds the default action in place writes the block out first and
 * then takes it. A write that fails part way cuts a regular file back to its last whole row,
 * as csv_write_whole does. The file is looked at once, when opened: what it holds then (the
 * header, a resumed run's rows) is where the rows start; use no other output on f. */
#define CSV_FLUSH_SECONDS 0.2
typedef struct csv_out csv_out;

/* Wraps f (after its header) as name; IO_EFAIL on out of memory. */
io_status csv_out_open(FILE *f, const char *name, csv_out **out, io_error *err);
io_status csv_out_row(csv_out *c, const gel_outputs *o, const gel_stats *st, io_error *err);
io_status csv_out_flush(csv_out *c, io_error *err);
/* Where the written rows end in a regular file (-1: not one), after csv_out_flush. */
long long csv_out_end(const csv_out *c);
/* Flushes, restores the signal actions and frees c (not f). */
io_status csv_out_close(csv_out **c, io_error *err);

/* A csv_out as a sink of the run loop (out_sink.h; self: the csv_out, the caller's to
 * close): a row at every row of the run, flushed when the run ends. */
extern const out_sink_ops CSV_SINK;

#endif
