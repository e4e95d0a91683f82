/* The film's box for a 2D preset, across the screen: the surface h(x) over the period in
 * braille (t = 0 and the previous run at the same time faint behind it), the vertical flow
 * at the interface as a row of arrows, the bound copper b(x, z) in the gel as a colour map
 * of half blocks, and the x axis with the cursor. For a 1D preset: the z-profiles of b,
 * beta, c and a in the gel, side by side. */
#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "app.h"
#include "plot.h"

int tui_cursor_point(const tui_app *a) { return a->cursor >= 0 ? a->cursor : a->film.nx / 2; }

/* The first x point of screen column i of cw, and the column of point ix. */
static int first_point(int i, int cw, int nx) { return (int)((long)i * nx / cw); }
static int column_of(int ix, int cw, int nx) { return (int)(((long)ix * 2 + 1) * cw / (2L * nx)); }

/* ---- h(x) ---- */

/* The previous run's h(x) at this time, if it got this far (NULL: none): its latest
 * profile kept at or before it, if within a few output steps (not every sample keeps one). */
static const double *prev_profile(const tui_app *a)
{
    const tui_samples *p = &a->prev;
    if (p->n == 0 || p->nx != a->film.nx)
        return NULL;
    size_t i = tui_samples_at(p, a->film.t);
    while (i > 0 && !p->v[i].columns)
        i--;
    int near = fabs(p->v[i].t - a->film.t) <= 5 * a->view.cfg.run.output_dt;
    return p->v[i].columns && near ? p->hx + i * (size_t)p->nx : NULL;
}

/* One period of h, closed at x = Lambda, on a layer. */
static void periodic_series(tui_canvas *c, int layer, const double *h, int nx, double *xs,
                            double *ys)
{
    for (int i = 0; i <= nx; i++) {
        xs[i] = (double)i / nx;
        ys[i] = h[i % nx];
    }
    tui_canvas_series(c, layer, xs, ys, nx + 1);
}

static void extend(const double *v, int n, double *lo, double *hi)
{
    for (int i = 0; v && i < n; i++)
        if (isfinite(v[i])) {
            *lo = fmin(*lo, v[i]);
            *hi = fmax(*hi, v[i]);
        }
}

static void draw_surface(const tui_app *a, int y, int x, int rows, int cw)
{
    const tui_film *f = &a->film;
    const double *h0 = a->film0.nx == f->nx ? a->film0.h : NULL, *hp = prev_profile(a);
    double lo = INFINITY, hi = -INFINITY, step, buf[2 * 4097];
    tui_canvas c;
    if (f->nx > 4096)
        return;
    extend(f->h, f->nx, &lo, &hi);
    extend(h0, f->nx, &lo, &hi);
    extend(hp, f->nx, &lo, &hi);
    tui_nice_range(lo, hi, &lo, &hi, &step);
    if (tui_canvas_init(&c, cw, rows, 0, 1, lo, hi))
        return;
    periodic_series(&c, 0, f->h, f->nx, buf, buf + 4097);
    if (hp)
        periodic_series(&c, 1, hp, f->nx, buf, buf + 4097);
    if (h0)
        periodic_series(&c, 2, h0, f->nx, buf, buf + 4097);
    static const tui_role roles[TUI_LAYERS] = { ROLE_PLOT_H, ROLE_PREV, ROLE_DIM };
    tui_y_axis(&a->theme, rows, lo, hi, step, y, x, a->utf8);
    tui_canvas_draw(&a->theme, &c, roles, y, x + TUI_YLABEL_W, a->utf8,
                    column_of(tui_cursor_point(a), cw, f->nx), a->utf8 ? "│" : "|", ROLE_CURSOR);
    tui_canvas_free(&c);
}

/* ---- the flow at the interface ---- */

static double column_mean(const double *v, int i, int cw, int nx)
{
    int p0 = first_point(i, cw, nx), p1 = first_point(i + 1, cw, nx);
    if (p1 <= p0)
        p1 = p0 + 1;
    double sum = 0;
    for (int p = p0; p < p1; p++)
        sum += v[p];
    return sum / (p1 - p0);
}

static double max_abs(const double *v, int n)
{
    double m = 0;
    for (int i = 0; i < n; i++)
        m = fmax(m, fabs(v[i]));
    return m;
}

/* Up or down, in three sizes relative to the largest |flow| along x; a dot below 5%. */
static void flow_glyph(const tui_theme *th, double v, double vmax, int utf8)
{
    static const char *const up[2][3] = { { "'", "^", "A" }, { "╵", "↑", "⇑" } };
    static const char *const down[2][3] = { { ",", "v", "V" }, { "╷", "↓", "⇓" } };
    double r = vmax > 0 ? fabs(v) / vmax : 0;
    if (r < 0.05) {
        attron(tui_attr(th, ROLE_DIM));
        addstr(utf8 ? "·" : " ");
        attroff(tui_attr(th, ROLE_DIM));
        return;
    }
    int size = r < 0.35 ? 0 : r < 0.7 ? 1 : 2;
    tui_role role = v > 0 ? ROLE_FLOW_UP : ROLE_FLOW_DOWN;
    attron(tui_attr(th, role));
    addstr((v > 0 ? up : down)[utf8 ? 1 : 0][size]);
    attroff(tui_attr(th, role));
}

