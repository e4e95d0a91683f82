#include "geom.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void gv_batch_init(gv_batch *b, int stride)
{
    *b = (gv_batch){ .stride = stride };
}

void gv_batch_clear(gv_batch *b)
{
    b->n = 0;
    b->failed = 0;
}

void gv_batch_free(gv_batch *b)
{
    free(b->v);
    gv_batch_init(b, b->stride);
}

size_t gv_batch_vertices(const gv_batch *b)
{
    return b->n / (size_t)b->stride;
}

void gv_batch_vertex(gv_batch *b, const float *v)
{
    size_t k = (size_t)b->stride;
    if (b->failed)
        return;
    if (b->n + k > b->cap) {
        size_t cap = b->cap ? 2 * b->cap : 1024 * k;
        float *nv = realloc(b->v, cap * sizeof *nv);
        if (!nv) {
            b->failed = 1;
            return;
        }
        b->v = nv;
        b->cap = cap;
    }
    memcpy(b->v + b->n, v, k * sizeof *v);
    b->n += k;
}

static void solid_vertex(gv_batch *b, float x, float y, gv_rgba c)
{
    const float v[GV_SOLID_STRIDE] = { x, y, c.r, c.g, c.b, c.a };
    gv_batch_vertex(b, v);
}

void gv_solid_tri(gv_batch *b, float x0, float y0, float x1, float y1, float x2, float y2,
                  gv_rgba c)
{
    solid_vertex(b, x0, y0, c);
    solid_vertex(b, x1, y1, c);
    solid_vertex(b, x2, y2, c);
}

void gv_solid_rect(gv_batch *b, float x0, float y0, float x1, float y1, gv_rgba c)
{
    gv_solid_tri(b, x0, y0, x1, y0, x1, y1, c);
    gv_solid_tri(b, x0, y0, x1, y1, x0, y1, c);
}

/* Unit normal (left of the direction) of segment a -> b; (0, 0) if degenerate. */
static void seg_normal(float ax, float ay, float bx, float by, float *nx, float *ny)
{
    float dx = bx - ax, dy = by - ay, len = sqrtf(dx * dx + dy * dy);
    *nx = len > 0 ? -dy / len : 0;
    *ny = len > 0 ? dx / len : 0;
}

/* The offset direction at point i: the average of the neighbouring segment normals,
 * lengthened by 1/cos(half the turn) so that the strip keeps its width, at most 2x. */
static void miter(const float *x, const float *y, int n, int i, float *mx, float *my)
{
    float n0x = 0, n0y = 0, n1x = 0, n1y = 0;
    if (i > 0)
        seg_normal(x[i - 1], y[i - 1], x[i], y[i], &n0x, &n0y);
    if (i < n - 1)
        seg_normal(x[i], y[i], x[i + 1], y[i + 1], &n1x, &n1y);
    if (i == 0) {
        n0x = n1x;
        n0y = n1y;
    } else if (i == n - 1) {
        n1x = n0x;
        n1y = n0y;
    }
    float sx = n0x + n1x, sy = n0y + n1y, len = sqrtf(sx * sx + sy * sy);
    if (len < 1e-6f) {
        *mx = n1x;
        *my = n1y;
        return;
    }
    sx /= len;
    sy /= len;
    float cosh = sx * n1x + sy * n1y;
    float scale = cosh > 0.5f ? 1 / cosh : 2;
    *mx = sx * scale;
    *my = sy * scale;
}

void gv_polyline(gv_batch *b, const float *x, const float *y, const float *w, int n,
                 float width, gv_rgba c)
{
    float plx = 0, ply = 0, prx = 0, pry = 0;
    for (int i = 0; i < n; i++) {
        float mx, my, hw = 0.5f * (w ? w[i] : width);
        miter(x, y, n, i, &mx, &my);
        float lx = x[i] + hw * mx, ly = y[i] + hw * my;
        float rx = x[i] - hw * mx, ry = y[i] - hw * my;
        if (i > 0) {
            gv_solid_tri(b, plx, ply, prx, pry, rx, ry, c);
            gv_solid_tri(b, plx, ply, rx, ry, lx, ly, c);
        }
        plx = lx, ply = ly, prx = rx, pry = ry;
    }
}

void gv_line(gv_batch *b, float x0, float y0, float x1, float y1, float width, gv_rgba c)
{
    const float x[2] = { x0, x1 }, y[2] = { y0, y1 };
    gv_polyline(b, x, y, NULL, 2, width, c);
}

void gv_arrowhead(gv_batch *b, float x, float y, float dx, float dy, float len, gv_rgba c)
{
    float d = sqrtf(dx * dx + dy * dy);
    if (d <= 0)
        return;
    dx /= d;
    dy /= d;
    float bx = x - len * dx, by = y - len * dy, hw = 0.45f * len;
    gv_solid_tri(b, x, y, bx - hw * dy, by + hw * dx, bx + hw * dy, by - hw * dx, c);
}

void gv_field_quad(gv_batch *b, const float *xy, const float *s)
{
    static const int order[6] = { 0, 1, 2, 0, 2, 3 };
    for (int k = 0; k < 6; k++) {
        int i = order[k];
        const float v[GV_FIELD_STRIDE] = { xy[2 * i], xy[2 * i + 1], s[i] };
        gv_batch_vertex(b, v);
    }
}
