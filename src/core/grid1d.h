/* The z-grid of one column: gel cells on 0 < z < 1, supernatant cells on 1 < z < 1 + alpha.
 * Cells are finite volumes; the grid is reused per Fourier mode by the 2D solver. */
#ifndef GRID1D_H
#define GRID1D_H

#include "gel_config.h"
#include "gel_error.h"

typedef struct {
    int n_gel, n_sup, n;   /* cells in gel, supernatant, total (gel first, bottom up) */
    double *face;          /* n + 1 face positions, face[0] = 0, face[n_gel] = 1 */
    double *center;        /* n cell centres */
    double *width;         /* n cell widths */
} gel_grid1d;

/* Gel cells shrink geometrically toward the interface by grid.gel_ratio; supernatant cells
 * start at grid.sup_first and grow geometrically so that the last face is at 1 + alpha. */
gel_status gel_grid1d_build(const gel_grid_opts *opts, double alpha, gel_grid1d *g, gel_error *err);
void gel_grid1d_free(gel_grid1d *g);

/* Ratio q > 0 with first * (1 + q + ... + q^(n-1)) = length. */
double gel_geometric_ratio(double first, int n, double length);

#endif