static void draw_flow(const tui_app *a, int y, int x, int cw, double vmax)
{
    attron(tui_attr(&a->theme, ROLE_DIM));
    mvprintw(y, x, "%*s", TUI_YLABEL_W - 1, "flow");
    attroff(tui_attr(&a->theme, ROLE_DIM));
    attron(tui_attr(&a->theme, ROLE_FRAME));
    addstr(a->utf8 ? "┤" : "+");
    attroff(tui_attr(&a->theme, ROLE_FRAME));
    for (int i = 0; i < cw; i++)
        flow_glyph(&a->theme, column_mean(a->film.flow, i, cw, a->film.nx), vmax, a->utf8);
}

/* ---- b(x, z) ---- */

/* The gel cell nearest to height z. */
static int cell_at(const tui_film *f, double z)
{
    int best = 0;
    for (int i = 1; i < f->nz; i++)
        if (fabs(f->zc[i] - z) < fabs(f->zc[best] - z))
            best = i;
    return best;
}

static int level_of(const tui_app *a, double b)
{
    int n = a->theme.map_levels;
    int l = (int)floor(b / (0.5 * a->film.phi_star) * n);
    return l < 0 ? 0 : l >= n ? n - 1 : l;
}

static int map_level(const tui_app *a, int i, int cw, int half, int halves)
{
    const tui_film *f = &a->film;
    int iz = cell_at(f, 1.0 - (half + 0.5) / halves);
    return level_of(a, column_mean(f->b + (size_t)iz * f->nx, i, cw, f->nx));
}

static void draw_map(const tui_app *a, int y, int x, int rows, int cw)
{
    for (int j = 0; j < rows; j++) {
        attron(tui_attr(&a->theme, ROLE_DIM));
        mvprintw(y + j, x, "%*s", TUI_YLABEL_W - 1, j == 0 ? "b  z=1" : j == rows - 1 ? "z=0" : "");
        attroff(tui_attr(&a->theme, ROLE_DIM));
        attron(tui_attr(&a->theme, ROLE_FRAME));
        addstr(a->utf8 ? "│" : "|");
        attroff(tui_attr(&a->theme, ROLE_FRAME));
        for (int i = 0; i < cw; i++)
            tui_map_cell(&a->theme, map_level(a, i, cw, 2 * j, 2 * rows),
                         map_level(a, i, cw, 2 * j + 1, 2 * rows), a->utf8);
    }
}

/* ---- the x axis, the cursor and the legend ---- */

/* Labels at 0, 1/4, ... 1 of the period, except where the cursor's mark would cover one. */
static void draw_x_axis(const tui_app *a, int y, int x, int cw)
{
    static const char *const labels[] = { "0", "0.25", "0.5", "0.75", "1" };
    int mark = column_of(tui_cursor_point(a), cw, a->film.nx);
    attron(tui_attr(&a->theme, ROLE_DIM));
    mvprintw(y, x, "%*s", TUI_YLABEL_W - 1, a->utf8 ? "x/Λ" : "x/L");
    for (int k = 0; k < 5; k++) {
        int len = (int)strlen(labels[k]);
        int at = k * (cw - 1) / 4 - (k == 4 ? len - 1 : k == 0 ? 0 : len / 2);
        if (mark < at - 1 || mark > at + len)
            mvaddstr(y, x + TUI_YLABEL_W + at, labels[k]);
    }
    attroff(tui_attr(&a->theme, ROLE_DIM));
    attron(tui_attr(&a->theme, ROLE_CURSOR));
    mvaddstr(y, x + TUI_YLABEL_W + mark, a->utf8 ? "▲" : "^");
    attroff(tui_attr(&a->theme, ROLE_CURSOR));
}

