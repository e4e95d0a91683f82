/* The derived quantities of a run (core derived.h) as a JSON file (--summary FILE) and as
 * the short text block a headless run ends with. The JSON (jansson, indented) keeps every
 * number to 17 digits (it reads back exactly), gives each number's unit under "units" by its
 * path ("film.t_flow_reversal", "acid_steps[].t_peak"), leaves out a quantity the run did not
 * reach (a time beyond it, a fit window past t_end) and names it under "not_reached" with
 * the reason, and holds the run's provenance record. */
#ifndef SUMMARY_H
#define SUMMARY_H

#include <stdio.h>

#include "derived.h"
#include "io_error.h"

typedef struct {
    const char *preset;      /* the preset (or record) the run read */
    const char *model;       /* the model it ran, in words (run_model.h) */
    const char *provenance;  /* the run's provenance record, JSON text (NULL: none) */
} summary_info;

/* Writes r as one JSON object to f. IO_OK, or IO_EFAIL with "cannot write NAME: reason"
 * (name: how f is called in messages). */
io_status summary_write_json(FILE *f, const char *name, const summary_info *info,
                             const derived_result *r, io_error *err);

/* The number at path ("strain.rate_max_per_s", "acid_steps[1].swelling") of r's summary:
 * 1 and *v; 0 if the run did not reach it (under "not_reached"); -1 if there is none. */
int summary_lookup(const derived_result *r, const char *path, double *v);
/* 1 if a summary of a run of this dimension (with an acid event) can have a number at path. */
int summary_has_path(int dimension, const char *path);

/* The text block to f: a few lines, each starting with prefix. */
void summary_print(FILE *f, const char *prefix, const derived_result *r);

#endif
