#include "plot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tui_text.h"

enum { YLABEL_W = 9 };  /* "-2.6e-11" and the axis */

double tui_nice_ceil(double v)
{
    double p = pow(10, floor(log10(v)));
    static const double steps[] = { 1, 2, 2.5, 5, 10 };
    for (int i = 0; i < 5; i++)
        if (steps[i] * p >= v * (1 - 1e-12))
            return steps[i] * p;
    return 10 * p;
}

void tui_box(const tui_theme *th, int y, int x, int h, int w, const char *title, int utf8)
{
    const char *hz = utf8 ? "─" : "-", *vt = utf8 ? "│" : "|";
    const char *c[4] = { utf8 ? "╭" : "+", utf8 ? "╮" : "+", utf8 ? "╰" : "+",
                         utf8 ? "╯" : "+" };
    attron(tui_attr(th, ROLE_FRAME));
    for (int i = 1; i < w - 1; i++) {
        mvaddstr(y, x + i, hz);
        mvaddstr(y + h - 1, x + i, hz);
    }
    for (int j = 1; j < h - 1; j++) {
        mvaddstr(y + j, x, vt);
        mvaddstr(y + j, x + w - 1, vt);
    }
    mvaddstr(y, x, c[0]);
    mvaddstr(y, x + w - 1, c[1]);
    mvaddstr(y + h - 1, x, c[2]);
    mvaddstr(y + h - 1, x + w - 1, c[3]);
    attroff(tui_attr(th, ROLE_FRAME));
    if (title)
        tui_box_title(th, y, x, title, w - 6);
}

void tui_box_title(const tui_theme *th, int y, int x, const char *title, int max)
{
    int n = 0, cols = 0;  /* bytes of the title that fit in max columns */
    while (title[n] && cols < max) {
        n++;
        while ((title[n] & 0xC0) == 0x80)
            n++;
        cols++;
    }
    if (n < 1)
        return;
    attron(tui_attr(th, ROLE_HEADING));
    mvaddch(y, x + 2, ' ');
    addnstr(title, n);
    addch(' ');
    attroff(tui_attr(th, ROLE_HEADING));
}

typedef struct {
    unsigned char *dots;  /* one byte of braille bits per cell */
    int cw, ch;           /* cells */
    double x0, x1, y0, y1;
    double ystep;         /* the y labels' spacing */
} canvas;

static double value(const tui_sample *s, int series) { return series ? s->bound_cu : s->h; }

static void set_dot(canvas *c, int px, int py)
{
    /* Braille dot numbering: columns of 1-2-3-7 and 4-5-6-8, top to bottom. */
    static const unsigned char bit[2][4] = { { 0x01, 0x02, 0x04, 0x40 },
                                             { 0x08, 0x10, 0x20, 0x80 } };
    if (px < 0 || py < 0 || px >= 2 * c->cw || py >= 4 * c->ch)
        return;
    c->dots[(py / 4) * c->cw + px / 2] |= bit[px % 2][py % 4];
}

static void to_dots(const canvas *c, double t, double v, int *px, int *py)
{
    double fx = (t - c->x0) / (c->x1 - c->x0), fy = (v - c->y0) / (c->y1 - c->y0);
    *px = (int)lround(fx * (2 * c->cw - 1));
    *py = (int)lround((1 - fy) * (4 * c->ch - 1));
}

/* Bresenham between dots, so that steep parts of the curve stay connected. */
static void dot_line(canvas *c, int xa, int ya, int xb, int yb)
{
    int dx = abs(xb - xa), dy = -abs(yb - ya), sx = xa < xb ? 1 : -1, sy = ya < yb ? 1 : -1;
    int e = dx + dy;
    for (;;) {
        set_dot(c, xa, ya);
        if (xa == xb && ya == yb)
            return;
        int e2 = 2 * e;
        if (e2 >= dy) {
            e += dy;
            xa += sx;
        }
        if (e2 <= dx) {
            e += dx;
            ya += sy;
        }
    }
}

/* The data's range widened to multiples of a nice step (about four per axis), so that the
 * labels read 0.9, 0.95, 1 rather than 0.9054, 0.9443, 0.9832. Values within 2% of a step
 * of a multiple count as on it: the copper's round-off noise around zero reads 0, and the
 * line may overshoot the frame by less than a dot. */
static void y_range(const tui_samples *s, int series, double *lo, double *hi, double *step)
{
    double a = INFINITY, b = -INFINITY;
    for (size_t i = 0; i < s->n; i++) {
        double v = value(&s->v[i], series);
        if (isfinite(v)) {
            a = fmin(a, v);
            b = fmax(b, v);
        }
    }
    if (a > b) {
        a = 0;
        b = 1;
    }
    double span = fmax(b - a, fmax(1e-3 * fmax(fabs(a), fabs(b)), 1e-12));
    *step = tui_nice_ceil(span / 4);
    *lo = *step * floor(a / *step + 0.02);
    *hi = *step * ceil(b / *step - 0.02);
    if (*hi <= *lo)
        *hi = *lo + *step;
}

static void draw_series(canvas *c, const tui_samples *s, int series)
{
    int have = 0, lx = 0, ly = 0;
    for (size_t i = 0; i < s->n; i++) {
        double v = value(&s->v[i], series);
        if (!isfinite(v)) {
            have = 0;
            continue;
        }
        int px, py;
        to_dots(c, s->v[i].t, v, &px, &py);
        if (have)
            dot_line(c, lx, ly, px, py);
        else
            set_dot(c, px, py);
        lx = px;
        ly = py;
        have = 1;
    }
}

