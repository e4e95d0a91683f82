/* Coefficients of the finite-volume operators on one column (grid1d.h), shared by the 1D
 * solver and by every Fourier mode of the 2D solver. */
#ifndef COLUMN_H
#define COLUMN_H

#include "gel_error.h"
#include "grid1d.h"
#include "species.h"

typedef struct {
    int n_mobile;
    /* Per mobile species k: the harmonic transmissibilities T[k] of the n - 1 inner faces,
     * 1/(dL/xiL + dR/xiR), exact for piecewise-linear profiles, so value and flux are
     * continuous at z = 1 across the diffusivity jump; and its value at z = 1,
     * v(1) = wL[k] v[n_gel - 1] + wR[k] v[n_gel], by the same flux-continuous interpolation. */
    double *T[GEL_SPECIES_MAX];
    double wL[GEL_SPECIES_MAX], wR[GEL_SPECIES_MAX];
    double *W;         /* dual-cell widths of the gel nodes 1..n_gel (index node - 1): from
                          cell centre to cell centre, half a cell at the top */
} gel_column;

gel_status gel_column_alloc(gel_column *c, const gel_grid1d *g, int n_mobile, gel_error *err);
/* Fills the coefficients for the mobile species' diffusivities (again after they change). */
void gel_column_build(gel_column *c, const gel_grid1d *g, const gel_chem_coefs *co);
void gel_column_free(gel_column *c);

/* Average over the cell [zl, zr] of the initial acid (phi_i/2)(1 + tanh(Gamma (zeta - z0))),
 * zeta = 1 + (z - 1)/alpha: exact, so the discrete total is the profile's. */
double gel_front_average(const gel_config *cfg, double phi_i, double z0, double zl, double zr);

#endif
