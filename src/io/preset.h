/* Presets: INI files that set keys of the parameter table (gel_config.h) over the defaults.
 *
 *     ; comment
 *     [model]
 *     gamma = 5.2389   ; pbar: bound-copper stress modulus
 *
 * Key "gamma" in section [model] is the table key "model.gamma". Every error (syntax, unknown
 * section or key, malformed or out-of-range number, duplicate key, unreadable file, a check
 * across keys) is reported as one line "ORIGIN: message" in a preset_error, where ORIGIN is
 * "FILE:LINE" for a preset line ("FILE:0" means the file as a whole) or the command-line
 * argument that set the key ("--set key=value"). The library never prints and never exits.
 *
 * Numbers are read with strtod in the C locale: a program that calls setlocale() must keep
 * LC_NUMERIC as "C". */
#ifndef PRESET_H
#define PRESET_H

#include <stdio.h>

#include "gel_config.h"
#include "settings.h"
#include "io_error.h"

enum {
    PRESET_MAX_KEYS = 64,     /* room for the parameter table (checked at run time) */
    PRESET_ORIGIN_MAX = 256   /* "FILE:LINE" or "--set key=value", truncated if longer */
};

/* The preset functions' errors: status IO_EINPUT and one line "ORIGIN: message". */
typedef io_error preset_error;

/* The parsed configuration and where each table key was set, indexed like gel_param_table(). */
typedef struct {
    gel_config cfg;
    int line[PRESET_MAX_KEYS];      /* preset line that set the key; 0: not set by the file */
    int seq[PRESET_MAX_KEYS];       /* order of setting (0: default); later settings are larger */
    int by_arg[PRESET_MAX_KEYS];    /* 1 if last set by a command-line argument */
    char origin[PRESET_MAX_KEYS][PRESET_ORIGIN_MAX]; /* "" while the key has its default */
    char file[PRESET_ORIGIN_MAX];   /* name of the last preset file loaded ("" if none) */
    int next_seq;
} preset;

/* Defaults (gel_config_defaults), no key set. Returns IO_OK, or IO_EFAIL if the table
 * outgrew PRESET_MAX_KEYS (a build problem, reported in err). The functions below return
 * IO_OK or IO_EINPUT (= -1) with the message in err. */
io_status preset_init(preset *p, preset_error *err);

/* Reads a preset file over p (normally fresh from preset_init). Returns 0, or -1 with the
 * first error by line in err; on error p may be partly updated. Cross-key checks are left to
 * preset_check(), so that command-line overrides can still be applied. */
io_status preset_load(preset *p, const char *path, preset_error *err);
/* The shortest text that reads back to exactly v (strtod): integers without a point. */
void preset_format_exact(double v, char *buf, size_t size);
/* The same from an open stream; name is used in messages. */
io_status preset_load_stream(preset *p, FILE *f, const char *name, preset_error *err);

/* One 'name = value' of section (section "" before any header) at origin "FILE:LINE". Returns
 * IO_OK, or IO_EINPUT with "ORIGIN: message" in err. */
typedef io_status (*preset_ini_fn)(void *user, const char *section, const char *name,
                                   const char *value, const char *origin, int line,
                                   preset_error *err);

/* The preset reader (inih with its line checks: over-long lines, NUL bytes, stray CRs,
 * indentation, syntax) for other files in the preset syntax (sweep files): fn is called for
 * every pair in order. Returns IO_OK, or IO_EINPUT with the first error by line. */
io_status preset_read_ini(FILE *f, const char *name, preset_ini_fn fn, void *user,
                          preset_error *err);

/* Sets one table key from its text; origin ("FILE:LINE", "--until 5") prefixes any error
 * message and is remembered for blame. Returns 0 or -1. */
/* The table's row of key (section.name) into *d, or IO_EINPUT with "ORIGIN: unknown preset
 * key 'KEY' (did you mean ...)" (for files that name keys: sweeps, fits). */
io_status preset_find_key(const char *key, const char *origin, const gel_param_desc **d,
                          preset_error *err);
io_status preset_set(preset *p, const char *key, const char *value, const char *origin,
               preset_error *err);

/* "key=value" from the command line's --set; errors read "--set key=value: message". */
io_status preset_apply_override(preset *p, const char *assignment, preset_error *err);

/* gel_config_check() on p->cfg; an error blames the place that set the offending key. */
io_status preset_check(const preset *p, preset_error *err);

/* The checked configuration of the preset file at path: preset_init, preset_load and
 * preset_check in one, for programs that run a preset as it is (benchmarks, tests). */
io_status preset_config_load(const char *path, gel_config *cfg, preset_error *err);

/* Formats msg as "ORIGIN: msg" for the place most likely responsible: a key named in msg
 * that was set on the command line, else bad_key where it was set, else any key named in msg
 * that was set, else the file as a whole. For errors found after loading (for instance when
 * the solver refuses the configuration). */
void preset_blame(const preset *p, const char *bad_key, const char *msg, preset_error *err);

/* Strict number parsing: the whole text must be a finite number. Returns 0, or -1 with a
 * message (without origin) in err. */
io_status preset_parse_number(const char *text, double *v, preset_error *err);

/* Writes cfg as a preset that preset_load() reads back to the same values: every key, with
 * its unit and help as a comment; an unset event.time is written commented out. title
 * becomes the header comment (may be NULL). Returns 0, or -1 on a write error (errno set).
 * Write to a temporary name and rename it into place in the caller. */
int preset_write(FILE *f, const gel_config *cfg, const char *title);

#endif
