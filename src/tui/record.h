/* --csv FILE and --profiles FILE with the panel: the run the panel shows, restarts included.
 * The header and rows are the headless run's (csv.h, profiles.h); each restart and each live
 * change is marked in both files by a comment line before the rows it concerns:
 *     # t = 0.31: model.nu = 247.5 pbar applied live
 *     # run 2: restarted from t = 0 with the preset's values but model.nu=247.5
 * so a reader that skips comments (pandas: comment='#') sees every run, and t going back to
 * 0 starts the next one. Written on the solver thread, a whole line (an output's lines) per
 * write (csv.h). */
#ifndef TUI_RECORD_H
#define TUI_RECORD_H

#include <stddef.h>

#include "io_error.h"
#include "out_sink.h"
#include "sim.h"

typedef struct tui_record tui_record;

/* Creates the files given (csv, profiles: paths or NULL, at least one) with their headers,
 * for a run of the given dimension; IO_EINPUT with "--csv PATH: reason" if one cannot be
 * created. "-" is refused: standard output is the panel's terminal. */
io_status tui_record_open(const char *csv, const char *profiles, int dimension,
                          tui_record **out, io_error *err);
/* Its files as sinks of the panel's run loop (out_run.h): a CSV row, then the profiles, at
 * every row; r (NULL: nothing) stays the caller's. */
io_status tui_record_add_sinks(tui_record *r, out_sinks *set, io_error *err);
/* A comment line; returns 0 or -1 with the reason in msg. */
int tui_record_comment(tui_record *r, const char *text, char *msg, size_t size);
/* The comment that starts the next run (2, 3, ...): the keys whose values differ from the
 * preset's ("run 2: restarted from t = 0 with the preset's values but model.nu=247.5").
 * Returns 0 or -1 with the reason in msg. */
int tui_record_restart(tui_record *r, const gel_config *preset, const gel_config *cfg,
                       char *msg, size_t size);
/* Closes the files; -1 with the reason in msg if the last writes failed. */
int tui_record_close(tui_record **r, char *msg, size_t size);

#endif
