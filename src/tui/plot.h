/* A line plot of one series of the samples against t, in Unicode braille (2 x 4 dots per
 * character cell; half-block-free ASCII when the terminal is not UTF-8), with a y axis of
 * three labels, an x axis in tau, and the current value. */
#ifndef TUI_PLOT_H
#define TUI_PLOT_H

#include "samples.h"
#include "theme.h"

typedef struct {
    const char *title;     /* "h(t)  gel height" */
    const char *unit;      /* after the current value */
    int series;            /* 0: h, 1: bound copper */
    tui_role role;         /* colour of the line */
    double xmax;           /* right end of the t axis */
    double marker_t;       /* a dotted vertical line here (the acid event); NaN: none */
    int utf8;
} tui_plot_spec;

/* Draws a box at (y, x) of h rows and w columns with the plot inside; needs h >= 6 and
 * w >= 24, and draws only the box otherwise. */
void tui_plot_draw(const tui_theme *th, const tui_plot_spec *spec, const tui_samples *s,
                   int y, int x, int h, int w);

/* The smallest of 1, 2, 2.5, 5 times a power of ten that is >= v (v > 0). */
double tui_nice_ceil(double v);

/* A box with a title in its top border, as every panel has. */
void tui_box(const tui_theme *th, int y, int x, int h, int w, const char *title, int utf8);
/* A title in a top border at (y, x), at most max bytes of it. */
void tui_box_title(const tui_theme *th, int y, int x, const char *title, int max);

#endif
