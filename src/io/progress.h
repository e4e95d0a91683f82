/* Progress of a headless run on stderr, for runs long enough to want it: nothing during the
 * first PROGRESS_QUIET_S seconds of wall time; after that, on a terminal one line redrawn at
 * most twice a second (percent of the simulated time, t, steps, frames written, ETA), else a
 * plain line each time the run passes a tenth of its simulated time (for CI logs). The caller
 * passes the wall clock, so the behaviour is a function of its arguments. */
#ifndef PROGRESS_H
#define PROGRESS_H

#include <stdio.h>

enum { PROGRESS_QUIET_S = 2 };

typedef struct {
    FILE *out;            /* NULL: nothing is printed */
    int tty;              /* out is a terminal: one updating line */
    double t0, t_end;     /* the simulated span of this run (a resumed run starts later) */
    double wall0;         /* wall clock at the start */
    double last_draw;     /* wall clock of the last redraw (terminal) */
    int tenths;           /* tenths of the span already reported (not a terminal) */
    int drawn;            /* an updating line is on the terminal, not yet ended */
} progress;

typedef struct {
    double t;             /* simulated time reached */
    long steps;
    long frames;          /* frames written so far (-1: the run renders none) */
} progress_state;

/* Starts reporting to out (NULL: never) for a run from t0 to t_end; tty: out is a terminal. */
void progress_start(progress *p, FILE *out, int tty, double t0, double t_end, double wall);

/* Reports s at wall-clock time wall, if it is time to. */
void progress_update(progress *p, const progress_state *s, double wall);

/* At the end of the run (done or not): the updating line, if one is shown, drawn with s and
 * ended, so that what follows starts on a line of its own. */
void progress_end(progress *p, const progress_state *s, double wall);

#endif