/* In the bottom border: the flow's scale and the colours of b from 0 to phi_star/2. */
static void draw_legend(const tui_app *a, int y, int x, int w, double vmax)
{
    char flow[64], lo[16], hi[32];
    int n = a->theme.map_levels;
    snprintf(flow, sizeof flow, " flow: arrow %s %.2g U0 ", a->utf8 ? "⇑ ≥" : "A >=", 0.7 * vmax);
    snprintf(lo, sizeof lo, " b 0 ");
    snprintf(hi, sizeof hi, " %.3g %s ", 0.5 * a->film.phi_star, a->utf8 ? "φ" : "phi");
    int need = (int)strlen(flow) + (int)strlen(lo) + n + (int)strlen(hi) + 2;
    if (need > w - 4)
        return;
    move(y, x + w - 2 - need);
    attron(tui_attr(&a->theme, ROLE_DIM));
    addstr(flow);
    addstr(lo);
    attroff(tui_attr(&a->theme, ROLE_DIM));
    for (int l = 0; l < n; l++)
        tui_map_cell(&a->theme, l, l, a->utf8);
    attron(tui_attr(&a->theme, ROLE_DIM));
    addstr(hi);
    attroff(tui_attr(&a->theme, ROLE_DIM));
}

/* "film h(x), ... at t = 0.30 τ" on the left, the cursor's x and h on the right. */
static void draw_title(const tui_app *a, int y, int x, int w)
{
    char left[96], right[96];
    int ix = tui_cursor_point(a);
    snprintf(left, sizeof left, "film h(x), flow, b(x, z) at t = %.2f %s", a->film.t, tui_tau(a));
    snprintf(right, sizeof right, " cursor x = %.3f %s: h = %.6g H ", (double)ix / a->film.nx,
             a->utf8 ? "Λ" : "L", a->film.h[ix]);
    int rw = tui_text_width(right);
    attron(tui_attr(&a->theme, ROLE_CURSOR));
    mvaddstr(y, x + w - 1 - rw, right);
    attroff(tui_attr(&a->theme, ROLE_CURSOR));
    tui_box_title(&a->theme, y, x, left, w - rw - 6);
}

void tui_draw_film(tui_app *a, int y, int x, int h, int w)
{
    int cw = w - 2 - TUI_YLABEL_W, rows = h - 4, mr = rows * 2 / 5 > 2 ? rows * 2 / 5 : 2;
    double vmax = max_abs(a->film.flow, a->film.nx);
    tui_box(&a->theme, y, x, h, w, NULL, a->utf8);
    draw_title(a, y, x, w);
    draw_surface(a, y + 1, x + 1, rows - mr, cw);
    draw_flow(a, y + 1 + rows - mr, x + 1, cw, vmax);
    draw_map(a, y + 2 + rows - mr, x + 1, mr, cw);
    draw_x_axis(a, y + 2 + rows, x + 1, cw);
    draw_legend(a, y + h - 1, x, w, vmax);
    a->film_x = x + 1 + TUI_YLABEL_W;
    a->film_w = cw;
    a->film_y = y + 1;
    a->film_h = h - 2;
}

/* ---- the 1D column's profiles ---- */

static const tui_role profile_roles[TUI_PROFILES] = { ROLE_PLOT_CU, ROLE_PROF_BETA, ROLE_PROF_C,
                                                      ROLE_PROF_A };

/* One profile against z (up, 0 to 1), from 0 to a nice top of its values and of t = 0's
 * (faint), the top in the heading. */
static void draw_profile(const tui_app *a, int k, int y, int x, int rows, int cw)
{
    const tui_film *f = &a->film;
    const double *v0 = a->film0.nz == f->nz ? a->film0.prof[k] : NULL;
    double lo = 0, hi = 0;
    tui_canvas c;
    extend(f->prof[k], f->nz, &lo, &hi);
    extend(v0, f->nz, &lo, &hi);
    hi = tui_nice_ceil(fmax(hi, 1e-12));
    char head[32];
    snprintf(head, sizeof head, "%s %.2g", tui_film_profile_name(k, a->utf8), hi);
    attron(tui_attr(&a->theme, profile_roles[k]));
    mvaddnstr(y, x, head, cw);
    attroff(tui_attr(&a->theme, profile_roles[k]));
    if (tui_canvas_init(&c, cw, rows, fmin(lo, 0), hi, 0, 1))
        return;
    tui_canvas_series(&c, 0, f->prof[k], f->zc, f->nz);
    if (v0)
        tui_canvas_series(&c, 1, v0, f->zc, f->nz);
    tui_role roles[TUI_LAYERS] = { profile_roles[k], ROLE_DIM, ROLE_DIM };
    tui_canvas_draw(&a->theme, &c, roles, y + 1, x, a->utf8, -1, "", ROLE_NORMAL);
    tui_canvas_free(&c);
}

void tui_draw_profiles(const tui_app *a, int y, int x, int h, int w)
{
    char title[96];
    snprintf(title, sizeof title, "z-profiles in the gel, t = %.2f %s", a->film.t, tui_tau(a));
    tui_box(&a->theme, y, x, h, w, title, a->utf8);
    int pw = (w - 2) / TUI_PROFILES;
    if (!a->film.h || h < 5 || pw < 6)
        return;
    for (int k = 0; k < TUI_PROFILES; k++)
        draw_profile(a, k, y + 1, x + 1 + k * pw, h - 3, pw - 1);
}
