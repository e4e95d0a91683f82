#include "film.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "streamline.h"

/* The supernatant's vertical map: the fraction of the upper half at height z > 1 is
 * ln(1 + (z - 1)/ELL) / ln(1 + alpha/ELL), logarithmic in the distance from the interface
 * with ELL = 1 H, so that the first tens of H (where the flow and the acid front are) get
 * most of the room while the lid at 1 + alpha stays in view. Monotone and continuous with
 * the gel's linear map at z = 1. */
static const double ELL = 1.0;

typedef struct {
    float x0, x1, ytop, ymid, ybot;
    double Lambda, alpha;
} film_map;

static float map_x(const film_map *m, double x)
{
    return m->x0 + (float)(x / m->Lambda) * (m->x1 - m->x0);
}

static float map_y(const film_map *m, double z)
{
    if (z <= 1)
        return m->ybot - (float)z * (m->ybot - m->ymid);
    return m->ymid - (float)(log1p((z - 1) / ELL) / log1p(m->alpha / ELL)) * (m->ymid - m->ytop);
}

static double unmap_z(const film_map *m, double y)
{
    if (y >= m->ymid)
        return (m->ybot - y) / (m->ybot - m->ymid);
    return 1 + ELL * expm1((m->ymid - y) / (m->ymid - m->ytop) * log1p(m->alpha / ELL));
}

/* dY/dz: the factor that pushes a vertical velocity into screen pixels. */
static double map_dydz(const film_map *m, double z)
{
    if (z <= 1)
        return -(m->ybot - m->ymid);
    return -(m->ymid - m->ytop) / (log1p(m->alpha / ELL) * (ELL + z - 1));
}

const char *gv_field_label(int field)
{
    static const char *const names[GEL_RFIELD_COUNT] = {
        "bound copper b", "free copper c", "free acid a", "fluid speed |U|/U\xE2\x82\x80",
        "gel pressure p",
    };
    return field >= 0 && field < GEL_RFIELD_COUNT ? names[field] : "?";
}

const char *gv_field_symbol(int field)
{
    static const char *const names[GEL_RFIELD_COUNT] = {
        "b", "c", "a", "|U|/U\xE2\x82\x80", "p",
    };
    return field >= 0 && field < GEL_RFIELD_COUNT ? names[field] : "?";
}

gv_cmap_id gv_field_cmap(int field)
{
    static const gv_cmap_id maps[GEL_RFIELD_COUNT] = {
        GV_CMAP_BLUES, GV_CMAP_GREENS, GV_CMAP_PURPLES, GV_CMAP_YLORBR, GV_CMAP_RDBU,
    };
    return field >= 0 && field < GEL_RFIELD_COUNT ? maps[field] : GV_CMAP_BLUES;
}

void gv_film_style_from_config(const gel_config *cfg, gv_film_style *st)
{
    const gel_render_opts *r = &cfg->render;
    const gel_model *m = &cfg->model;
    double a_max = cfg->front.phi_i;
    if (!isnan(cfg->event.time) && cfg->event.phi_i > a_max)
        a_max = cfg->event.phi_i;
    double p0 = -m->K * m->phi_p * m->phi_p / 2;  /* the pressure at t = 0 (sigma_zz = 0) */
    *st = (gv_film_style){
        .gel_field = r->gel_field, .sup_field = r->sup_field, .exaggerate = r->exaggerate,
        .alpha = m->alpha, .spacing = r->streamline_spacing,
    };
    st->scale[GEL_RFIELD_B] = (gv_scale){ 0, m->phi_star / 2, 0 };
    st->scale[GEL_RFIELD_C] = (gv_scale){ 0, m->phi_star / 2, 0 };
    st->scale[GEL_RFIELD_A] = (gv_scale){ 0, a_max > 0 ? a_max : 1, 0 };
    st->scale[GEL_RFIELD_SPEED] = (gv_scale){ r->speed_min, r->speed_max, 1 };
    st->scale[GEL_RFIELD_PRESSURE] = (gv_scale){ p0 - 1, p0 + 1, 0 };
}

