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
    b->ni = 0;
    b->failed = 0;
}

void gv_batch_free(gv_batch *b)
{
    free(b->v);
    free(b->idx);
    gv_batch_init(b, b->stride);
}

size_t gv_batch_vertices(const gv_batch *b)
{
    return b->n / (size_t)b->stride;
}

/* Makes room for `more` elements of `size` bytes in *p (cap elements now); 0 if done. */
static int grow(void **p, size_t *cap, size_t used, size_t more, size_t size, size_t first)
{
    if (used + more <= *cap)
        return 0;
    size_t c = *cap ? 2 * *cap : first;
    while (c < used + more)
        c *= 2;
    void *q = realloc(*p, c * size);
    if (!q)
        return -1;
    *p = q;
    *cap = c;
    return 0;
}

unsigned gv_batch_vertex(gv_batch *b, const float *v)
{
    size_t k = (size_t)b->stride;
    unsigned i = (unsigned)(b->n / k);
    if (b->failed)
        return 0;
    if (grow((void **)&b->v, &b->cap, b->n, k, sizeof *b->v, 1024 * k)) {
        b->failed = 1;
        return 0;
    }
    memcpy(b->v + b->n, v, k * sizeof *v);
    b->n += k;
    return i;
}

void gv_batch_tri(gv_batch *b, unsigned i0, unsigned i1, unsigned i2)
{
    if (b->failed)
        return;
    if (grow((void **)&b->idx, &b->capi, b->ni, 3, sizeof *b->idx, 3072)) {
        b->failed = 1;
        return;
    }
    b->idx[b->ni++] = i0;
    b->idx[b->ni++] = i1;
    b->idx[b->ni++] = i2;
}

void gv_batch_quad(gv_batch *b, unsigned i0, unsigned i1, unsigned i2, unsigned i3)
{
    gv_batch_tri(b, i0, i1, i2);
    gv_batch_tri(b, i0, i2, i3);
}

static unsigned solid_vertex(gv_batch *b, float x, float y, gv_rgba c)
{
    const float v[GV_SOLID_STRIDE] = { x, y, c.r, c.g, c.b, c.a };
    return gv_batch_vertex(b, v);
}

void gv_solid_tri(gv_batch *b, float x0, float y0, float x1, float y1, float x2, float y2,
                  gv_rgba c)
{
    unsigned i0 = solid_vertex(b, x0, y0, c), i1 = solid_vertex(b, x1, y1, c);
    gv_batch_tri(b, i0, i1, solid_vertex(b, x2, y2, c));
}

void gv_solid_rect(gv_batch *b, float x0, float y0, float x1, float y1, gv_rgba c)
{
    unsigned i0 = solid_vertex(b, x0, y0, c), i1 = solid_vertex(b, x1, y0, c);
    unsigned i2 = solid_vertex(b, x1, y1, c);
    gv_batch_quad(b, i0, i1, i2, solid_vertex(b, x0, y1, c));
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
    unsigned pl = 0, pr = 0;  /* the previous point's left and right vertices */
    for (int i = 0; i < n; i++) {
        float mx, my, hw = 0.5f * (w ? w[i] : width);
        miter(x, y, n, i, &mx, &my);
        unsigned l = solid_vertex(b, x[i] + hw * mx, y[i] + hw * my, c);
        unsigned r = solid_vertex(b, x[i] - hw * mx, y[i] - hw * my, c);
        if (i > 0)
            gv_batch_quad(b, pl, pr, r, l);
        pl = l, pr = r;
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
    unsigned i[4];
    for (int k = 0; k < 4; k++) {
        const float v[GV_FIELD_STRIDE] = { xy[2 * k], xy[2 * k + 1], s[k] };
        i[k] = gv_batch_vertex(b, v);
    }
    gv_batch_quad(b, i[0], i[1], i[2], i[3]);
}

void gv_grid_init(gv_grid *g)
{
    *g = (gv_grid){ .s = NULL };
    gv_batch_init(&g->quads, GV_GRID_STRIDE);
}

void gv_grid_free(gv_grid *g)
{
    free(g->s);
    gv_batch_free(&g->quads);
    gv_grid_init(g);
}

float *gv_grid_reset(gv_grid *g, int w, int h)
{
    gv_batch_clear(&g->quads);
    g->w = g->h = 0;
    size_t n = (size_t)w * (size_t)h;
    if (n > g->cap) {
        float *s = realloc(g->s, n * sizeof *s);
        if (!s) {
            g->quads.failed = 1;
            return NULL;
        }
        g->s = s;
        g->cap = n;
    }
    g->w = w;
    g->h = h;
    return g->s;
}

float gv_grid_u(const gv_grid *g, double col)
{
    return (float)((col + 0.5) / g->w);
}

float gv_grid_v(const gv_grid *g, double row)
{
    return (float)((row + 0.5) / g->h);
}
