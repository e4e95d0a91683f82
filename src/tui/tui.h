/* The ncurses control panel: runs a simulation behind a live view (status, parameters, plots
 * of h(t) and the bound copper) and lets the user pause, step, tweak parameters, restart,
 * write presets and render frames. One entry point; main.c calls it on a terminal. */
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
} tui_opts;

/* Opens the panel on the terminal for the configuration in p (already checked), runs until
 * the user quits, restores the terminal. Returns IO_OK after q or Ctrl-C; IO_EFAIL if the
 * terminal or the solver could not be started; IO_EINPUT if the solver refuses the
 * configuration (one line "ORIGIN: message"); err says why. */
io_status tui_run(const preset *p, const tui_opts *opts, io_error *err);

/* The panel's keys for gelview's manual: binding i's keys, as the help screen shows them, and
 * what they do. Returns 0 past the last binding. */
int tui_key_doc(size_t i, const char **keys, const char **help);

#endif
