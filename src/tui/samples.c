#include "samples.h"

#include <stdlib.h>

int tui_samples_push(tui_samples *s, const tui_sample *x)
{
    if (s->n == s->cap) {
        size_t cap = s->cap ? 2 * s->cap : 256;
        tui_sample *v = realloc(s->v, cap * sizeof *v);
        if (!v)
            return -1;
        s->v = v;
        s->cap = cap;
    }
    s->v[s->n++] = *x;
    return 0;
}

int tui_samples_append(tui_samples *s, const tui_samples *from)
{
    for (size_t i = 0; i < from->n; i++)
        if (tui_samples_push(s, &from->v[i]))
            return -1;
    return 0;
}

void tui_samples_thin(tui_samples *s)
{
    if (s->n < 3)
        return;
    size_t last = s->n - 1, k = 0;
    for (size_t i = 0; i < last; i += 2)
        s->v[k++] = s->v[i];
    s->v[k++] = s->v[last];
    s->n = k;
}

void tui_samples_clear(tui_samples *s) { s->n = 0; }

void tui_samples_free(tui_samples *s)
{
    free(s->v);
    *s = (tui_samples){ 0 };
}
