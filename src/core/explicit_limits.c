#include "explicit_limits.h"

#include <math.h>

double gel_diffusion_limit(const gel_column *col, const gel_grid1d *g, const gel_chem_coefs *co,
                           double k_max)
{
    double worst = 0;
    for (int k = 0; k < col->n_mobile; k++)
        for (int j = 0; j < g->n; j++) {
            double T = (j > 0 ? col->T[k][j - 1] : 0) + (j + 1 < g->n ? col->T[k][j] : 0);
            double xi = j < g->n_gel ? co->xi_gel[k] : co->xi_sup[k];
            worst = fmax(worst, T / g->width[j] + 0.5 * xi * k_max * k_max);
        }
    return worst > 0 ? 1.0 / worst : INFINITY;
}

/* The smaller of the row and column Gershgorin bounds on the spectral radius. */
double gel_reaction_time(const gel_chemistry *ch, const gel_model *m, const double *v)
{
    int n = ch->n;
    double R[GEL_SPECIES_MAX], dR[GEL_SPECIES_MAX * GEL_SPECIES_MAX] = { 0 };
    ch->react(ch, m, v, R, dR);
    double rows = 0, cols = 0;
    for (int i = 0; i < n; i++) {
        double r = 0, c = 0;
        for (int j = 0; j < n; j++) {
            r += fabs(dR[i * n + j]);
            c += fabs(dR[j * n + i]);
        }
        rows = fmax(rows, r);
        cols = fmax(cols, c);
    }
    double rho = fmin(rows, cols);
    return rho > 0 ? 1.0 / rho : INFINITY;
}
