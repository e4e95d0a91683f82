/* The files a run reads and writes, checked together before the run starts, so that gelview
 * never writes over what is not its own and never finds an unwritable output after rows are
 * written:
 *   an output file (CSV, checkpoint, movie) is a regular file or does not exist yet, in an
 *     existing directory; a symbolic link is followed only to an existing regular file, and
 *     never for a checkpoint (which replaces its path by a rename, so it would replace the
 *     link);
 *   an output directory (--frames, --vtk) is a directory or does not exist yet (its parent
 *     does);
 *   every output is distinct from every other path by identity (device and inode, or for a
 *     path that does not exist yet its directory's device and inode and its name), not by
 *     spelling: ./x, x, a symbolic link to x and a hard link of x are the same file;
 *   no file (an input or an output) is one that an output directory's writer would create
 *     there (its names, e.g. frame_00001.png, found by the directory's identity, links
 *     followed);
 *   the directory each output is created in is writable (probed by creating and removing a
 *     uniquely named empty file).
 * Anything else is IO_EINPUT with one line naming the option and the path. */
#ifndef OUT_PATHS_H
#define OUT_PATHS_H

#include <stddef.h>

#include "io_error.h"

typedef enum {
    OUT_INPUT,        /* read only: the preset, --resume */
    OUT_FILE,         /* written in place: --csv, --movie */
    OUT_REPLACED,     /* written to a temporary file and renamed over the path: --checkpoint */
    OUT_DIR           /* a directory of files: --frames, --vtk */
} out_kind;

typedef struct {
    const char *option;   /* how the path was given, for messages: "--csv" */
    const char *path;     /* NULL: not given (skipped) */
    out_kind kind;
    int group;            /* paths of one nonzero group may be the same file (the default
                             checkpoint is the --resume file) */
    const char *owns;     /* OUT_DIR: the names its writer creates there, space-separated,
                             '#' for a number ("frame_#.png"); NULL: none known */
} out_path;

io_status out_paths_check(const out_path *paths, size_t n, io_error *err);

#endif
