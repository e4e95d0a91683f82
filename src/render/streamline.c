#include "streamline.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Every traced point goes into a uniform grid of cells of size `spacing`, so that the
 * distance test looks at 3x3 cells only. */
typedef struct {
    double x, y;
    int line, arc;   /* arc: signed step count from the seed, to skip a line's own neighbours */
} sl_point;

typedef struct {
    const gv_sl_opts *o;
    gv_field_fn f;
    void *ctx;
    int gw, gh;
    int *head;        /* gw * gh: first point of each cell, -1 if none */
    int *next;        /* per point: the next point in its cell */
    sl_point *pt;
    int npt, cap;
} sl_grid;

static int cell_of(const sl_grid *g, double x, double y, int *cx, int *cy)
{
    *cx = (int)floor((x - g->o->x0) / g->o->spacing);
    *cy = (int)floor((y - g->o->y0) / g->o->spacing);
    return *cx >= 0 && *cy >= 0 && *cx < g->gw && *cy < g->gh;
}

static int grid_add(sl_grid *g, double x, double y, int line, int arc)
{
    int cx, cy;
    if (!cell_of(g, x, y, &cx, &cy))
        return 0;
    if (g->npt == g->cap) {
        int cap = g->cap ? 2 * g->cap : 4096;
        sl_point *p = realloc(g->pt, sizeof *p * (size_t)cap);
        int *nx = realloc(g->next, sizeof *nx * (size_t)cap);
        if (p)
            g->pt = p;
        if (nx)
            g->next = nx;
        if (!p || !nx)
            return -1;
        g->cap = cap;
    }
    g->pt[g->npt] = (sl_point){ x, y, line, arc };
    g->next[g->npt] = g->head[cy * g->gw + cx];
    g->head[cy * g->gw + cx] = g->npt++;
    return 0;
}

/* Is (x, y) closer than d to a point of another line, or of this line more than `skip`
 * steps away along it? */
static int crowded(const sl_grid *g, double x, double y, double d, int line, int arc, int skip)
{
    int cx, cy;
    if (!cell_of(g, x, y, &cx, &cy))
        return 1;
    for (int j = cy - 1; j <= cy + 1; j++)
        for (int i = cx - 1; i <= cx + 1; i++) {
            if (i < 0 || j < 0 || i >= g->gw || j >= g->gh)
                continue;
            for (int k = g->head[j * g->gw + i]; k >= 0; k = g->next[k]) {
                const sl_point *p = &g->pt[k];
                if (p->line == line && abs(p->arc - arc) <= skip)
                    continue;
                if ((p->x - x) * (p->x - x) + (p->y - y) * (p->y - y) < d * d)
                    return 1;
            }
        }
    return 0;
}

/* The unit direction (times sign) at (x, y); 0 if outside or too slow. */
static int direction(const sl_grid *g, double x, double y, double sign, double *dx, double *dy,
                     double *speed)
{
    double u, v;
    if (g->f(g->ctx, x, y, &u, &v))
        return 0;
    *speed = sqrt(u * u + v * v);
    if (!(*speed >= g->o->min_speed) || *speed == 0)
        return 0;
    *dx = sign * u / *speed;
    *dy = sign * v / *speed;
    return 1;
}

/* One classical RK4 step of length h along the direction field. */
static int rk4(const sl_grid *g, double *x, double *y, double sign, double h)
{
    double k[4][2], s;
    static const double c[4] = { 0, 0.5, 0.5, 1 };
    for (int i = 0; i < 4; i++) {
        double px = *x + (i ? c[i] * h * k[i - 1][0] : 0);
        double py = *y + (i ? c[i] * h * k[i - 1][1] : 0);
        if (!direction(g, px, py, sign, &k[i][0], &k[i][1], &s))
            return 0;
    }
    *x += h / 6 * (k[0][0] + 2 * k[1][0] + 2 * k[2][0] + k[3][0]);
    *y += h / 6 * (k[0][1] + 2 * k[1][1] + 2 * k[2][1] + k[3][1]);
    return 1;
}

typedef struct {
    double *x, *y, *s;
    int n, cap;
} sl_half;

static int half_push(sl_half *h, double x, double y, double s)
{
    if (h->n == h->cap) {
        int cap = h->cap ? 2 * h->cap : 256;
        double *nx = realloc(h->x, sizeof(double) * (size_t)cap);
        if (nx) h->x = nx;
        double *ny = realloc(h->y, sizeof(double) * (size_t)cap);
        if (ny) h->y = ny;
        double *ns = realloc(h->s, sizeof(double) * (size_t)cap);
        if (ns) h->s = ns;
        if (!nx || !ny || !ns)
            return -1;
        h->cap = cap;
    }
    h->x[h->n] = x;
    h->y[h->n] = y;
    h->s[h->n++] = s;
    return 0;
}

/* Traces from the seed in one direction (sign +1 forward, -1 backward) into h, not
 * including the seed itself. */
static int trace(sl_grid *g, double x, double y, double sign, int line, sl_half *h)
{
    const gv_sl_opts *o = g->o;
    double dtest = o->sep_test * o->spacing, dx, dy, speed;
    int skip = (int)ceil(2.0 * dtest / o->step) + 2;
    for (int k = 1; k <= o->max_points; k++) {
        if (!rk4(g, &x, &y, sign, o->step) || !direction(g, x, y, 1, &dx, &dy, &speed))
            break;
        if (crowded(g, x, y, dtest, line, (int)sign * k, skip))
            break;
        if (half_push(h, x, y, speed) || grid_add(g, x, y, line, (int)sign * k) < 0)
            return -1;
    }
    return 0;
}