static void put_cell(unsigned char bits, int utf8)
{
    if (utf8) {
        char u[4] = { (char)0xE2, (char)(0xA0 | (bits >> 6)), (char)(0x80 | (bits & 0x3F)), 0 };
        addstr(u);
        return;
    }
    int top = bits & 0x1B, bottom = bits & 0xE4;  /* rows 1-2 and rows 3-4 of the dots */
    addch(top && bottom ? ':' : top ? '\'' : bottom ? '.' : ' ');
}

static void draw_canvas(const tui_theme *th, const canvas *c, const tui_plot_spec *sp, int y,
                        int x)
{
    int mark = -1;
    if (isfinite(sp->marker_t) && sp->marker_t > c->x0 && sp->marker_t < c->x1)
        mark = (int)lround((sp->marker_t - c->x0) / (c->x1 - c->x0) * (c->cw - 1));
    for (int j = 0; j < c->ch; j++) {
        move(y + j, x);
        for (int i = 0; i < c->cw; i++) {
            unsigned char b = c->dots[j * c->cw + i];
            if (b == 0 && i == mark) {
                attron(tui_attr(th, ROLE_DIM));
                addstr(sp->utf8 ? "┊" : ":");
                attroff(tui_attr(th, ROLE_DIM));
                continue;
            }
            attron(tui_attr(th, sp->role));
            put_cell(b, sp->utf8);
            attroff(tui_attr(th, sp->role));
        }
    }
}

/* Labels the top row with the range's top, the bottom row with its bottom and the middle
 * row with the middle, with as many decimals as the step needs. */
static void y_axis(const tui_theme *th, const canvas *c, int y, int x, int utf8)
{
    int decimals = (int)fmax(0, -floor(log10(c->ystep / 2) + 1e-9));
    int fixed = decimals <= 5 && fmax(fabs(c->y0), fabs(c->y1)) < 1e5;
    for (int j = 0; j < c->ch; j++) {
        int mid = c->ch >= 5 && j == c->ch / 2;
        int labelled = j == 0 || j == c->ch - 1 || mid;
        if (labelled) {
            double v = j == 0 ? c->y1 : mid ? 0.5 * (c->y0 + c->y1) : c->y0;
            attron(tui_attr(th, ROLE_DIM));
            if (fixed)
                mvprintw(y + j, x, "%*.*f", YLABEL_W - 1, decimals, v);
            else
                mvprintw(y + j, x, "%*.2g", YLABEL_W - 1, v);
            attroff(tui_attr(th, ROLE_DIM));
        }
        attron(tui_attr(th, ROLE_FRAME));
        mvaddstr(y + j, x + YLABEL_W - 1, labelled ? (utf8 ? "┤" : "+") : (utf8 ? "│" : "|"));
        attroff(tui_attr(th, ROLE_FRAME));
    }
}

static void x_axis(const tui_theme *th, const canvas *c, int y, int x, int utf8)
{
    attron(tui_attr(th, ROLE_FRAME));
    mvaddstr(y, x - 1, utf8 ? "└" : "+");
    for (int i = 0; i < c->cw; i++)
        addstr(i == 0 || i == c->cw - 1 || i == c->cw / 2 ? (utf8 ? "┬" : "+")
                                                            : (utf8 ? "─" : "-"));
    attroff(tui_attr(th, ROLE_FRAME));
    attron(tui_attr(th, ROLE_DIM));
    char right[32];
    snprintf(right, sizeof right, "%g %s", c->x1, utf8 ? "τ" : "tau");
    mvprintw(y + 1, x, "%g", c->x0);
    mvprintw(y + 1, x + c->cw / 2 - 1, "%g", 0.5 * (c->x0 + c->x1));
    mvaddstr(y + 1, x + c->cw - tui_text_width(right), right);
    attroff(tui_attr(th, ROLE_DIM));
}

/* The latest value right-aligned in the top border, and the title in what is left. */
static void top_border(const tui_theme *th, const tui_plot_spec *sp, const tui_samples *s,
                       int y, int x, int w)
{
    char buf[48] = "";
    if (s->n > 0)
        snprintf(buf, sizeof buf, " %.6g %s ", value(&s->v[s->n - 1], sp->series), sp->unit);
    int vw = tui_text_width(buf);
    attron(tui_attr(th, sp->role));
    mvaddstr(y, x + w - 1 - vw, buf);
    attroff(tui_attr(th, sp->role));
    tui_box_title(th, y, x, sp->title, w - vw - 6);
}

void tui_plot_draw(const tui_theme *th, const tui_plot_spec *sp, const tui_samples *s, int y,
                   int x, int h, int w)
{
    tui_box(th, y, x, h, w, NULL, sp->utf8);
    if (h < 6 || w < 24)
        return;
    canvas c = { .cw = w - 2 - YLABEL_W - 1, .ch = h - 4, .x0 = 0, .x1 = sp->xmax };
    c.dots = calloc((size_t)(c.cw * c.ch), 1);
    if (!c.dots)
        return;
    y_range(s, sp->series, &c.y0, &c.y1, &c.ystep);
    draw_series(&c, s, sp->series);
    y_axis(th, &c, y + 1, x + 1, sp->utf8);
    draw_canvas(th, &c, sp, y + 1, x + 1 + YLABEL_W);
    x_axis(th, &c, y + 1 + c.ch, x + 1 + YLABEL_W, sp->utf8);
    top_border(th, sp, s, y, x, w);
    free(c.dots);
}
