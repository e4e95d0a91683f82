/* The model a run resolves to (model_choice.h): what each of gelview's outputs shows, and
 * the choice made once before the run, printed on stderr and kept for the provenance. */
#ifndef RUN_MODEL_H
#define RUN_MODEL_H

#include <stdio.h>

#include "gel_config.h"
#include "model_choice.h"
#include "preset.h"

/* The kinds of quantity each output shows under the configuration c (the 2D film's; the
 * column has nothing to choose); one signature, so that a table of outputs can hold them. */
unsigned run_shows_csv(const gel_config *c);      /* the CSV's columns (output_table.h) */
unsigned run_shows_profiles(const gel_config *c); /* the 2D profile columns (profiles.h) */
unsigned run_shows_vtk(const gel_config *c);      /* every field */
unsigned run_shows_summary(const gel_config *c);  /* the derived quantities (--summary, stderr) */
unsigned run_shows_frames(const gel_config *c);   /* the mesh, streamlines, colour maps */

/* Resolves p->cfg's auto options in place for the outputs shown[0..n) into choice; desc
 * gets the model in words (model_choice.h gel_model_describe). */
void run_choose_model(preset *p, const gel_shown *shown, int n, gel_model_choice *choice,
                      char *desc, size_t size);

/* For the film: "PREFIXmodel: DESC" to report and one "PREFIXwarning: ..." line per quantity
 * an explicit setting does not hold to warn (either NULL: not printed). */
void run_model_print(const gel_config *cfg, const gel_model_choice *choice, const char *desc,
                     FILE *report, FILE *warn, const char *prefix);

#endif
