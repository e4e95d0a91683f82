#include "png_out.h"

#include <errno.h>
#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Texts longer than this (the provenance record, a few kB) are stored compressed (zTXt). */
enum { ZTXT_FROM = 1000 };

/* libpng reports errors by longjmp; each function keeps the jump inside itself and
 * touches no automatic variable that changes after setjmp. */

/* libpng's own handlers print "libpng error: Write Error" to stderr; gelview's message (the
 * file and errno, from the caller) is the one line, so these only jump or stay silent. */
static void quiet_error(png_structp png, png_const_charp msg)
{
    (void)msg;
    png_longjmp(png, 1);
}

static void quiet_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

static int encode(FILE *f, const unsigned char *rgb, int w, int h, const gv_png_text *meta,
                  int n_meta)
{
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, quiet_error,
                                              quiet_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info) {
        png_destroy_write_struct(&png, NULL);
        return -1;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return -1;
    }
    png_init_io(png, f);
    png_set_compression_level(png, GV_PNG_LEVEL);
    png_set_filter(png, 0, PNG_FILTER_UP);  /* cheap; on these frames as fast as SUB, and
                                               the files are about 15 % smaller */
    png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_text text[8];
    for (int i = 0; i < n_meta && i < 8; i++)
        text[i] = (png_text){ .compression = strlen(meta[i].text) > ZTXT_FROM
                                           ? PNG_TEXT_COMPRESSION_zTXt
                                           : PNG_TEXT_COMPRESSION_NONE,
                              .key = (png_charp)meta[i].key, .text = (png_charp)meta[i].text };
    png_set_text(png, info, text, n_meta < 8 ? n_meta : 8);
    png_write_info(png, info);
    for (int y = 0; y < h; y++)
        png_write_row(png, rgb + (size_t)y * (size_t)w * 3);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    return 0;
}

gel_status gv_png_write(const char *path, const unsigned char *rgb, int w, int h,
                        const gv_png_text *meta, int n_meta, gel_error *err)
{
    char tmp[1100];
    const char *slash = strrchr(path, '/');
    int dir = slash ? (int)(slash - path + 1) : 0;
    snprintf(tmp, sizeof tmp, "%.*s.%s.tmp", dir, path, path + dir);
    FILE *f = fopen(tmp, "wb");
    if (!f)
        return gel_fail(err, GEL_EINVAL, NAN, "cannot create %s: %s", tmp, strerror(errno));
    int bad = encode(f, rgb, w, h, meta, n_meta);
    int saved = errno;
    if (fclose(f) != 0 && !bad) {
        bad = 1;
        saved = errno;
    }
    if (!bad && rename(tmp, path) == 0)
        return GEL_OK;
    saved = bad ? saved : errno;
    remove(tmp);
    return gel_fail(err, GEL_EINVAL, NAN, "cannot write %s: %s", path,
                    saved ? strerror(saved) : "PNG encoding failed");
}

static int decode(FILE *f, unsigned char **rgb, int *w, int *h)
{
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, quiet_error,
                                             quiet_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info) {
        png_destroy_read_struct(&png, NULL, NULL);
        return -1;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, NULL);
        return -1;
    }
    png_init_io(png, f);
    png_read_info(png, info);
    if (png_get_color_type(png, info) != PNG_COLOR_TYPE_RGB || png_get_bit_depth(png, info) != 8)
        png_error(png, "not 8-bit RGB");
    *w = (int)png_get_image_width(png, info);
    *h = (int)png_get_image_height(png, info);
    *rgb = malloc((size_t)*w * (size_t)*h * 3);
    if (!*rgb)
        png_error(png, "out of memory");
    for (int y = 0; y < *h; y++)
        png_read_row(png, *rgb + (size_t)y * (size_t)*w * 3, NULL);
    png_destroy_read_struct(&png, &info, NULL);
    return 0;
}

gel_status gv_png_read(const char *path, unsigned char **rgb, int *w, int *h, gel_error *err)
{
    *rgb = NULL;
    FILE *f = fopen(path, "rb");
    if (!f)
        return gel_fail(err, GEL_EINVAL, NAN, "cannot open %s: %s", path, strerror(errno));
    int bad = decode(f, rgb, w, h);
    fclose(f);
    if (bad) {
        free(*rgb);
        *rgb = NULL;
        return gel_fail(err, GEL_EINVAL, NAN, "%s: not an 8-bit RGB PNG", path);
    }
    return GEL_OK;
}
