/* A snapshot of the fields at one output time, the same for the 1D column and the 2D film
 * (the column is a film one point wide), for the renderer, VTK output and the control panel.
 * Plain data; the solvers fill it (gel_sim_fields), readers never step.
 *
 * x: nx points x_i = i * Lambda / nx on the periodic [0, Lambda); nx = 1 for the column.
 * z: the column grid (grid1d.h): gel cells 0..n_gel-1, then supernatant cells up to the lid.
 * Arrays are row-major in z: value (iz, ix) at [iz * nx + ix].
 *   ux, uz   gel displacement at the gel's faces z = face[0..n_gel]   ((n_gel + 1) * nx)
 *   vx, vz   lab-frame fluid velocity at cell centres, all cells: q in the gel, V above (n * nx);
 *            zero in 1D, where the column has no lateral flow to show
 *   vx_top, vz_top  the same at the interface z = 1, where V = q (nx); zero in 1D
 *   p        gel pore pressure at gel cell centres                                     (n_gel * nx)
 *   sp[i]    species i of chem (species.h) at cell centres: a mobile species in all cells
 *            (n * nx), a bound one in the gel cells (n_gel * nx) */
#ifndef GEL_FIELDS_H
#define GEL_FIELDS_H

#include <stddef.h>

#include "gel_error.h"
#include "grid1d.h"
#include "species.h"

typedef struct {
    int nx;
    double Lambda;
    gel_grid1d z;      /* a copy owned by the snapshot */
    double t;
    const gel_chemistry *chem;   /* names, units and domains of sp[] (not owned) */
    int finite;        /* 1: the finite-strain column, whose supernatant's cells stretch
                          uniformly between the gel top h and the lid (finite_strain.md) */
    double *ux, *uz, *vx, *vz, *vx_top, *vz_top, *p;
    double *sp[GEL_SPECIES_MAX];
} gel_fields;

/* Allocates the arrays (zeroed) for nx points, a copy of the z-grid and one array per species
 * of chem. */
gel_status gel_fields_alloc(gel_fields *f, int nx, double Lambda, const gel_grid1d *z,
                            const gel_chemistry *chem, gel_error *err);
void gel_fields_free(gel_fields *f);

/* The current height of cell centre iz at point ix: the gel's displaced by u_z (interpolated
 * from its faces), the supernatant's at rest, or stretched between h and the lid. */
double gel_fields_current_z(const gel_fields *f, int iz, int ix);

/* Rows of species i's array: n cells for a mobile species, n_gel for a bound one. */
int gel_fields_species_rows(const gel_fields *f, int i);

#endif
