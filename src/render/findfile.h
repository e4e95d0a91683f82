/* Run-time lookup of data files (shaders, the font) along a list of places, with an error
 * that names every path tried. */
#ifndef GV_FINDFILE_H
#define GV_FINDFILE_H

#include <stddef.h>

#include "gel_error.h"

enum { GV_SEARCH_MAX = 6, GV_PATH_MAX = 1024 };

/* Directories to search in order; an entry may be NULL (a place that is not configured,
 * e.g. an unset environment variable), which is skipped. The gv_search_* functions keep the
 * places they find in store (so such a gv_search must not be copied). */
typedef struct {
    const char *dir[GV_SEARCH_MAX];
    int n;
    char store[GV_SEARCH_MAX][GV_PATH_MAX];
} gv_search;

/* Shader directories: $GELVIEW_SHADERS, then the shaders/ of gelview's data directories
 * (data_dirs.h: the source tree for the uninstalled build; else beside the executable, then
 * the install directory). */
void gv_search_shaders(gv_search *s);
/* Font files: $GELVIEW_FONT, then fontconfig's match for DejaVu Sans (its best substitute
 * when DejaVu is not installed). */
void gv_search_fonts(gv_search *s);

/* First existing readable dir/name (name NULL: dir itself is the file) into path.
 * GEL_EINVAL with "what 'name' not found; tried: A, B" when none is. */
gel_status gv_find_file(const gv_search *s, const char *name, const char *what, char *path,
                        size_t size, gel_error *err);

/* The whole file as a NUL-terminated string (free it); NULL and err on failure. */
char *gv_read_text(const char *path, gel_error *err);

#endif
