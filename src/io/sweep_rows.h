/* The rows of a sweep by point, read from and written to its CSV and the result files of
 * --jobs. A CSV is appended one whole row per write() while points finish, so a crash
 * leaves whole rows (a torn last line, possible only on power loss, has no newline and is
 * cut off when the sweep resumes); a finished sweep's CSV is rewritten in point order
 * (temporary file, fsync, rename), so it is the same file whatever the order of finishing. */
#ifndef SWEEP_ROWS_H
#define SWEEP_ROWS_H

#include "io_error.h"
#include "sweep_plan.h"

typedef struct {
    long n;        /* points */
    long n_done;   /* rows present */
    char **row;    /* by point: the row with its newline, or NULL */
} sweep_rows;

/* A result file of --point starts with this and its plan's config_id (sweep_plan.h). */
#define SWEEP_CONFIG_LINE "# gelview sweep result, configuration "

io_status sweep_rows_init(sweep_rows *rs, const sweep_plan *pl, io_error *err);
void sweep_rows_free(sweep_rows *rs);

/* Keeps a copy of row as point i's unless it has one. IO_OK or IO_EFAIL (out of memory). */
io_status sweep_rows_put(sweep_rows *rs, long i, const char *row, io_error *err);

/* The rows of the CSV or result file at path (nothing if it does not exist): its header must
 * be pl's and every row a point of pl (else IO_EINPUT naming the file and line); a first
 * line SWEEP_CONFIG_LINE ID (a result of --point) must have pl's config_id. With
 * cut_torn, a last line without a newline is cut off the file. */
io_status sweep_rows_read(sweep_rows *rs, const sweep_plan *pl, const char *path, int cut_torn,
                          io_error *err);

/* Every file DIR/point_*.csv (the results of --jobs; a missing DIR has none). */
io_status sweep_rows_read_dir(sweep_rows *rs, const sweep_plan *pl, const char *dir,
                              io_error *err);

/* Header and rows in point order to path, through path.tmp, fsync and rename. */
io_status sweep_rows_write(const sweep_rows *rs, const sweep_plan *pl, const char *path,
                           io_error *err);

/* Writes all of buf to fd in one write() (a regular file takes it whole), retried on a short
 * write only. IO_OK or IO_EFAIL naming path. */
io_status sweep_write_all(int fd, const char *buf, size_t len, const char *path, io_error *err);
/* Appends one line to fd (opened O_APPEND by this process alone: the CSV is locked) whole or
 * not at all: a write that fails part way (a full disk) is cut back to the file's previous
 * end, so that it ends in a whole row, and the message says so. */
io_status sweep_append_whole(int fd, const char *line, const char *path, io_error *err);
/* The n parts (NULL ones skipped) to path through a temporary name, synced, then renamed:
 * the file appears whole or not at all. */
io_status sweep_write_atomic(const char *path, const char *const *parts, long n, io_error *err);

#endif
