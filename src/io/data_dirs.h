/* Where gelview finds the files installed with it (the renderer module, shaders, presets).
 *
 * The uninstalled build (its build directory holds the file gelview-uninstalled, which names
 * the source tree; meson writes it and never installs it) uses only its own tree: the module
 * beside the executable, the data in the source tree. An installed copy never looks there: it
 * looks relative to its executable's own location (/proc/self/exe; so a DESTDIR-staged or
 * relocated copy finds its own files), then in the configured install directories. */
#ifndef DATA_DIRS_H
#define DATA_DIRS_H

#include <limits.h>

typedef enum {
    GV_DIR_DATA,    /* shaders/, presets/ */
    GV_DIR_MODULE   /* libgelview-render.so */
} gv_dir_kind;

enum { GV_DIRS_MAX = 2 };

/* The directories to look in for kind, best first, each with "/sub" appended unless sub is
 * NULL. Returns their count (0 only if /proc/self/exe cannot be read and the build has no
 * configured directory). */
int gv_data_dirs(gv_dir_kind kind, const char *sub, char dirs[GV_DIRS_MAX][PATH_MAX]);

#endif
