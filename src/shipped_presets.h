/* The presets installed with gelview (presets/ of its data directories, data_dirs.h): a
 * preset given by name on the command line, and --list-presets. */
#ifndef SHIPPED_PRESETS_H
#define SHIPPED_PRESETS_H

#include <limits.h>
#include <stdio.h>

#include "io_error.h"

/* The file for the preset argument arg into path: arg itself when such a file exists or arg
 * is a path (has a '/'); else the shipped preset of that name. IO_EINPUT ("ARG:0: ...") when
 * there is neither. */
io_status shipped_preset_path(const char *arg, char path[PATH_MAX], io_error *err);

/* The shipped presets, one a line: the name and its description (the preset's first line,
 * "; gelview preset: DESCRIPTION"). IO_EFAIL if no presets directory can be read. */
io_status shipped_presets_list(FILE *f, io_error *err);

#endif
