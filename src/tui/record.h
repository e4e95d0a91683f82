/* --csv FILE with the panel: the time series of the run the panel shows, restarts included.
 * The header and rows are the headless run's (csv.h); each restart and each live change is
 * marked by a comment line before the rows it concerns:
 *     # t = 0.31: model.nu = 247.5 pbar applied live
 *     # run 2: restarted from t = 0 with the preset's values but model.nu=247.5
 * so a reader that skips comments (pandas: comment='#') sees every run, and t going back to
 * 0 starts the next one. Written on the solver thread, a whole line per write (csv.h).
 * Other per-row outputs (--profiles) belong here too: open them in tui_record_open and write
 * their rows in tui_record_row. */
#ifndef TUI_RECORD_H
#define TUI_RECORD_H

#include <stddef.h>

#include "io_error.h"
#include "sim.h"

typedef struct tui_record tui_record;

/* Creates path and writes the header; IO_EINPUT with "--csv PATH: reason" if it cannot.
 * path "-" is refused: standard output is the panel's terminal. */
io_status tui_record_open(const char *path, tui_record **out, io_error *err);
/* One row of s's current outputs. Returns 0, or -1 with the reason in msg. */
int tui_record_row(tui_record *r, const gel_sim *s, char *msg, size_t size);
/* A comment line; returns 0 or -1 with the reason in msg. */
int tui_record_comment(tui_record *r, const char *text, char *msg, size_t size);
/* The comment that starts the next run (2, 3, ...): the keys whose values differ from the
 * preset's ("run 2: restarted from t = 0 with the preset's values but model.nu=247.5").
 * Returns 0 or -1 with the reason in msg. */
int tui_record_restart(tui_record *r, const gel_config *preset, const gel_config *cfg,
                       char *msg, size_t size);
/* Closes the file; -1 with the reason in msg if the last writes failed. */
int tui_record_close(tui_record **r, char *msg, size_t size);

#endif