/* Joins backward (reversed) + seed + forward into one line in flow order. */
static int assemble(const sl_half *bw, const sl_half *fw, double sx, double sy, double ss,
                    gv_streamline *l)
{
    int n = bw->n + 1 + fw->n;
    l->n = n;
    l->x = malloc(sizeof(double) * (size_t)n);
    l->y = malloc(sizeof(double) * (size_t)n);
    l->speed = malloc(sizeof(double) * (size_t)n);
    if (!l->x || !l->y || !l->speed)
        return -1;
    for (int i = 0; i < bw->n; i++) {
        l->x[i] = bw->x[bw->n - 1 - i];
        l->y[i] = bw->y[bw->n - 1 - i];
        l->speed[i] = bw->s[bw->n - 1 - i];
    }
    l->x[bw->n] = sx;
    l->y[bw->n] = sy;
    l->speed[bw->n] = ss;
    for (int i = 0; i < fw->n; i++) {
        l->x[bw->n + 1 + i] = fw->x[i];
        l->y[bw->n + 1 + i] = fw->y[i];
        l->speed[bw->n + 1 + i] = fw->s[i];
    }
    return 0;
}

static int set_push(gv_sl_set *s, gv_streamline **l)
{
    if (s->n == s->cap) {
        int cap = s->cap ? 2 * s->cap : 64;
        gv_streamline *nl = realloc(s->line, sizeof *nl * (size_t)cap);
        if (!nl)
            return -1;
        s->line = nl;
        s->cap = cap;
    }
    *l = &s->line[s->n++];
    memset(*l, 0, sizeof **l);
    return 0;
}

/* Removes the points added since mark (they are at the heads of their cells, in reverse
 * order of addition), for a line too short to keep. */
static void grid_pop(sl_grid *g, int mark)
{
    while (g->npt > mark) {
        const sl_point *p = &g->pt[--g->npt];
        int cx, cy;
        cell_of(g, p->x, p->y, &cx, &cy);
        g->head[cy * g->gw + cx] = g->next[g->npt];
    }
}

/* Keeps the traced line if it is longer than 1.5 spacings (shorter ones are clutter); its
 * points are in the grid already (added while tracing, so that closed orbits stop where
 * they meet themselves). */
static int keep_line(sl_grid *g, int mark, const sl_half *bw, const sl_half *fw, double sx,
                     double sy, double ss, gv_sl_set *out)
{
    if ((bw->n + fw->n) * g->o->step < 1.5 * g->o->spacing) {
        grid_pop(g, mark);
        return 0;
    }
    gv_streamline *l;
    if (set_push(out, &l) || assemble(bw, fw, sx, sy, ss, l))
        return -1;
    return 0;
}

static int seed(sl_grid *g, double x, double y, gv_sl_set *out)
{
    const gv_sl_opts *o = g->o;
    double dx, dy, speed;
    if (!direction(g, x, y, 1, &dx, &dy, &speed) ||
        crowded(g, x, y, 0.99 * o->spacing, -1, 0, 0))  /* a line a spacing away is fine */
        return 0;
    sl_half fw = { 0 }, bw = { 0 };
    int mark = g->npt;
    int rc = grid_add(g, x, y, out->n, 0) < 0 ? -1 : 0;
    if (rc == 0)
        rc = trace(g, x, y, 1, out->n, &fw);
    if (rc == 0)
        rc = trace(g, x, y, -1, out->n, &bw);
    if (rc == 0)
        rc = keep_line(g, mark, &bw, &fw, x, y, speed, out);
    free(fw.x), free(fw.y), free(fw.s);
    free(bw.x), free(bw.y), free(bw.s);
    return rc;
}

void gv_sl_defaults(gv_sl_opts *o, double x0, double y0, double x1, double y1)
{
    double spacing = (y1 - y0) / 20;
    *o = (gv_sl_opts){ .x0 = x0, .y0 = y0, .x1 = x1, .y1 = y1, .spacing = spacing,
                       .sep_test = 0.5, .step = spacing / 8, .min_speed = 0,
                       .max_points = 100000 };
}

int gv_streamlines(const gv_sl_opts *o, gv_field_fn f, void *ctx, gv_sl_set *out)
{
    gv_sl_set_free(out);
    sl_grid g = { .o = o, .f = f, .ctx = ctx };
    g.gw = (int)ceil((o->x1 - o->x0) / o->spacing);
    g.gh = (int)ceil((o->y1 - o->y0) / o->spacing);
    if (g.gw < 1 || g.gh < 1)
        return 0;
    g.head = malloc(sizeof(int) * (size_t)g.gw * (size_t)g.gh);
    if (!g.head)
        return -1;
    for (int i = 0; i < g.gw * g.gh; i++)
        g.head[i] = -1;
    int rc = 0;
    /* Seeds at the cell centres, row by row; the crowding test keeps the lines apart. */
    for (int j = 0; j < g.gh && rc == 0; j++)
        for (int i = 0; i < g.gw && rc == 0; i++)
            rc = seed(&g, o->x0 + (i + 0.5) * o->spacing, o->y0 + (j + 0.5) * o->spacing, out);
    free(g.head);
    free(g.next);
    free(g.pt);
    return rc;
}

void gv_sl_set_free(gv_sl_set *s)
{
    for (int i = 0; i < s->n; i++) {
        free(s->line[i].x);
        free(s->line[i].y);
        free(s->line[i].speed);
    }
    free(s->line);
    *s = (gv_sl_set){ 0 };
}
