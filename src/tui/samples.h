/* The time series the panel plots: one sample per output step, in a growable array; for the
 * 2D film the samples taken with a film (worker.c: not every one) also keep h and the bound
 * copper of every column, so that the plots can follow any column picked afterwards. */
#ifndef TUI_SAMPLES_H
#define TUI_SAMPLES_H

#include <stddef.h>

#include "film_view.h"

typedef struct {
    double t, h, bound_cu;  /* the run's outputs: the centre band in 2D */
    int columns;            /* 1 if the columns of this sample are kept */
} tui_sample;

typedef struct {
    tui_sample *v;
    size_t n, cap;
    int nx;             /* columns per sample (0: none kept) */
    double *hx, *cux;   /* cap * nx: h(x) and the bound copper per column, sample by sample */
} tui_samples;

/* Appends x, with the columns of f when f is a film (nx > 1; NULL: none); returns 0, or -1
 * if memory ran out or f has another number of columns than the samples so far (the series
 * is unchanged). */
int tui_samples_push(tui_samples *s, const tui_sample *x, const tui_film *f);
/* Appends every sample of from. Returns 0 or -1 (out of memory; some may be appended). */
int tui_samples_append(tui_samples *s, const tui_samples *from);
/* Drops every other sample (keeping the first and the last): long runs stay within memory
 * and a plot a few hundred dots wide loses nothing visible. */
void tui_samples_thin(tui_samples *s);
void tui_samples_clear(tui_samples *s);
void tui_samples_free(tui_samples *s);

/* Sample i's h (series 0) or bound copper (series 1) at column ix: the outputs' centre band
 * when ix < 0 or the series keeps no columns, NaN if this sample has none. */
double tui_samples_value(const tui_samples *s, size_t i, int series, int ix);
/* The index of the last sample at or before t (0 if none is). */
size_t tui_samples_at(const tui_samples *s, double t);

#endif
