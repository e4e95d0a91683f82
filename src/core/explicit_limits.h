/* The step sizes beyond which explicit treatments become unstable (model.md "Scales that
 * decide the numerics"), predicted from the discrete operators: what the stability map
 * compares the measured limits with. */
#ifndef EXPLICIT_LIMITS_H
#define EXPLICIT_LIMITS_H

#include "column.h"
#include "gel_config.h"
#include "species.h"

typedef struct {
    /* Forward Euler's limit on the diffusion of the mobile species: dt <= 2/|lambda_max|,
     * with |lambda_max| bounded by Gershgorin, 2 (T_l + T_r)/w in each cell plus
     * xi k_max^2 across the film; dz^2/(2 xi_a) on a uniform gel grid. */
    double diffusion;
    /* The reactions' fastest time scale 1/rho(dR/dv), rho bounded by Gershgorin, at the
     * state given (r phi* in the contracted gel for the default chemistry: 1/(r phi*)).
     * Explicit Euler on the reactions alone is stable up to about twice this. */
    double reaction;
} gel_explicit_limits;

/* A volume fraction below -GEL_NEGATIVE_TOL phi* after an accepted step is an instability
 * (the models' ode_problem.check), not the undershoot an accurate step may leave: at most
 * 1.4e-5 phi* measured in 1D (Crank-Nicolson, BDF2 at dt = 0.03); an unstable mode passes it
 * within a few steps. The 2D film's Fourier series undershoots by up to 9 % of a jump (Gibbs;
 * measured -1e-2 phi* at coarse nx, -5.5e-4 phi* at the default nx), and bound species jump
 * by at most phi*: there the bound is GEL_NEGATIVE_TOL_FOURIER. */
#define GEL_NEGATIVE_TOL 1e-2
#define GEL_NEGATIVE_TOL_FOURIER 0.1

/* Diffusion limit of one column with lateral wavenumber k_max (0 in 1D). */
double gel_diffusion_limit(const gel_column *col, const gel_grid1d *g, const gel_chem_coefs *co,
                           double k_max);
/* Reaction time scale at the species values v (ch->n of them). */
double gel_reaction_time(const gel_chemistry *ch, const gel_model *m, const double *v);

#endif
