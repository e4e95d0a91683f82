/* Run-time lookup of data files (shaders, the font) along a list of places, with an error
 * that names every path tried. */
#ifndef GV_FINDFILE_H
#define GV_FINDFILE_H

#include <stddef.h>

#include "gel_error.h"

enum { GV_SEARCH_MAX = 6, GV_PATH_MAX = 1024 };

/* Directories to search in order; an entry may be NULL (a place that is not configured,
 * e.g. an unset environment variable), which is skipped. */
typedef struct {
    const char *dir[GV_SEARCH_MAX];
    int n;
} gv_search;

/* Shader directories: $GELVIEW_SHADERS, the source tree's shaders/ (GELVIEW_SHADER_DIR at
 * build time), the installed data directory (GELVIEW_SHADER_INSTALL_DIR). */
void gv_search_shaders(gv_search *s);
/* Font files: $GELVIEW_FONT, then DejaVu Sans from Debian's fonts-dejavu-core. */
void gv_search_fonts(gv_search *s);

/* First existing readable dir/name (name NULL: dir itself is the file) into path.
 * GEL_EINVAL with "what 'name' not found; tried: A, B" when none is. */
gel_status gv_find_file(const gv_search *s, const char *name, const char *what, char *path,
                        size_t size, gel_error *err);

/* The whole file as a NUL-terminated string (free it); NULL and err on failure. */
char *gv_read_text(const char *path, gel_error *err);

#endif
