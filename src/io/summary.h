/* The derived quantities of a run (core derived.h) as a JSON file (--summary FILE) and as
 * the short text block a headless run ends with. Numbers are written with 10 significant
 * digits; NaN and infinities (a quantity the run does not define, e.g. the film's in 1D)
 * as null. */
#ifndef SUMMARY_H
#define SUMMARY_H

#include <stdio.h>

#include "derived.h"
#include "io_error.h"

/* Writes r as one JSON object to f; preset names the run, model the model it ran (in words,
 * run_model.h). IO_OK, or IO_EFAIL with "cannot write NAME: reason" (name: how f is called in
 * messages). */
io_status summary_write_json(FILE *f, const char *name, const char *preset, const char *model,
                             const derived_result *r, io_error *err);

/* The text block to f: a few lines, each starting with prefix. */
void summary_print(FILE *f, const char *prefix, const derived_result *r);

#endif
