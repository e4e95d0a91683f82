/* One frame's geometry, before any GL: colour-mapped meshes and gridded fields, lines and
 * text in output pixels, in the layers they are drawn in (plot fields, plot lines, both
 * clipped to the plot; then colour bars, axes and text, unclipped). The frame builders
 * (film.c, column_view.c) fill it; renderer.c draws it. Also the axis and colour-bar helpers
 * they share. */
#ifndef GV_CANVAS_H
#define GV_CANVAS_H

#include "colormap.h"
#include "geom.h"
#include "font.h"

enum { GV_FONT_SMALL, GV_FONT_LARGE, GV_FONTS };

typedef struct {
    gv_batch field[2];      /* meshes coloured by map[0], map[1] (clipped) */
    gv_grid grid[2];        /* gridded fields in map[0], map[1] (clipped; after field[i]) */
    gv_cmap_id map[2];
    gv_batch lines;         /* mesh lines, streamlines, curves (clipped) */
    gv_batch bars[2];       /* colour bars in map[0], map[1] */
    gv_batch over;          /* axes, ticks, frames */
    gv_batch text[GV_FONTS];
    float clip[4];          /* x0, y0, x1, y1 of the clipped layers */
    /* how to draw text and lines */
    const gv_font *font[GV_FONTS];
    float fscale;           /* output pixels per font (framebuffer) pixel */
    float unit;             /* the small font's size in output pixels: the layout's unit */
} gv_canvas;

void gv_canvas_init(gv_canvas *c);
void gv_canvas_clear(gv_canvas *c);
void gv_canvas_free(gv_canvas *c);
int gv_canvas_failed(const gv_canvas *c);

extern const gv_rgba GV_BLACK;

/* Text in the small or large font. */
void gv_label(gv_canvas *c, int font, const char *s, float x, float y, gv_halign ha,
              gv_valign va, int vertical);
float gv_label_width(const gv_canvas *c, int font, const char *s);

/* Up to max "nice" tick values (1, 2, 5 times a power of ten) covering [lo, hi];
 * returns how many. */
int gv_nice_ticks(double lo, double hi, int max, double *out);
/* A tick label: "%g", with a real minus sign; on a log scale 10 to a superscript power. */
void gv_tick_label(double v, int log, char *buf, size_t size);

/* A vertical colour bar in slot `slot` over rect (x0, y0, x1, y1), with ticks and their
 * labels on the right and `label` (vertical) beyond them, or `short_label` if the label is
 * longer than the bar. */
void gv_colorbar(gv_canvas *c, int slot, const float *rect, const gv_scale *sc,
                 const char *label, const char *short_label);
/* The width a colour bar's ticks, tick labels and label take right of the bar. */
float gv_colorbar_extra(const gv_canvas *c, const gv_scale *sc);

/* A rectangle outline. */
void gv_frame(gv_canvas *c, const float *rect, float width);

#endif