void gv_film_layout_get(const gv_canvas *c, int w, int h, const gv_film_style *st,
                        gv_film_layout *l)
{
    float u = c->unit;
    float extra_g = gv_colorbar_extra(c, &st->scale[st->gel_field]);
    float extra_s = gv_colorbar_extra(c, &st->scale[st->sup_field]);
    float left = gv_label_width(c, GV_FONT_SMALL, "1000H") + 2.6f * u;
    float right = 2.0f * u + (extra_g > extra_s ? extra_g : extra_s) + 0.4f * u;
    float top = 2.4f * u, bottom = 3.3f * u;
    /* a frame too small for the decorations gets an empty plot, never an inverted one */
    float x1 = fmaxf(left, (float)w - right), y1 = fmaxf(top, (float)h - bottom);
    *l = (gv_film_layout){ .plot = { left, top, x1, y1 } };
    l->ymid = 0.5f * (l->plot[1] + l->plot[3]);
    float half = l->ymid - l->plot[1], bx = l->plot[2] + 1.0f * u;
    float sb[4] = { bx, l->plot[1] + 0.08f * half, bx + u, l->ymid - 0.08f * half };
    float gb[4] = { bx, l->ymid + 0.08f * half, bx + u, l->plot[3] - 0.08f * half };
    for (int i = 0; i < 4; i++) {
        l->sup_bar[i] = sb[i];
        l->gel_bar[i] = gb[i];
    }
}

/* ---- field values ---- */

/* The value of `field` in cell iz at x-point ix; NaN where the region has no such field. */
static double cell_value(const gel_fields *f, int field, int iz, int ix)
{
    size_t k = (size_t)iz * (size_t)f->nx + (size_t)ix;
    int gel = iz < f->z.n_gel;
    switch (field) {
    case GEL_RFIELD_B: return gel ? f->sp[GEL_SP_B][k] : NAN;
    case GEL_RFIELD_C: return f->sp[GEL_SP_C][k];
    case GEL_RFIELD_A: return f->sp[GEL_SP_A][k];
    case GEL_RFIELD_SPEED: return hypot(f->vx[k], f->vz[k]);
    case GEL_RFIELD_PRESSURE: return gel ? f->p[k] : NAN;
    default: return NAN;
    }
}

/* At gel face j: the mean of the gel cells on either side (the nearer one at the ends). */
static double face_value(const gel_fields *f, int field, int j, int ix)
{
    int lo = j > 0 ? j - 1 : 0, hi = j < f->z.n_gel ? j : f->z.n_gel - 1;
    return 0.5 * (cell_value(f, field, lo, ix) + cell_value(f, field, hi, ix));
}

/* ---- meshes ---- */

typedef struct {
    const gel_fields *f;
    const gv_film_style *st;
    film_map m;
    int cols;          /* nx + 1: column nx repeats column 0 at x = Lambda (periodic) */
    float *gx, *gy;    /* deformed gel vertices, (n_gel + 1) * cols */
} film_ctx;

static void gel_vertices(film_ctx *fc)
{
    const gel_fields *f = fc->f;
    double e = fc->st->exaggerate, dx = f->Lambda / f->nx;
    for (int j = 0; j <= f->z.n_gel; j++)
        for (int i = 0; i < fc->cols; i++) {
            size_t k = (size_t)j * (size_t)f->nx + (size_t)(i % f->nx);
            size_t v = (size_t)j * (size_t)fc->cols + (size_t)i;
            fc->gx[v] = map_x(&fc->m, i * dx + e * f->ux[k]);
            fc->gy[v] = map_y(&fc->m, f->z.face[j] + e * f->uz[k]);
        }
}

/* Whether columns c0 < i < c1 of the deformed mesh lie, in every row, within `tol` pixels
 * of the straight line between columns c0 and c1 (so that one quad per row can stand for
 * the cells between them). */
static int straight(const film_ctx *fc, int c0, int c1, float tol)
{
    int rows = fc->f->z.n_gel + 1;
    for (int j = 0; j < rows; j++) {
        size_t row = (size_t)j * (size_t)fc->cols;
        const float *x = fc->gx + row, *y = fc->gy + row;
        for (int i = c0 + 1; i < c1; i++) {
            float t = (float)(i - c0) / (float)(c1 - c0);
            if (fabsf(x[c0] + t * (x[c1] - x[c0]) - x[i]) > tol ||
                fabsf(y[c0] + t * (y[c1] - y[c0]) - y[i]) > tol)
                return 0;
        }
    }
    return 1;
}

