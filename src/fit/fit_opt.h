/* The gel that maximizes (or minimizes) a --summary quantity under constraints on others,
 * by NLopt: a global stage over the free keys' box (DIRECT-L, with infeasible points
 * penalized), then a local polish that keeps the constraints (COBYLA). A failed run counts
 * as infeasible and the search goes on. Budget: evaluations and seconds, over both stages. */
#ifndef FIT_OPT_H
#define FIT_OPT_H

#include <stdio.h>

#include "derived.h"
#include "fit_spec.h"

typedef struct {
    double x[FIT_MAX_FREE];
    double objective;
    double constraint[FIT_MAX_CONSTRAINTS];
    int holds[FIT_MAX_CONSTRAINTS];
    int feasible, found;
    long evaluations, failed;
    double seconds;
    char stopped[160];          /* why the search ended */
    FILE *history;              /* every evaluation as a CSV row (the caller's, or NULL) */
} opt_result;

typedef struct {
    FILE *progress;             /* a line per improvement (NULL: none) */
    long max_evaluations;       /* defaults when the file sets none */
    double max_seconds;
} opt_opts;

/* IO_OK with *r (found = 0: no feasible point within the budget). */
io_status fit_optimize(const fit_spec *s, const opt_opts *o, opt_result *r, io_error *err);

#endif
