#include "column.h"

#include <math.h>
#include <stdlib.h>

gel_status gel_column_alloc(gel_column *c, const gel_grid1d *g, gel_error *err)
{
    c->Tc = malloc(sizeof(double) * (size_t)g->n);
    c->Ta = malloc(sizeof(double) * (size_t)g->n);
    c->W = malloc(sizeof(double) * (size_t)g->n_gel);
    if (!c->Tc || !c->Ta || !c->W) {
        gel_column_free(c);
        return gel_fail(err, GEL_ENOMEM, NAN, "column: out of memory");
    }
    return GEL_OK;
}

static double xi_of(const gel_grid1d *g, const gel_model *m, int cell, int acid)
{
    if (cell < g->n_gel)
        return acid ? m->xi_a : m->xi_c;
    return acid ? m->xi_a_sup : m->xi_c_sup;
}

void gel_column_build(gel_column *c, const gel_grid1d *g, const gel_model *m)
{
    const double *w = g->width;
    int ng = g->n_gel;
    for (int j = 0; j + 1 < g->n; j++) {
        double dl = 0.5 * w[j], dr = 0.5 * w[j + 1];
        c->Tc[j] = 1.0 / (dl / xi_of(g, m, j, 0) + dr / xi_of(g, m, j + 1, 0));
        c->Ta[j] = 1.0 / (dl / xi_of(g, m, j, 1) + dr / xi_of(g, m, j + 1, 1));
    }
    for (int node = 1; node < ng; node++)
        c->W[node - 1] = 0.5 * (w[node - 1] + w[node]);
    c->W[ng - 1] = 0.5 * w[ng - 1];
    double gl = xi_of(g, m, ng - 1, 0) / (0.5 * w[ng - 1]);
    double gr = xi_of(g, m, ng, 0) / (0.5 * w[ng]);
    c->wL = gl / (gl + gr);
    c->wR = gr / (gl + gr);
}

void gel_column_free(gel_column *c)
{
    free(c->Tc);
    free(c->Ta);
    free(c->W);
    c->Tc = c->Ta = c->W = NULL;
}

static double log_cosh(double x)
{
    double ax = fabs(x);
    return ax + log1p(exp(-2.0 * ax)) - 0.69314718055994530942; /* ln 2 */
}

double gel_front_average(const gel_config *cfg, double phi_i, double z0, double zl, double zr)
{
    double alpha = cfg->model.alpha, G = cfg->front.Gamma;
    double xl = G * (1.0 + (zl - 1.0) / alpha - z0), xr = G * (1.0 + (zr - 1.0) / alpha - z0);
    double mean_tanh = fabs(xr - xl) < 1e-8 ? tanh(0.5 * (xl + xr))
                                             : (log_cosh(xr) - log_cosh(xl)) / (xr - xl);
    return 0.5 * phi_i * (1.0 + mean_tanh);
}