/* The gel: its values on the mesh points (the mean of the gel cells above and below each
 * face) as a grid, shown through the deformed mesh. Where the mesh is straight across
 * several columns (everywhere but near a bump) one quad per row spans them, so that the
 * triangles are few and large; elsewhere every cell has its own. */
static void gel_mesh(film_ctx *fc, gv_grid *g)
{
    enum { MAX_RUN = 64 };
    const float tol = 0.05f;  /* pixels */
    const gel_fields *f = fc->f;
    const gv_scale *sc = &fc->st->scale[fc->st->gel_field];
    int rows = f->z.n_gel + 1;
    float *s = gv_grid_reset(g, fc->cols, rows);
    int *keep = malloc(sizeof(int) * (size_t)fc->cols);
    if (!s || !keep) {
        g->quads.failed = 1;
        free(keep);
        return;
    }
    for (int j = 0; j < rows; j++)
        for (int i = 0; i < fc->cols; i++)
            s[(size_t)j * (size_t)fc->cols + (size_t)i] =
                gv_scale_map(sc, face_value(f, fc->st->gel_field, j, i % f->nx));
    int nk = 0;
    keep[nk++] = 0;
    for (int c0 = 0; c0 + 1 < fc->cols;) {
        int c1 = c0 + 1;
        while (c1 + 1 < fc->cols && c1 + 1 - c0 <= MAX_RUN && straight(fc, c0, c1 + 1, tol))
            c1++;
        keep[nk++] = c1;
        c0 = c1;
    }
    gv_batch *b = &g->quads;
    unsigned first = (unsigned)gv_batch_vertices(b);
    for (int j = 0; j < rows; j++)
        for (int k = 0; k < nk; k++) {
            size_t v = (size_t)j * (size_t)fc->cols + (size_t)keep[k];
            const float p[GV_GRID_STRIDE] = { fc->gx[v], fc->gy[v], gv_grid_u(g, keep[k]),
                                              gv_grid_v(g, j) };
            gv_batch_vertex(b, p);
        }
    for (int j = 0; j + 1 < rows; j++)
        for (int k = 0; k + 1 < nk; k++) {
            unsigned v0 = first + (unsigned)(j * nk + k), v1 = v0 + (unsigned)nk;
            gv_batch_quad(b, v0, v0 + 1, v1 + 1, v1);
        }
    free(keep);
}

/* The supernatant as a grid of values: row 0 at the deformed gel surface (the first cell's
 * value), rows 1..n_sup at the cell centres, row n_sup + 1 at the lid (the last cell's);
 * column nx repeats column 0 (periodic). Drawn as one quad per band between rows, except
 * the band at the surface, which follows the surface column by column. */
