#include "column.h"

#include <math.h>
#include <stdlib.h>

gel_status gel_column_alloc(gel_column *c, const gel_grid1d *g, int n_mobile, gel_error *err)
{
    *c = (gel_column){ .n_mobile = n_mobile };
    int ok = (c->W = malloc(sizeof(double) * (size_t)g->n_gel)) != NULL;
    for (int k = 0; k < n_mobile && ok; k++)
        ok = (c->T[k] = malloc(sizeof(double) * (size_t)g->n)) != NULL;
    if (!ok) {
        gel_column_free(c);
        return gel_fail(err, GEL_ENOMEM, NAN, "column: out of memory");
    }
    return GEL_OK;
}

static double xi_of(const gel_grid1d *g, const gel_chem_coefs *co, int cell, int k)
{
    return cell < g->n_gel ? co->xi_gel[k] : co->xi_sup[k];
}

void gel_column_build(gel_column *c, const gel_grid1d *g, const gel_chem_coefs *co)
{
    const double *w = g->width;
    int ng = g->n_gel;
    for (int k = 0; k < c->n_mobile; k++) {
        for (int j = 0; j + 1 < g->n; j++) {
            double dl = 0.5 * w[j], dr = 0.5 * w[j + 1];
            c->T[k][j] = 1.0 / (dl / xi_of(g, co, j, k) + dr / xi_of(g, co, j + 1, k));
        }
        double gl = xi_of(g, co, ng - 1, k) / (0.5 * w[ng - 1]);
        double gr = xi_of(g, co, ng, k) / (0.5 * w[ng]);
        c->wL[k] = gl / (gl + gr);
        c->wR[k] = gr / (gl + gr);
    }
    for (int node = 1; node < ng; node++)
        c->W[node - 1] = 0.5 * (w[node - 1] + w[node]);
    c->W[ng - 1] = 0.5 * w[ng - 1];
}

void gel_column_free(gel_column *c)
{
    for (int k = 0; k < c->n_mobile; k++)
        free(c->T[k]);
    free(c->W);
    *c = (gel_column){ 0 };
}

static double log_cosh(double x)
{
    double ax = fabs(x);
    return ax + log1p(exp(-2.0 * ax)) - 0.69314718055994530942; /* ln 2 */
}

double gel_front_average(const gel_config *cfg, double phi_i, double z0, double zl, double zr)
{
    double alpha = cfg->front.zeta_length > 0 ? cfg->front.zeta_length : cfg->model.alpha;
    double G = cfg->front.Gamma;
    double xl = G * (1.0 + (zl - 1.0) / alpha - z0), xr = G * (1.0 + (zr - 1.0) / alpha - z0);
    double mean_tanh = fabs(xr - xl) < 1e-8 ? tanh(0.5 * (xl + xr))
                                             : (log_cosh(xr) - log_cosh(xl)) / (xr - xl);
    return 0.5 * phi_i * (1.0 + mean_tanh);
}
