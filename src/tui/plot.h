/* Line plots in Unicode braille (2 x 4 dots per character cell; ASCII dots when the terminal
 * is not UTF-8): a canvas of layers that any panel draws curves on (layer 0 in front, the
 * others faint behind it), and the time plot of one series of the samples against t, with a
 * y axis of three labels, an x axis in tau and the current value. */
#ifndef TUI_PLOT_H
#define TUI_PLOT_H

#include "samples.h"
#include "theme.h"

enum { TUI_LAYERS = 3 };

typedef struct {
    unsigned char *dots[TUI_LAYERS];  /* one byte of braille bits per cell and layer */
    int cw, ch;                       /* cells */
    double x0, x1, y0, y1;            /* the data range the cells span */
} tui_canvas;

/* Returns 0, or -1 (out of memory: nothing to free). */
int tui_canvas_init(tui_canvas *c, int cw, int ch, double x0, double x1, double y0, double y1);
void tui_canvas_free(tui_canvas *c);
/* A polyline through (x[i], y[i]) on a layer; non-finite points break it. */
void tui_canvas_series(tui_canvas *c, int layer, const double *x, const double *y, int n);
/* The cells at (y, x), each in the role of the front-most layer with dots there; an empty
 * cell of column mark_col (-1: none) shows mark in mark_role. */
void tui_canvas_draw(const tui_theme *th, const tui_canvas *c, const tui_role roles[TUI_LAYERS],
                     int y, int x, int utf8, int mark_col, const char *mark, tui_role mark_role);

/* A range around [lo, hi] widened to multiples of a nice step (about four per axis). */
void tui_nice_range(double lo, double hi, double *y0, double *y1, double *step);
/* Labels of the top, middle (if rows >= 5) and bottom rows of a y axis at (y, x), width
 * TUI_YLABEL_W with the axis line in its last column. */
enum { TUI_YLABEL_W = 9 };
void tui_y_axis(const tui_theme *th, int rows, double y0, double y1, double step, int y, int x,
                int utf8);

typedef struct {
    const char *title;     /* "h(t)  gel height" */
    const char *unit;      /* after the current value */
    int series;            /* 0: h, 1: bound copper */
    int column;            /* the x point followed (-1: the centre band) */
    tui_role role;         /* colour of the line */
    double xmax;           /* right end of the t axis */
    double marker_t;       /* a dotted vertical line here (the acid event); NaN: none */
    const char *marker_label[2];  /* written by that line if it fits: the long one, or the
                                     short one (NULL: none) */
    int utf8;
} tui_plot_spec;

/* Draws a box at (y, x) of h rows and w columns with the plot of s inside, and prev (NULL:
 * none) faint behind it; needs h >= 5 and w >= 24, and draws only the box otherwise (below
 * 7 rows the t labels go into the bottom border). */
void tui_plot_draw(const tui_theme *th, const tui_plot_spec *spec, const tui_samples *s,
                   const tui_samples *prev, int y, int x, int h, int w);

/* The smallest of 1, 2, 2.5, 5 times a power of ten that is >= v (v > 0). */
double tui_nice_ceil(double v);

/* A box with a title in its top border, as every panel has. */
void tui_box(const tui_theme *th, int y, int x, int h, int w, const char *title, int utf8);
/* A title in a top border at (y, x), at most max bytes of it. */
void tui_box_title(const tui_theme *th, int y, int x, const char *title, int max);

#endif
