/* Text with FreeType: the glyphs gelview's frames use are rasterized once, at one pixel size,
 * into a single-channel atlas (a CPU bitmap the renderer uploads as a texture); strings
 * become textured quads in a gv_batch. UTF-8 input; characters outside the atlas are drawn
 * as '?'. */
#ifndef GV_FONT_H
#define GV_FONT_H

#include "geom.h"
#include "gel_error.h"

typedef struct gv_font gv_font;

/* Opens the font file and rasterizes the atlas at px pixels per em (in framebuffer pixels,
 * i.e. already multiplied by the supersampling factor). */
gel_status gv_font_open(const char *path, int px, gv_font **out, gel_error *err);
void gv_font_free(gv_font **f);

/* The atlas bitmap: w x h bytes of coverage, row 0 first. */
const unsigned char *gv_font_atlas(const gv_font *f, int *w, int *h);

/* Metrics in output pixels when drawn at `scale` output pixels per framebuffer pixel. */
float gv_text_width(const gv_font *f, const char *utf8, float scale);
float gv_font_ascent(const gv_font *f, float scale);   /* cap height, roughly */

typedef enum { GV_LEFT = 0, GV_CENTER = 1, GV_RIGHT = 2 } gv_halign;
typedef enum { GV_BASELINE = 0, GV_MIDDLE = 1, GV_TOP = 2, GV_BOTTOM = 3 } gv_valign;

/* Appends the string at (x, y), aligned, rotated by 90 degrees counter-clockwise if
 * `vertical` (the text then reads upward with its anchor handled in the rotated frame). */
void gv_text(gv_batch *b, const gv_font *f, const char *utf8, float x, float y, float scale,
             gv_halign ha, gv_valign va, int vertical, gv_rgba c);

#endif
