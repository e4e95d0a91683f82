#include "column_view.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

typedef struct {
    const float *r;            /* panel rectangle */
    double xlo, xhi, ylo, yhi;
} axes2;

static float ax_x(const axes2 *a, double x)
{
    return a->r[0] + (float)((x - a->xlo) / (a->xhi - a->xlo)) * (a->r[2] - a->r[0]);
}

static float ax_y(const axes2 *a, double y)
{
    return a->r[3] - (float)((y - a->ylo) / (a->yhi - a->ylo)) * (a->r[3] - a->r[1]);
}

void gv_column_layout_get(const gv_canvas *c, int w, int h, const gv_scale *b_scale,
                          gv_column_layout *l)
{
    float u = c->unit, top = 2.4f * u, bottom = fmaxf(top, (float)h - 3.3f * u);
    float cx0 = 3.2f * u, cw = 0.06f * (float)w > 3 * u ? 0.06f * (float)w : 3 * u;
    float bx0 = cx0 + cw + 0.8f * u, span = bottom - top;
    float px0 = bx0 + u + gv_colorbar_extra(c, b_scale) + 6.0f * u, hx1 = (float)w - 1.0f * u;
    float pw = fmaxf(0, (hx1 - px0 - 4.5f * u) / 2);  /* empty, never inverted, panels */
    const float r[4][4] = {
        { cx0, top, cx0 + cw, bottom },
        { bx0, top + 0.1f * span, bx0 + u, bottom - 0.1f * span },
        { px0, top, px0 + pw, bottom },
        { hx1 - pw, top, hx1, bottom },
    };
    for (int i = 0; i < 4; i++) {
        l->col[i] = r[0][i];
        l->col_bar[i] = r[1][i];
        l->prof[i] = r[2][i];
        l->hist[i] = r[3][i];
    }
}

/* Ticks and labels on the left and bottom of a panel, and the axis labels. */
static void panel_axes(gv_canvas *c, const axes2 *a, const char *xlabel, const char *ylabel,
                       int xticks)
{
    float u = c->unit, tick = 0.35f * u, lw = 0.08f * u;
    double v[12];
    char buf[32];
    gv_frame(c, a->r, 0.1f * u);
    int n = xticks ? gv_nice_ticks(a->xlo, a->xhi, 6, v) : 0;
    for (int i = 0; i < n; i++) {
        float x = ax_x(a, v[i]);
        gv_line(&c->over, x, a->r[3], x, a->r[3] + tick, lw, GV_BLACK);
        gv_tick_label(v[i], 0, buf, sizeof buf);
        gv_label(c, GV_FONT_SMALL, buf, x, a->r[3] + tick + 0.2f * u, GV_CENTER, GV_TOP, 0);
    }
    float widest = 0;
    n = gv_nice_ticks(a->ylo, a->yhi, 6, v);
    for (int i = 0; i < n; i++) {
        float y = ax_y(a, v[i]);
        gv_line(&c->over, a->r[0] - tick, y, a->r[0], y, lw, GV_BLACK);
        gv_tick_label(v[i], 0, buf, sizeof buf);
        gv_label(c, GV_FONT_SMALL, buf, a->r[0] - tick - 0.25f * u, y, GV_RIGHT, GV_MIDDLE, 0);
        float w = gv_label_width(c, GV_FONT_SMALL, buf);
        widest = w > widest ? w : widest;
    }
    gv_label(c, GV_FONT_SMALL, xlabel, 0.5f * (a->r[0] + a->r[2]), a->r[3] + 1.9f * u, GV_CENTER,
             GV_TOP, 0);
    if (ylabel)
        gv_label(c, GV_FONT_SMALL, ylabel, a->r[0] - tick - 0.6f * u - widest,
                 0.5f * (a->r[1] + a->r[3]), GV_CENTER, GV_BOTTOM, 1);
}

/* The gel column at its deformed height, coloured by b (vertex values: face means). */
static void column_bar(gv_canvas *c, const gv_column_layout *l, const gv_column *col)
{
    const gel_grid1d *g = col->z;
    axes2 a = { l->col, 0, 1, 0, GV_COLUMN_ZMAX_PERCENT / 100.0 };
    for (int j = 0; j < g->n_gel; j++) {
        double z0 = g->face[j] + (j > 0 ? col->u[j - 1] : 0), z1 = g->face[j + 1] + col->u[j];
        double b0 = j > 0 ? 0.5 * (col->b[j - 1] + col->b[j]) : col->b[0];
        double b1 = j + 1 < g->n_gel ? 0.5 * (col->b[j] + col->b[j + 1]) : col->b[j];
        float y0 = ax_y(&a, z0), y1 = ax_y(&a, z1);
        const float xy[8] = { l->col[0], y0, l->col[2], y0, l->col[2], y1, l->col[0], y1 };
        const float s[4] = { gv_scale_map(&col->b_scale, b0), gv_scale_map(&col->b_scale, b0),
                             gv_scale_map(&col->b_scale, b1), gv_scale_map(&col->b_scale, b1) };
        gv_field_quad(&c->field[1], xy, s);
    }
    float top = ax_y(&a, g->face[g->n_gel] + col->u[g->n_gel - 1]);
    gv_line(&c->lines, l->col[0], top, l->col[2], top, 0.12f * c->unit, GV_BLACK);
    float y1 = ax_y(&a, 1.0);
    gv_line(&c->over, l->col[0], y1, l->col[2], y1, 0.05f * c->unit, (gv_rgba){ 0, 0, 0, 0.5f });
    panel_axes(c, &a, "gel", "z/H", 0);
    gv_colorbar(c, 1, l->col_bar, &col->b_scale, "bound copper b", "b");
}