static void sup_mesh(film_ctx *fc, gv_grid *g)
{
    const gel_fields *f = fc->f;
    const gv_scale *sc = &fc->st->scale[fc->st->sup_field];
    int ng = f->z.n_gel, ns = f->z.n_sup, rows = ns + 2;
    float *s = gv_grid_reset(g, fc->cols, rows);
    if (!s)
        return;
    for (int r = 0; r < rows; r++) {
        int cell = r == 0 ? ng : r <= ns ? ng + r - 1 : f->z.n - 1;
        for (int i = 0; i < f->nx; i++)
            s[(size_t)r * (size_t)fc->cols + (size_t)i] =
                gv_scale_map(sc, cell_value(f, fc->st->sup_field, cell, i));
        s[(size_t)r * (size_t)fc->cols + (size_t)f->nx] = s[(size_t)r * (size_t)fc->cols];
    }
    gv_batch *b = &g->quads;
    /* the band at the surface: a strip of quads between the surface and row 1 */
    float y1 = map_y(&fc->m, f->z.center[ng]), v0 = gv_grid_v(g, 0), v1 = gv_grid_v(g, 1);
    unsigned prev_lo = 0, prev_hi = 0;
    for (int i = 0; i < fc->cols; i++) {
        size_t k = (size_t)ng * (size_t)fc->cols + (size_t)i;
        float u = gv_grid_u(g, i), x = map_x(&fc->m, i * f->Lambda / f->nx);
        const float lo[GV_GRID_STRIDE] = { fc->gx[k], fc->gy[k], u, v0 };
        const float hi[GV_GRID_STRIDE] = { x, y1, u, v1 };
        unsigned a = gv_batch_vertex(b, lo), c = gv_batch_vertex(b, hi);
        if (i > 0)
            gv_batch_quad(b, prev_lo, a, c, prev_hi);
        prev_lo = a, prev_hi = c;
    }
    /* the bands above: flat, one quad each across the whole width */
    float x0 = fc->m.x0, x1 = fc->m.x1, u0 = gv_grid_u(g, 0), u1 = gv_grid_u(g, f->nx);
    for (int r = 1; r + 1 < rows; r++) {
        float ya = map_y(&fc->m, f->z.center[ng + r - 1]);
        float yb = map_y(&fc->m, r + 1 <= ns ? f->z.center[ng + r] : f->z.face[f->z.n]);
        float va = gv_grid_v(g, r), vb = gv_grid_v(g, r + 1);
        const float q[4][GV_GRID_STRIDE] = {
            { x0, ya, u0, va }, { x1, ya, u1, va }, { x1, yb, u1, vb }, { x0, yb, u0, vb },
        };
        unsigned i0 = gv_batch_vertex(b, q[0]), i1 = gv_batch_vertex(b, q[1]);
        unsigned i2 = gv_batch_vertex(b, q[2]);
        gv_batch_quad(b, i0, i1, i2, gv_batch_vertex(b, q[3]));
    }
}

/* The deformed mesh grid: about 50 columns and 6 rows of its lines, and the surface. */
static void mesh_lines(film_ctx *fc, gv_batch *b, float unit)
{
    const gel_fields *f = fc->f;
    int ng = f->z.n_gel, kx = f->nx / 50 > 1 ? f->nx / 50 : 1, kz = ng / 6 > 1 ? ng / 6 : 1;
    const gv_rgba grid = { 0.12f, 0.14f, 0.22f, 0.55f }, edge = { 0.05f, 0.05f, 0.1f, 1 };
    float *x = malloc(sizeof(float) * (size_t)(fc->cols > ng + 1 ? fc->cols : ng + 1));
    float *y = malloc(sizeof(float) * (size_t)(fc->cols > ng + 1 ? fc->cols : ng + 1));
    if (!x || !y) {
        b->failed = 1;
        free(x), free(y);
        return;
    }
    for (int i = 0; i < fc->cols; i += kx) {
        for (int j = 0; j <= ng; j++) {
            x[j] = fc->gx[(size_t)j * (size_t)fc->cols + (size_t)i];
            y[j] = fc->gy[(size_t)j * (size_t)fc->cols + (size_t)i];
        }
        gv_polyline(b, x, y, NULL, ng + 1, 0.07f * unit, grid);
    }
    for (int j = kz; j < ng; j += kz)
        gv_polyline(b, fc->gx + (size_t)j * (size_t)fc->cols, fc->gy + (size_t)j * (size_t)fc->cols,
                    NULL, fc->cols, 0.07f * unit, grid);
    gv_polyline(b, fc->gx + (size_t)ng * (size_t)fc->cols, fc->gy + (size_t)ng * (size_t)fc->cols,
                NULL, fc->cols, 0.12f * unit, edge);
    free(x);
    free(y);
}

/* ---- streamlines ---- */

typedef struct {
    const film_ctx *fc;
    double speed_min;
} flow_ctx;

/* Bilinear interpolation of the cell-centred lab-frame velocity at (x, z). */
static void velocity(const gel_fields *f, double x, double z, double *vx, double *vz)
{
    const double *zc = f->z.center;
    int n = f->z.n, lo = 0, hi = n - 1;
    if (z <= zc[0])
        hi = 0;
    else if (z >= zc[n - 1])
        lo = hi = n - 1;
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (zc[mid] <= z)
            lo = mid;
        else
            hi = mid;
    }
    double tz = hi > lo ? (z - zc[lo]) / (zc[hi] - zc[lo]) : 0;
    double fx = x / (f->Lambda / f->nx);
    int i0 = (int)floor(fx);
    double tx = fx - i0;
    i0 = ((i0 % f->nx) + f->nx) % f->nx;
    int i1 = (i0 + 1) % f->nx;
    const double *c[2] = { f->vx, f->vz };
    double *out[2] = { vx, vz };
    for (int q = 0; q < 2; q++) {
        const double *a = c[q] + (size_t)lo * (size_t)f->nx, *b = c[q] + (size_t)hi * (size_t)f->nx;
        *out[q] = (1 - tz) * ((1 - tx) * a[i0] + tx * a[i1]) + tz * ((1 - tx) * b[i0] + tx * b[i1]);
    }
}

