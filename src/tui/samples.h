/* The time series the panel plots: one sample per output step, in a growable array. */
#ifndef TUI_SAMPLES_H
#define TUI_SAMPLES_H

#include <stddef.h>

typedef struct {
    double t, h, bound_cu;
} tui_sample;

typedef struct {
    tui_sample *v;
    size_t n, cap;
} tui_samples;

/* Appends x; returns 0, or -1 if memory ran out (the series is unchanged). */
int tui_samples_push(tui_samples *s, const tui_sample *x);
/* Appends every sample of from. Returns 0 or -1 (out of memory; some may be appended). */
int tui_samples_append(tui_samples *s, const tui_samples *from);
/* Drops every other sample (keeping the first and the last): long runs stay within memory
 * and a plot a few hundred dots wide loses nothing visible. */
void tui_samples_thin(tui_samples *s);
void tui_samples_clear(tui_samples *s);
void tui_samples_free(tui_samples *s);

#endif
