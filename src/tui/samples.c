#include "samples.h"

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

/* Columns are kept only if every sample has them: the first sample decides. */
static int push_columns(tui_samples *s, const double *h, const double *cu, int nx)
{
    if (s->n == 0 && s->nx != nx) {
        free(s->hx);
        free(s->cux);
        s->hx = s->cux = NULL;
        s->cap = 0;
        s->nx = nx;
    }
    if (s->nx != nx)
        return -1;
    if (s->n == s->cap && grow(s, nx))
        return -1;
    if (nx > 0) {
        memcpy(s->hx + s->n * (size_t)nx, h, (size_t)nx * sizeof(double));
        memcpy(s->cux + s->n * (size_t)nx, cu, (size_t)nx * sizeof(double));
    }
    return 0;
}

int tui_samples_push(tui_samples *s, const tui_sample *x, const tui_film *f)
{
    int film = f && f->h && f->nx > 1;
    if (push_columns(s, film ? f->h : NULL, film ? f->cu : NULL, film ? f->nx : 0))
        return -1;
    s->v[s->n++] = *x;
    return 0;
}

int tui_samples_append(tui_samples *s, const tui_samples *from)
{
    size_t nx = (size_t)from->nx;
    for (size_t i = 0; i < from->n; i++) {
        const double *h = nx ? from->hx + i * nx : NULL, *cu = nx ? from->cux + i * nx : NULL;
        if (push_columns(s, h, cu, from->nx))
            return -1;
        s->v[s->n++] = from->v[i];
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