static double screen_to_x(const film_map *m, double X)
{
    return (X - m->x0) / (m->x1 - m->x0) * m->Lambda;
}

/* The streamline field: the flow pushed into screen pixels; "outside" where it is slower
 * than the bottom of the speed scale, so that stagnant fluid gets no lines. */
static int screen_flow(void *ctx, double X, double Y, double *u, double *v)
{
    const flow_ctx *fl = ctx;
    const film_map *m = &fl->fc->m;
    double z = unmap_z(m, Y), vx, vz;
    velocity(fl->fc->f, screen_to_x(m, X), z, &vx, &vz);
    if (!(hypot(vx, vz) >= fl->speed_min))
        return 1;
    *u = vx * (m->x1 - m->x0) / m->Lambda;
    *v = vz * map_dydz(m, z);
    return 0;
}

/* Line width grows with ln(speed): from 0.04 unit at the bottom of the speed scale to
 * 0.22 unit at its top (Movie S1: "line width proportional to the logarithm"). */
static float line_width(const gv_scale *speed, double s, float unit)
{
    return (0.04f + 0.18f * gv_scale_map(speed, s)) * unit;
}

static void draw_streamline(const flow_ctx *fl, const gv_streamline *l, gv_batch *b,
                            float unit, float gap)
{
    const gv_rgba red = { 0.86f, 0.08f, 0.08f, 1 };
    const gv_scale *sp = &fl->fc->st->scale[GEL_RFIELD_SPEED];
    float *x = malloc(sizeof(float) * (size_t)l->n * 3);
    if (!x) {
        b->failed = 1;
        return;
    }
    float *y = x + l->n, *w = y + l->n;
    for (int i = 0; i < l->n; i++) {
        double vx, vz;
        velocity(fl->fc->f, screen_to_x(&fl->fc->m, l->x[i]), unmap_z(&fl->fc->m, l->y[i]),
                 &vx, &vz);
        x[i] = (float)l->x[i];
        y[i] = (float)l->y[i];
        w[i] = line_width(sp, hypot(vx, vz), unit);
    }
    gv_polyline(b, x, y, w, l->n, 0, red);
    /* arrowheads every `gap` of arc length, the first half a gap in */
    float arc = 0, next = 0.5f * gap;
    for (int i = 1; i < l->n; i++) {
        arc += hypotf(x[i] - x[i - 1], y[i] - y[i - 1]);
        if (arc < next)
            continue;
        gv_arrowhead(b, x[i], y[i], x[i] - x[i - 1], y[i] - y[i - 1], 3 * w[i] + 0.3f * unit, red);
        next += gap;
    }
    free(x);
}

static int streamlines(const film_ctx *fc, const float *plot, gv_batch *b, float unit)
{
    flow_ctx fl = { fc, fc->st->scale[GEL_RFIELD_SPEED].lo };
    if (plot[2] - plot[0] < 1 || plot[3] - plot[1] < 1)
        return 0;  /* no room for a line (and a zero spacing would never end) */
    gv_sl_opts o;
    gv_sl_defaults(&o, plot[0], plot[1], plot[2], plot[3]);
    o.spacing = fc->st->spacing * (plot[3] - plot[1]);
    o.step = o.spacing / 6;
    o.max_points = 20000;
    gv_sl_set set = { 0 };
    if (gv_streamlines(&o, screen_flow, &fl, &set)) {
        gv_sl_set_free(&set);
        return -1;
    }
    for (int i = 0; i < set.n; i++)
        draw_streamline(&fl, &set.line[i], b, unit, 7 * (float)o.spacing);
    gv_sl_set_free(&set);
    return 0;
}

/* ---- axes ---- */

