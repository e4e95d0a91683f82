#include "plot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tui_text.h"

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

/* ---- the canvas ---- */

int tui_canvas_init(tui_canvas *c, int cw, int ch, double x0, double x1, double y0, double y1)
{
    *c = (tui_canvas){ .cw = cw, .ch = ch, .x0 = x0, .x1 = x1, .y0 = y0, .y1 = y1 };
    if (cw < 1 || ch < 1)
        return -1;
    for (int l = 0; l < TUI_LAYERS; l++)
        if (!(c->dots[l] = calloc((size_t)cw * (size_t)ch, 1))) {
            tui_canvas_free(c);
            return -1;
        }
    return 0;
}

void tui_canvas_free(tui_canvas *c)
{
    for (int l = 0; l < TUI_LAYERS; l++) {
        free(c->dots[l]);
        c->dots[l] = NULL;
    }
}

static void set_dot(tui_canvas *c, int layer, int px, int py)
{
    /* Braille dot numbering: columns of 1-2-3-7 and 4-5-6-8, top to bottom. */
    static const unsigned char bit[2][4] = { { 0x01, 0x02, 0x04, 0x40 },
                                             { 0x08, 0x10, 0x20, 0x80 } };
    if (px < 0 || py < 0 || px >= 2 * c->cw || py >= 4 * c->ch)
        return;
    c->dots[layer][(py / 4) * c->cw + px / 2] |= bit[px % 2][py % 4];
}

static void to_dots(const tui_canvas *c, double x, double v, int *px, int *py)
{
    double fx = (x - c->x0) / (c->x1 - c->x0), fy = (v - c->y0) / (c->y1 - c->y0);
    /* clamped far outside, so that lround and the line below stay within int */
    *px = (int)lround(fmax(-1e6, fmin(1e6, fx * (2 * c->cw - 1))));
    *py = (int)lround(fmax(-1e6, fmin(1e6, (1 - fy) * (4 * c->ch - 1))));
}

