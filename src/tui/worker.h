/* The solver thread. It owns the gel_sim and is the only code that steps it; the panel sends
 * requests (pause, step, pacing, live changes, restart, render) and, once per frame, takes a
 * copy of the published view and the samples produced since the last look, all under one
 * mutex that is never held while the solver computes. So the panel answers keys at once
 * even when one step takes longer than a frame (the 2D film), and sees a consistent state. */
#ifndef TUI_WORKER_H
#define TUI_WORKER_H

#include "film_view.h"
#include "record.h"
#include "samples.h"
#include "sim.h"
#include "tui.h"

typedef enum { TUI_RUNNING, TUI_PAUSED, TUI_DONE, TUI_FAILED } tui_run_state;
typedef enum { TUI_NOTE_INFO, TUI_NOTE_OK, TUI_NOTE_WARN, TUI_NOTE_ERROR } tui_note_level;

enum { TUI_NOTE_MAX = 320, TUI_PATH_MAX = 1024 };

typedef struct {
    char text[TUI_NOTE_MAX];
    tui_note_level level;
    unsigned long seq;  /* bumped by each new note, so the panel shows each one once */
} tui_note;

/* What the panel may know of the simulation: copies, consistent with each other. */
typedef struct {
    gel_config cfg;             /* what the simulation runs with now */
    gel_outputs out;            /* at the current output time */
    gel_stats stats;
    int dimension;
    tui_run_state state;
    int busy;                   /* 1 while the solver thread is inside a step or a restart */
    unsigned long generation;   /* bumped by each restart: earlier samples are stale */
    unsigned long refusals;     /* bumped when the solver refuses a live change */
    unsigned long film_seq;     /* bumped by each new film (the fields at out.t) */
    tui_note note;              /* the latest report from the solver thread */
} tui_view;

typedef struct tui_worker tui_worker;

/* Starts the solver thread on sim (taken over: freed by tui_worker_free), paused or not, at
 * rate tau per wall second (<= 0: as fast as possible). utf8 picks the messages' symbols.
 * rec (NULL: none; the caller's, to close after tui_worker_free) gets a row at every output,
 * restarts and live changes marked. Returns 0, or -1 (no thread; sim is still the caller's). */
int tui_worker_start(gel_sim *sim, const tui_opts *opts, tui_record *rec, double rate,
                     int paused, int utf8, tui_worker **out);
/* Stops the thread after its current step and frees everything. */
void tui_worker_free(tui_worker **w);

void tui_worker_set_paused(tui_worker *w, int paused);
/* Pauses and advances one output step. */
void tui_worker_step(tui_worker *w);
void tui_worker_set_rate(tui_worker *w, double rate);
/* Applies the live parameters of cfg (only those) from the current time on, through
 * gel_sim_reconfigure; the outcome arrives as a note. A later request replaces one not yet
 * taken up. */
void tui_worker_reconfigure(tui_worker *w, const gel_config *cfg);
/* Recreates the simulation from t = 0 with cfg (replacing any pending live change). */
void tui_worker_restart(tui_worker *w, const gel_config *cfg);
/* Renders the current state to path through opts->render; the outcome arrives as a note. */
void tui_worker_render(tui_worker *w, const char *path);

/* Copies the view into *v and hands over the samples produced since the last call: fresh is
 * emptied and swapped with the thread's queue (no copying under the lock); film gets the
 * latest fields if v->film_seq says it has older ones. */
void tui_worker_poll(tui_worker *w, tui_view *v, tui_samples *fresh, tui_film *film);

#endif
