/* The [set] rows of a file that names a base preset (a sweep, a fit): each key once, kept
 * until the base preset is read, then applied onto it; and the base preset's path, relative
 * to the file's folder unless absolute. */
#ifndef PRESET_SETS_H
#define PRESET_SETS_H

#include <stddef.h>

#include "io_error.h"
#include "preset.h"

/* Holds any value the reader can pass: its lines have at most 198 characters (preset.h). */
enum { PRESET_SET_VALUE_MAX = 256 };

typedef struct {
    int n;
    const gel_param_desc *key[PRESET_MAX_KEYS];
    char value[PRESET_MAX_KEYS][PRESET_SET_VALUE_MAX];
    char origin[PRESET_MAX_KEYS][PRESET_ORIGIN_MAX];
} preset_sets;

/* Whether d is among the rows. */
int preset_sets_has(const preset_sets *s, const gel_param_desc *d);
/* A row for d (the caller has refused a repeated key: at most one row a key fits). */
void preset_sets_add(preset_sets *s, const gel_param_desc *d, const char *value,
                     const char *origin);
/* Every row onto p (preset_set), up to the first error. */
io_status preset_sets_apply(const preset_sets *s, preset *p, io_error *err);

/* value as a path: relative to the folder of file unless absolute, into out. */
void preset_path_beside(const char *file, const char *value, char *out, size_t size);

#endif
