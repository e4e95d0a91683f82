/* What the panel draws of the fields at one output time, taken from the core's snapshot
 * (gel_sim_fields) on the solver thread and copied to the panel: the film's surface h(x),
 * its bound copper per column, the vertical flow at the interface and the bound copper
 * b(x, z) in the gel; for the 1D column the z-profiles of b, beta, c and a in the gel. */
#ifndef TUI_FILM_H
#define TUI_FILM_H

#include "gel_error.h"
#include "sim.h"

enum { TUI_PROFILES = 4 };  /* b, beta, c, a */

typedef struct {
    int nx;          /* points in x (1: the column) */
    int nz;          /* gel cells */
    double Lambda;   /* the period (1 for the column) */
    double t;
    double *h;       /* nx: 1 + u_z at the gel's top */
    double *cu;      /* nx: integral of b over the gel's depth */
    double *flow;    /* nx: lab-frame vertical fluid velocity at z = 1 (vz_top: U0, > 0 out of the gel) */
    double *b;       /* nz * nx, row-major in z from the bottom: b in the gel */
    double *prof[TUI_PROFILES];  /* nz each, at x = Lambda / 2: b, beta, c, a */
    double *zc;      /* nz: gel cell centres (reference coordinates, 0..1) */
    double phi_star; /* for the colour scale of b (0..phi_star) */
} tui_film;

/* The profile names, in prof[] order, for the screen ("β" when utf8). */
const char *tui_film_profile_name(int k, int utf8);

/* Fills f from the simulation's fields (allocating on first use or when the grid changed).
 * Returns GEL_OK, or an error with err set (f unchanged but valid). */
gel_status tui_film_take(tui_film *f, const gel_sim *s, gel_error *err);
/* dst = src, reallocating dst as needed; returns 0 or -1 (out of memory: dst emptied). */
int tui_film_copy(tui_film *dst, const tui_film *src);
void tui_film_free(tui_film *f);

#endif
