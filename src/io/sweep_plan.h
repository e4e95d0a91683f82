/* Sweep files: a base preset and axes over preset keys, in the preset syntax (preset.h):
 *
 *     [sweep]
 *     preset = ../strong_acid_1d        ; relative to the sweep file's folder
 *     [set]                             ; keys fixed for every point (optional)
 *     run.t_end = 6
 *     [axes]                            ; one axis per line, in loop order (last fastest)
 *     acid.phi_i = 6e-5:6e-3:32 log     ; start:stop:count, logarithmically spaced
 *     model.r = 1250:125000:32 log
 *     model.nu = 0, 100, 225            ; or an explicit list
 *
 * Loading checks everything before anything runs: the syntax, every key against the
 * parameter table, every axis value's range, and every point's cross-key checks; the first
 * error is "FILE:LINE: message" (IO_EINPUT). Range values are rounded to 12 significant
 * digits (the ends exact). Points are numbered 0 .. n_points - 1, the last
 * axis varying fastest, and are identified by their values exactly. */
#ifndef SWEEP_PLAN_H
#define SWEEP_PLAN_H

#include "io_error.h"
#include "preset.h"

enum { SWEEP_MAX_AXES = 8, SWEEP_PATH_MAX = 4096 };
#define SWEEP_MAX_POINTS 1000000L

typedef struct {
    const gel_param_desc *d;
    char origin[PRESET_ORIGIN_MAX];  /* "FILE:LINE" of the axis, blamed for its values */
    int n;
    double *v;
} sweep_axis;

typedef struct {
    char path[SWEEP_PATH_MAX];        /* the sweep file as given */
    char preset_path[SWEEP_PATH_MAX]; /* the base preset, resolved against the file's folder */
    preset base;                      /* the base preset with [set] applied */
    char config_id[24];               /* a hash (FNV-1a, 64 bits, hex) of base's configuration
                                         as preset text: rows of another base preset or [set]
                                         are another sweep's */
    int n_axes;
    sweep_axis axis[SWEEP_MAX_AXES];
    long n_points;
    unsigned long quantities;         /* [sweep] quantities: a bit per quantity column asked
                                         for (sweep_point.h); 0: every one */
} sweep_plan;

/* Reads and checks path into *pl (free with sweep_plan_free, also after an error). */
io_status sweep_plan_load(sweep_plan *pl, const char *path, io_error *err);
/* Where a shipped preset named name is, into path (size bytes); leaves path as it is when
 * there is none (the reader then reports the file given). */
typedef void (*sweep_shipped_fn)(const char *name, char *path, size_t size);
/* The same, with a base preset that names no file (no '/', not in the sweep file's folder)
 * looked up by shipped, as the command line's PRESET is. */
io_status sweep_plan_load_shipped(sweep_plan *pl, const char *path, sweep_shipped_fn shipped,
                                  io_error *err);
void sweep_plan_free(sweep_plan *pl);

/* The axis values of point i (v has n_axes entries). */
void sweep_point_values(const sweep_plan *pl, long i, double *v);
/* The point with exactly these values, or -1 if there is none. */
long sweep_point_index(const sweep_plan *pl, const double *v);
/* The base preset with the values set (blamed on the axes' lines). IO_OK or IO_EINPUT. */
io_status sweep_point_preset(const sweep_plan *pl, const double *v, preset *out, io_error *err);

/* The shortest text that reads back to exactly v (strtod). */
void sweep_format_exact(double v, char *buf, size_t size);

#endif
