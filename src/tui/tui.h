/* The ncurses control panel: runs a simulation behind a live view (status, parameters, plots
 * of h(t) and the bound copper; the 2D film's h(x), interface flow and b(x, z), or the 1D
 * column's profiles) and lets the user pause, step, tweak parameters, restart and compare,
 * write presets and render frames, and record its runs (--csv, --profiles). One entry point;
 * main.c calls it on a terminal. */
#ifndef TUI_H
#define TUI_H

#include <stddef.h>

#include "preset.h"
#include "sim.h"

/* Renders the simulation's current state to a PNG at path (written to a temporary name and
 * renamed into place). Returns 0, or -1 with a one-line reason in msg. Called on the solver
 * thread between output steps, so it may take long without freezing the panel. */
typedef int (*tui_render_fn)(void *ctx, const gel_sim *sim, const char *path, char *msg,
                             size_t msg_size);

typedef struct {
    tui_render_fn render;  /* NULL: 'p' says rendering is not available yet */
    void *render_ctx;
    const char *csv;       /* --csv FILE: the run the panel shows, restarts marked (record.h) */
    const char *profiles;  /* --profiles FILE: the same for the spatial profiles */
} tui_opts;

/* Opens the panel on the terminal for the configuration in p (already checked), runs until
 * the user quits, restores the terminal. Returns IO_OK after q or Ctrl-C; IO_EFAIL if the
 * terminal or the solver could not be started, or the CSV not written in full; IO_EINPUT if
 * the solver refuses the configuration (one line "ORIGIN: message") or the CSV cannot be
 * created; err says why. */
io_status tui_run(const preset *p, const tui_opts *opts, io_error *err);

/* The panel's keys for gelview's manual: binding i's keys, as the help screen shows them, and
 * what they do. Returns 0 past the last binding. */
int tui_key_doc(size_t i, const char **keys, const char **help);

#endif
