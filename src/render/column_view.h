/* The frame of a 1D (uniaxial column) run: the gel column coloured by the bound copper b at
 * its current height, the profiles of b, beta, c and a over z, and h(t) so far. Builds a
 * gv_canvas, no GL. */
#ifndef GV_COLUMN_VIEW_H
#define GV_COLUMN_VIEW_H

#include "canvas.h"
#include "grid1d.h"

typedef struct {
    const gel_grid1d *z;
    const double *u;                  /* displacement at the gel nodes z_1..z_N (n_gel) */
    const double *b, *beta, *c, *a;   /* gel cells (for c and a, the column's first n_gel) */
    double t, t_end;
    const double *ht, *hh;            /* h(t) so far: nh points */
    int nh;
    double phi_star;                  /* the profiles are shown in units of phi_star */
    gv_scale b_scale;                 /* the column's colour map range */
} gv_column;

typedef struct {
    float col[4];      /* the column panel: x0, y0 (top), x1, y1 (bottom); z from 0 to ZMAX */
    float col_bar[4];
    float prof[4];     /* profiles over z */
    float hist[4];     /* h(t) */
} gv_column_layout;

enum { GV_COLUMN_ZMAX_PERCENT = 110 };  /* the column panel shows z from 0 to 1.1 H */

void gv_column_layout_get(const gv_canvas *c, int w, int h, const gv_scale *b_scale,
                          gv_column_layout *l);
gel_status gv_column_build(gv_canvas *c, int w, int h, const gv_column *col, gel_error *err);

#endif
