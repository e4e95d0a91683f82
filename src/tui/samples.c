#include "samples.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static int grow(tui_samples *s, int nx)
{
    size_t cap = s->cap ? 2 * s->cap : 256;
    tui_sample *v = realloc(s->v, cap * sizeof *v);
    if (!v)
        return -1;
    s->v = v;
    if (nx > 0) {
        double *h = realloc(s->hx, cap * (size_t)nx * sizeof(double));
        if (h)
            s->hx = h;
        double *cu = h ? realloc(s->cux, cap * (size_t)nx * sizeof(double)) : NULL;
        if (!cu)
            return -1;
        s->cux = cu;
    }
    s->cap = cap;
    return 0;
}

/* Columns of nx points from now on (the samples so far have none, or the series is empty). */
static int set_columns(tui_samples *s, int nx)
{
    size_t cap = s->cap ? s->cap : 1;
    double *h = malloc(cap * (size_t)nx * sizeof(double));
    double *cu = malloc(cap * (size_t)nx * sizeof(double));
    if (!h || !cu) {
        free(h);
        free(cu);
        return -1;
    }
    free(s->hx);
    free(s->cux);
    s->hx = h;
    s->cux = cu;
    s->nx = nx;
    for (size_t i = 0; i < s->n; i++)
        s->v[i].columns = 0;
    return 0;
}

/* Room for one more sample, with nx columns (0: none). */
static int make_room(tui_samples *s, int nx)
{
    if (nx > 0 && s->nx != nx && ((s->nx > 0 && s->n > 0) || set_columns(s, nx)))
        return -1;  /* another grid's columns: only an emptied series takes them */
    return s->n == s->cap ? grow(s, s->nx) : 0;
}

/* x with columns h and cu (NULL: none) of nx points. */
static int push_one(tui_samples *s, const tui_sample *x, const double *h, const double *cu,
                    int nx)
{
    if (make_room(s, h ? nx : 0))
        return -1;
    size_t k = (size_t)s->nx;
    s->v[s->n] = *x;
    s->v[s->n].columns = h != NULL;
    if (h) {
        memcpy(s->hx + s->n * k, h, k * sizeof(double));
        memcpy(s->cux + s->n * k, cu, k * sizeof(double));
    }
    s->n++;
    return 0;
}

int tui_samples_push(tui_samples *s, const tui_sample *x, const tui_film *f)
{
    int film = f && f->h && f->nx > 1;
    return push_one(s, x, film ? f->h : NULL, film ? f->cu : NULL, film ? f->nx : 0);
}

int tui_samples_append(tui_samples *s, const tui_samples *from)
{
    size_t nx = (size_t)from->nx;
    for (size_t i = 0; i < from->n; i++) {
        int c = from->v[i].columns;
        if (push_one(s, &from->v[i], c ? from->hx + i * nx : NULL, c ? from->cux + i * nx : NULL,
                     from->nx))
            return -1;
    }
    return 0;
}

static void move_sample(tui_samples *s, size_t to, size_t from)
{
    size_t nx = (size_t)s->nx;
    s->v[to] = s->v[from];
    if (nx) {
        memmove(s->hx + to * nx, s->hx + from * nx, nx * sizeof(double));
        memmove(s->cux + to * nx, s->cux + from * nx, nx * sizeof(double));
    }
}

void tui_samples_thin(tui_samples *s)
{
    if (s->n < 3)
        return;
    size_t last = s->n - 1, k = 0;
    for (size_t i = 0; i < last; i += 2)
        move_sample(s, k++, i);
    move_sample(s, k++, last);
    s->n = k;
}

void tui_samples_clear(tui_samples *s) { s->n = 0; }

void tui_samples_free(tui_samples *s)
{
    free(s->v);
    free(s->hx);
    free(s->cux);
    *s = (tui_samples){ 0 };
}

double tui_samples_value(const tui_samples *s, size_t i, int series, int ix)
{
    if (ix < 0 || ix >= s->nx)
        return series ? s->v[i].bound_cu : s->v[i].h;
    if (!s->v[i].columns)
        return NAN;
    return (series ? s->cux : s->hx)[i * (size_t)s->nx + (size_t)ix];
}

size_t tui_samples_at(const tui_samples *s, double t)
{
    size_t lo = 0, hi = s->n;  /* binary search: samples are in time order */
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (s->v[mid].t <= t)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}
