/* Spatial profiles of a run as long-form CSV (`--profiles FILE`): one header line, then at
 * every output row one line per point of the snapshot (gel_fields.h), all with the output's
 * time in the first column, so that a plotting tool can group or filter by t:
 *   2D film:   one line per x point x_i = i Lambda / nx, i = 0 .. nx-1;
 *   1D column: one line per cell centre z of the column, gel then supernatant; a field that
 *              lives in the gel only (b, beta, u_z, p) is empty above it.
 * The columns, with their units and meanings, are the table below (profiles_table), which
 * also drives `gelview --help` and README.md's list (checked by tests/test_outputs.c).
 * Every output's lines are written whole with one write (csv.h), so a run that fails or is
 * killed leaves whole outputs only. */
#ifndef PROFILES_H
#define PROFILES_H

#include <stddef.h>

#include "gel_config.h"
#include "gel_fields.h"
#include "io_error.h"

typedef struct {
    int dimension;         /* 1: a column of the 1D profiles, 2: of the 2D film's, 3: of the
                              finite-strain column's only (which has the 1D ones too) */
    const char *name;      /* CSV column */
    const char *unit;
    const char *meaning;   /* one line: what it is and how it is computed */
} profile_column;

/* The columns of both scenes (1D first), in CSV order within each; *count gets their number. */
const profile_column *profiles_table(size_t *count);

typedef struct profiles profiles;

/* Opens path for a run of the given dimension (1 or 2). keep_until < 0: a new file with the
 * header. keep_until >= 0 (a resumed run): an existing file is cut back to its lines with
 * t <= keep_until and continued (it must start with this header: else IO_EINPUT); a file that
 * does not exist is started with the header. IO_EFAIL on a write error. */
io_status profiles_open(const char *path, int dimension, double keep_until, profiles **out,
                        io_error *err);
/* The layout profiles_open takes for cfg: its dimension, or 3 for the finite-strain column. */
int profiles_layout(const gel_config *cfg);

/* One output: every point of the snapshot f (of the dimension opened with). */
io_status profiles_write(profiles *p, const gel_fields *f, io_error *err);

/* A comment line "# text" (one line), as the control panel marks its restarts (csv.h). */
io_status profiles_comment(profiles *p, const char *text, io_error *err);

/* Closes the file (NULL is fine); IO_EFAIL if closing fails. */
io_status profiles_close(profiles **p, io_error *err);

#endif