static void profiles(gv_canvas *c, const gv_column_layout *l, const gv_column *col)
{
    const gel_grid1d *g = col->z;
    axes2 a = { l->prof, 0, 1, 0, 1.05 };
    const double *f[4] = { col->b, col->beta, col->c, col->a };
    static const char *const names[4] = { "bound copper b", "bound acid \xCE\xB2",
                                          "free copper c", "free acid a" };
    const gv_rgba colours[4] = { { 0.1f, 0.3f, 0.8f, 1 }, { 0.8f, 0.1f, 0.7f, 1 },
                                 { 0.1f, 0.6f, 0.2f, 1 }, { 0.85f, 0.2f, 0.1f, 1 } };
    float *x = malloc(sizeof(float) * (size_t)g->n_gel * 2);
    if (!x) {
        c->lines.failed = 1;
        return;
    }
    float *y = x + g->n_gel, u = c->unit;
    for (int k = 0; k < 4; k++) {
        for (int j = 0; j < g->n_gel; j++) {
            x[j] = ax_x(&a, g->center[j]);
            y[j] = ax_y(&a, f[k][j] / col->phi_star);
        }
        gv_polyline(&c->lines, x, y, NULL, g->n_gel, 0.14f * u, colours[k]);
        float ly = l->prof[1] + (1.0f + 1.3f * k) * u, lx = l->prof[0] + 0.8f * u;
        gv_line(&c->over, lx, ly, lx + 1.8f * u, ly, 0.14f * u, colours[k]);
        gv_label(c, GV_FONT_SMALL, names[k], lx + 2.3f * u, ly, GV_LEFT, GV_MIDDLE, 0);
    }
    free(x);
    panel_axes(c, &a, "reference height z/H", "volume fraction / \xCF\x86*", 1);
}

static void history(gv_canvas *c, const gv_column_layout *l, const gv_column *col)
{
    double lo = INFINITY, hi = -INFINITY;
    for (int i = 0; i < col->nh; i++) {
        lo = fmin(lo, col->hh[i]);
        hi = fmax(hi, col->hh[i]);
    }
    if (col->nh == 0)
        lo = hi = 1;
    double pad = fmax(0.08 * (hi - lo), 5e-4);
    axes2 a = { l->hist, 0, col->t_end > 0 ? col->t_end : 1, lo - pad, hi + pad };
    float *x = malloc(sizeof(float) * (size_t)(col->nh > 0 ? col->nh : 1) * 2);
    if (!x) {
        c->lines.failed = 1;
        return;
    }
    float *y = x + col->nh;
    for (int i = 0; i < col->nh; i++) {
        x[i] = ax_x(&a, col->ht[i]);
        y[i] = ax_y(&a, col->hh[i]);
    }
    const gv_rgba ink = { 0.1f, 0.1f, 0.35f, 1 };
    if (col->nh > 1)
        gv_polyline(&c->lines, x, y, NULL, col->nh, 0.14f * c->unit, ink);
    if (col->nh > 0) {
        float r = 0.25f * c->unit;
        gv_solid_rect(&c->lines, x[col->nh - 1] - r, y[col->nh - 1] - r, x[col->nh - 1] + r,
                      y[col->nh - 1] + r, ink);
    }
    free(x);
    panel_axes(c, &a, "time t/\xCF\x84", "gel height h/H", 1);
}

gel_status gv_column_build(gv_canvas *c, int w, int h, const gv_column *col, gel_error *err)
{
    gv_canvas_clear(c);
    gv_column_layout l;
    gv_column_layout_get(c, w, h, &col->b_scale, &l);
    c->clip[0] = 0;
    c->clip[1] = 0;
    c->clip[2] = (float)w;
    c->clip[3] = (float)h;
    c->map[0] = c->map[1] = GV_CMAP_BLUES;
    column_bar(c, &l, col);
    profiles(c, &l, col);
    history(c, &l, col);
    char title[80];
    double hnow = col->z->face[col->z->n_gel] + col->u[col->z->n_gel - 1];
    snprintf(title, sizeof title, "t = %.2f \xCF\x84      h = %.4f H", col->t, hnow);
    gv_label(c, GV_FONT_LARGE, title, 0.5f * (float)w, 1.2f * c->unit, GV_CENTER, GV_MIDDLE, 0);
    if (gv_canvas_failed(c))
        return gel_fail(err, GEL_ENOMEM, col->t, "render: out of memory");
    return GEL_OK;
}
