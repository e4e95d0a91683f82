/* A snapshot of the 2D fields at one output time, on the physical grid, for the renderer,
 * VTK output and the control panel. Plain data; the 2D solver fills it, readers never step.
 *
 * x: nx points x_i = i * Lambda / nx on the periodic [0, Lambda).
 * z: the column grid (grid1d.h): gel cells 0..n_gel-1, then supernatant cells up to the lid.
 * Arrays are row-major in z: value (iz, ix) at [iz * nx + ix].
 *   ux, uz   gel displacement at the gel's faces z = face[0..n_gel]   ((n_gel + 1) * nx)
 *   vx, vz   lab-frame fluid velocity at cell centres, all cells: q in the gel, V above (n * nx)
 *   c, a     free copper and acid at cell centres, all cells                          (n * nx)
 *   b, beta  bound copper and bound acid at gel cell centres                           (n_gel * nx)
 *   p        gel pore pressure at gel cell centres                                     (n_gel * nx) */
#ifndef FIELDS2D_H
#define FIELDS2D_H

#include "gel_error.h"
#include "grid1d.h"

typedef struct {
    int nx;
    double Lambda;
    gel_grid1d z;      /* a copy owned by the snapshot */
    double t;
    double *ux, *uz, *vx, *vz, *c, *a, *b, *beta, *p;
} gel_fields2d;

/* Allocates the arrays (zeroed) for nx points and a copy of the z-grid. */
gel_status gel_fields2d_alloc(gel_fields2d *f, int nx, double Lambda, const gel_grid1d *z,
                              gel_error *err);
void gel_fields2d_free(gel_fields2d *f);

#endif