/* Bresenham between dots, so that steep parts of the curve stay connected. */
static void dot_line(tui_canvas *c, int layer, int xa, int ya, int xb, int yb)
{
    int dx = abs(xb - xa), dy = -abs(yb - ya), sx = xa < xb ? 1 : -1, sy = ya < yb ? 1 : -1;
    int e = dx + dy;
    for (;;) {
        set_dot(c, layer, xa, ya);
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

void tui_canvas_series(tui_canvas *c, int layer, const double *x, const double *y, int n)
{
    int have = 0, lx = 0, ly = 0;
    for (int i = 0; i < n; i++) {
        if (!isfinite(x[i]) || !isfinite(y[i])) {
            have = 0;
            continue;
        }
        int px, py;
        to_dots(c, x[i], y[i], &px, &py);
        if (have)
            dot_line(c, layer, lx, ly, px, py);
        else
            set_dot(c, layer, px, py);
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

void tui_canvas_draw(const tui_theme *th, const tui_canvas *c, const tui_role roles[TUI_LAYERS],
                     int y, int x, int utf8, int mark_col, const char *mark, tui_role mark_role)
{
    for (int j = 0; j < c->ch; j++) {
        move(y + j, x);
        for (int i = 0; i < c->cw; i++) {
            int l = 0;
            while (l < TUI_LAYERS && !c->dots[l][j * c->cw + i])
                l++;
            attr_t a = l < TUI_LAYERS ? tui_attr(th, roles[l])
                                      : tui_attr(th, i == mark_col ? mark_role : ROLE_NORMAL);
            attron(a);
            if (l == TUI_LAYERS && i == mark_col)
                addstr(mark);
            else
                put_cell(l < TUI_LAYERS ? c->dots[l][j * c->cw + i] : 0, utf8);
            attroff(a);
        }
    }
}

/* ---- axes ---- */

/* Values within 2% of a step of a multiple count as on it: the copper's round-off noise
 * around zero reads 0, and the line may overshoot the frame by less than a dot. */
void tui_nice_range(double a, double b, double *lo, double *hi, double *step)
{
    if (!(a <= b)) {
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

/* Labels the top row with the range's top, the bottom row with its bottom and the middle
 * row with the middle, with as many decimals as the step needs. */
void tui_y_axis(const tui_theme *th, int rows, double y0, double y1, double step, int y, int x,
                int utf8)
{
    int decimals = (int)fmax(0, -floor(log10(step / 2) + 1e-9));
    int fixed = decimals <= 5 && fmax(fabs(y0), fabs(y1)) < 1e5;
    for (int j = 0; j < rows; j++) {
        int mid = rows >= 5 && j == rows / 2;
        int labelled = j == 0 || j == rows - 1 || mid;
        if (labelled) {
            double v = j == 0 ? y1 : mid ? 0.5 * (y0 + y1) : y0;
            attron(tui_attr(th, ROLE_DIM));
            if (fixed)
                mvprintw(y + j, x, "%*.*f", TUI_YLABEL_W - 1, decimals, v);
            else
                mvprintw(y + j, x, "%*.2g", TUI_YLABEL_W - 1, v);
            attroff(tui_attr(th, ROLE_DIM));
        }
        attron(tui_attr(th, ROLE_FRAME));
        mvaddstr(y + j, x + TUI_YLABEL_W - 1,
                 labelled ? (utf8 ? "┤" : "+") : (utf8 ? "│" : "|"));
        attroff(tui_attr(th, ROLE_FRAME));
    }
}

static void x_labels(const tui_theme *th, const tui_canvas *c, int y, int x, int utf8)
{
    char right[32];
    snprintf(right, sizeof right, "%g %s", c->x1, utf8 ? "τ" : "tau");
    attron(tui_attr(th, ROLE_DIM));
    mvprintw(y, x, "%g", c->x0);
    mvprintw(y, x + c->cw / 2 - 1, "%g", 0.5 * (c->x0 + c->x1));
    mvaddstr(y, x + c->cw - tui_text_width(right), right);
    attroff(tui_attr(th, ROLE_DIM));
}

static void x_axis(const tui_theme *th, const tui_canvas *c, int y, int x, int utf8)
{
    attron(tui_attr(th, ROLE_FRAME));
    mvaddstr(y, x - 1, utf8 ? "└" : "+");
    for (int i = 0; i < c->cw; i++)
        addstr(i == 0 || i == c->cw - 1 || i == c->cw / 2 ? (utf8 ? "┬" : "+")
                                                            : (utf8 ? "─" : "-"));
    attroff(tui_attr(th, ROLE_FRAME));
    x_labels(th, c, y + 1, x, utf8);
}

/* ---- the time plot ---- */

/* The latest value right-aligned in the top border, and the title in what is left. */
static void top_border(const tui_theme *th, const tui_plot_spec *sp, const tui_samples *s,
                       int y, int x, int w)
{
    char buf[48] = "";
    size_t i = s->n;
    while (i > 0 && !isfinite(tui_samples_value(s, i - 1, sp->series, sp->column)))
        i--;  /* the latest sample with this column */
    if (i > 0)
        snprintf(buf, sizeof buf, " %.6g %s ", tui_samples_value(s, i - 1, sp->series, sp->column),
                 sp->unit);
    int vw = tui_text_width(buf);
    attron(tui_attr(th, sp->role));
    mvaddstr(y, x + w - 1 - vw, buf);
    attroff(tui_attr(th, sp->role));
    tui_box_title(th, y, x, sp->title, w - vw - 6);
}

static void value_range(const tui_samples *s, const tui_plot_spec *sp, double *lo, double *hi)
{
    for (size_t i = 0; s && i < s->n; i++) {
        double v = tui_samples_value(s, i, sp->series, sp->column);
        if (isfinite(v) && s->v[i].t <= sp->xmax) {
            *lo = fmin(*lo, v);
            *hi = fmax(*hi, v);
        }
    }
}

/* The samples' series on a layer, through the samples that have a value there (a column is
 * kept only with some of them); returns -1 if out of memory. */
static int plot_samples(tui_canvas *c, int layer, const tui_samples *s, const tui_plot_spec *sp)
{
    if (!s || s->n == 0)
        return 0;
    double *t = malloc(2 * s->n * sizeof(double));
    if (!t)
        return -1;
    double *v = t + s->n;
    int n = 0;
    for (size_t i = 0; i < s->n; i++) {
        t[n] = s->v[i].t;
        v[n] = tui_samples_value(s, i, sp->series, sp->column);
        n += isfinite(v[n]) != 0;
    }
    tui_canvas_series(c, layer, t, v, n);
    free(t);
    return 0;
}

static int marker_column(const tui_canvas *c, double t)
{
    if (!isfinite(t) || t <= c->x0 || t >= c->x1)
        return -1;
    return (int)lround((t - c->x0) / (c->x1 - c->x0) * (c->cw - 1));
}

/* The top or the bottom row, whichever has room for label from column i on without
 * covering a curve; -1 if neither has. */
static int label_row(const tui_canvas *c, int i, const char *label)
{
    int n = tui_text_width(label);
    if (i + n > c->cw)
        return -1;
    for (int pass = 0; pass < 2; pass++) {
        int row = pass ? c->ch - 1 : 0, empty = 1;
        for (int l = 0; l < TUI_LAYERS; l++)
            for (int k = i; k < i + n; k++)
                empty = empty && !c->dots[l][row * c->cw + k];
        if (empty)
            return row;
    }
    return -1;
}

/* The event's label to the right of its line at canvas column i (screen (y, x) for row 0),
 * long or short, where it covers no curve. */
static void marker_label(const tui_theme *th, const tui_canvas *c, const tui_plot_spec *sp,
                         int y, int x, int i)
{
    for (int k = 0; k < 2; k++) {
        const char *label = sp->marker_label[k];
        int row = label ? label_row(c, i, label) : -1;
        if (row < 0)
            continue;
        attron(tui_attr(th, ROLE_CURSOR));
        mvaddstr(y + row, x, label);
        attroff(tui_attr(th, ROLE_CURSOR));
        return;
    }
}

void tui_plot_draw(const tui_theme *th, const tui_plot_spec *sp, const tui_samples *s,
                   const tui_samples *prev, int y, int x, int h, int w)
{
    tui_box(th, y, x, h, w, NULL, sp->utf8);
    if (h < 4 || w < 20)  /* the README's smallest panels: 22 columns (60x16), 4 rows (72x22) */
        return;
    int compact = h < 7;  /* the t labels in the bottom border */
    double lo = INFINITY, hi = -INFINITY, step;
    tui_canvas c;
    value_range(s, sp, &lo, &hi);
    value_range(prev, sp, &lo, &hi);
    tui_nice_range(lo, hi, &lo, &hi, &step);
    if (tui_canvas_init(&c, w - 2 - TUI_YLABEL_W, compact ? h - 2 : h - 4, 0, sp->xmax, lo, hi))
        return;
    if (plot_samples(&c, 0, s, sp) == 0 && plot_samples(&c, 1, prev, sp) == 0) {
        tui_role roles[TUI_LAYERS] = { sp->role, ROLE_PREV, ROLE_NORMAL };
        int mark = marker_column(&c, sp->marker_t), cx = x + 1 + TUI_YLABEL_W;
        tui_y_axis(th, c.ch, lo, hi, step, y + 1, x + 1, sp->utf8);
        tui_canvas_draw(th, &c, roles, y + 1, cx, sp->utf8, mark, sp->utf8 ? "┊" : ":",
                        ROLE_CURSOR);
        if (compact)
            x_labels(th, &c, y + h - 1, cx, sp->utf8);
        else
            x_axis(th, &c, y + 1 + c.ch, cx, sp->utf8);
        if (mark >= 0)
            marker_label(th, &c, sp, y + 1, cx + mark + 1, mark + 1);
        top_border(th, sp, s, y, x, w);
    }
    tui_canvas_free(&c);
}