static void axes(gv_canvas *c, const gv_film_layout *l, const film_map *m, double t)
{
    float u = c->unit, tick = 0.35f * u, lw = 0.08f * u;
    const float *p = l->plot;
    gv_frame(c, p, 0.1f * u);
    gv_line(&c->over, p[0], l->ymid, p[2], l->ymid, 0.05f * u, (gv_rgba){ 0, 0, 0, 0.5f });
    static const char *const xl[6] = { "0", "0.2L", "0.4L", "0.6L", "0.8L", "L" };
    for (int i = 0; i <= 5; i++) {
        float x = map_x(m, i * m->Lambda / 5);
        gv_line(&c->over, x, p[3], x, p[3] + tick, lw, GV_BLACK);
        gv_label(c, GV_FONT_SMALL, xl[i], x, p[3] + tick + 0.2f * u, GV_CENTER, GV_TOP, 0);
    }
    gv_label(c, GV_FONT_SMALL, "x", 0.5f * (p[0] + p[2]), p[3] + 2.0f * u, GV_CENTER, GV_TOP, 0);
    char top[32];
    snprintf(top, sizeof top, "%gH", 1 + m->alpha);
    const double zt[5] = { 0, 1, 10, 100, 1 + m->alpha };
    const char *const zl[5] = { "0", "1H", "10H", "100H", top };
    for (int i = 0; i < 5; i++) {
        if (zt[i] > 1 + m->alpha || (i >= 2 && i <= 3 && zt[i] > 0.5 * (1 + m->alpha)))
            continue;
        float y = map_y(m, zt[i]);
        gv_line(&c->over, p[0] - tick, y, p[0], y, lw, GV_BLACK);
        gv_label(c, GV_FONT_SMALL, zl[i], p[0] - tick - 0.25f * u, y, GV_RIGHT, GV_MIDDLE, 0);
    }
    float zx = p[0] - gv_label_width(c, GV_FONT_SMALL, "1000H") - 1.4f * u;
    gv_label(c, GV_FONT_SMALL, "z", zx, 0.5f * (p[1] + p[3]), GV_CENTER, GV_MIDDLE, 0);
    char title[48];
    snprintf(title, sizeof title, "t = %.2f \xCF\x84", t);
    gv_label(c, GV_FONT_LARGE, title, 0.5f * (p[0] + p[2]), 0.5f * p[1], GV_CENTER, GV_MIDDLE, 0);
}

gel_status gv_film_build(gv_canvas *c, int w, int h, const gel_fields *f,
                         const gv_film_style *st, gel_error *err)
{
    gv_canvas_clear(c);
    gv_film_layout l;
    gv_film_layout_get(c, w, h, st, &l);
    film_ctx fc = { .f = f, .st = st, .cols = f->nx + 1,
                    .m = { l.plot[0], l.plot[2], l.plot[1], l.ymid, l.plot[3], f->Lambda,
                           st->alpha } };
    size_t nv = (size_t)(f->z.n_gel + 1) * (size_t)fc.cols;
    fc.gx = malloc(sizeof(float) * nv);
    fc.gy = malloc(sizeof(float) * nv);
    int rc = fc.gx && fc.gy ? 0 : -1;
    if (rc == 0) {
        for (int i = 0; i < 4; i++)
            c->clip[i] = l.plot[i];
        c->map[0] = gv_field_cmap(st->sup_field);
        c->map[1] = gv_field_cmap(st->gel_field);
        gel_vertices(&fc);
        sup_mesh(&fc, &c->grid[0]);
        gel_mesh(&fc, &c->grid[1]);
        mesh_lines(&fc, &c->lines, c->unit);
        rc = streamlines(&fc, l.plot, &c->lines, c->unit);
        gv_colorbar(c, 0, l.sup_bar, &st->scale[st->sup_field], gv_field_label(st->sup_field),
                    gv_field_symbol(st->sup_field));
        gv_colorbar(c, 1, l.gel_bar, &st->scale[st->gel_field], gv_field_label(st->gel_field),
                    gv_field_symbol(st->gel_field));
        axes(c, &l, &fc.m, f->t);
    }
    free(fc.gx);
    free(fc.gy);
    if (rc || gv_canvas_failed(c))
        return gel_fail(err, GEL_ENOMEM, f->t, "render: out of memory");
    return GEL_OK;
}
