/* Fit and optimize files, in the preset syntax (preset.h), read by the preset reader:
 *
 *     [fit]                          [optimize]
 *     preset = strong_acid_1d        preset = strong_acid_1d
 *     data = measured.csv            objective = max strain.rate_max_per_s
 *     [set]                          evaluations = 300    ; budget (optional)
 *     run.t_end = 6                  time = 60            ; seconds (optional)
 *     [free]                         [set] ... [free] ...
 *     model.gamma = 1:20             [constraints]
 *     model.chi = 0.5:10:2.6         strain.peak <= 0.06
 *
 * preset and data are relative to the file's folder; a preset that is no file there is a
 * shipped preset's name. A free key is lo:hi (starting at the preset's value) or
 * lo:hi:start. Everything is checked before anything runs; the first error is
 * "FILE:LINE: message" (IO_EINPUT). */
#ifndef FIT_SPEC_H
#define FIT_SPEC_H

#include <limits.h>

#include "io_error.h"
#include "preset.h"

enum { FIT_MAX_FREE = 8, FIT_MAX_CONSTRAINTS = 8, FIT_PATH_MAX = 128 };

typedef struct {
    const gel_param_desc *d;
    double lo, hi, start;
    char origin[PRESET_ORIGIN_MAX];
} fit_free;

/* A --summary quantity by its JSON path: an objective (sense +1 max, -1 min) or a
 * constraint (sense +1: value >= bound, -1: value <= bound). */
typedef struct {
    char path[FIT_PATH_MAX];
    int sense;
    double bound;
    char origin[PRESET_ORIGIN_MAX];
} fit_target;

typedef struct {
    int optimize;                     /* 0: a [fit] file, 1: an [optimize] file */
    char path[PATH_MAX];              /* the file as given */
    char preset_path[PATH_MAX];
    char data_path[PATH_MAX];         /* fit: the measured curve */
    preset base;                      /* the preset with [set] applied */
    int n_free;
    fit_free free[FIT_MAX_FREE];
    fit_target objective;             /* optimize */
    int n_constraints;
    fit_target constraint[FIT_MAX_CONSTRAINTS];
    long max_evaluations;             /* optimize's budget (0: the default) */
    double max_seconds;
} fit_spec;

/* Reads and checks path (kind "fit" or "optimize") into *s. */
io_status fit_spec_load(fit_spec *s, const char *path, int optimize, io_error *err);

/* The base preset with the free keys at x (blamed on the [free] lines), checked. */
io_status fit_spec_preset(const fit_spec *s, const double *x, preset *out, io_error *err);

#endif
