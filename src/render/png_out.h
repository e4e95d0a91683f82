/* PNG files with libpng: RGB, tEXt (long texts zTXt) metadata, written to a temporary name in the same
 * directory and renamed into place, so that a reader never sees half a frame. */
#ifndef GV_PNG_OUT_H
#define GV_PNG_OUT_H

#include "gel_error.h"

typedef struct {
    const char *key, *text;
} gv_png_text;

/* zlib level 1: a fraction of the default level's time per frame for slightly larger files
 * (docs/benchmarks.md "Measurements behind the code"). */
enum { GV_PNG_LEVEL = 1 };

gel_status gv_png_write(const char *path, const unsigned char *rgb, int w, int h,
                        const gv_png_text *meta, int n_meta, gel_error *err);

/* Reads an 8-bit RGB PNG (for tests); *rgb is malloc'ed. */
gel_status gv_png_read(const char *path, unsigned char **rgb, int *w, int *h, gel_error *err);

#endif
