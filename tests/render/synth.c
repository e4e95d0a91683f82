#include "synth.h"

#include <math.h>

/* The bump's lateral profile: a Gaussian 0.02 Lambda wide (as the paper's acid front). */
static double bump(double x, double Lambda)
{
    double s = (x / Lambda - 0.5) / 0.02;
    return exp(-0.5 * s * s);
}

static double dbump(double x, double Lambda)
{
    double s = (x / Lambda - 0.5) / 0.02;
    return -s / (0.02 * Lambda) * bump(x, Lambda);
}

/* Stream function psi = S(t) g(x) w(z) with w = (z-1)^2 exp(-(z-1)/D) above the gel:
 * vx = dpsi/dz, vz = -dpsi/dx is divergence-free and vanishes at the interface. */
static void vortex(double x, double z, double t, double Lambda, double *vx, double *vz)
{
    const double D = 8.0, S = 0.02 * exp(-t);
    if (z <= 1) {
        *vx = *vz = 0;
        return;
    }
    double e = z - 1, w = e * e * exp(-e / D), dw = (2 * e - e * e / D) * exp(-e / D);
    *vx = S * bump(x, Lambda) * dw;
    *vz = -S * dbump(x, Lambda) * w * 20;  /* lateral exaggeration: visible over 50 H */
}

static void gel_column(const gel_config *cfg, gel_fields *f, int ix, double t)
{
    const gel_model *m = &cfg->model;
    double x = ix * f->Lambda / f->nx, g = bump(x, f->Lambda);
    double amp = 0.08 * (t / 0.3) * exp(1 - t / 0.3) * g;
    for (int j = 0; j <= f->z.n_gel; j++) {
        double z = f->z.face[j];
        f->uz[j * f->nx + ix] = -m->gamma * m->phi_star / 2 * z + amp * z;
        f->ux[j * f->nx + ix] = 0.0;
    }
    double front = 1.05 - t * (1 + g);  /* the copper-release front moves down */
    for (int j = 0; j < f->z.n_gel; j++) {
        double z = f->z.center[j];
        size_t k = (size_t)j * (size_t)f->nx + (size_t)ix;
        f->sp[GEL_SP_B][k] = m->phi_star / 2 / (1 + exp((z - front) / 0.05));
        f->sp[GEL_SP_BETA][k] = m->phi_star - 2 * f->sp[GEL_SP_B][k];
        f->p[k] = -m->K * m->phi_p * m->phi_p / 2 - 0.3 * amp;
    }
}

gel_status synth_fields(const gel_config *cfg, int nx, double t, gel_fields *f, gel_error *err)
{
    gel_grid1d g;
    gel_status st = gel_grid1d_build(&cfg->grid, cfg->model.alpha, &g, err);
    if (st)
        return st;
    st = gel_fields_alloc(f, nx, cfg->model.Lambda, &g, gel_chemistry_default(), err);
    gel_grid1d_free(&g);
    if (st)
        return st;
    f->t = t;
    for (int ix = 0; ix < nx; ix++) {
        gel_column(cfg, f, ix, t);
        double x = ix * f->Lambda / nx;
        for (int j = 0; j < f->z.n; j++) {
            size_t k = (size_t)j * (size_t)nx + (size_t)ix;
            double z = f->z.center[j], zeta = 1 + (z - 1) / cfg->model.alpha;
            vortex(x, z, t, f->Lambda, &f->vx[k], &f->vz[k]);
            f->sp[GEL_SP_A][k] = cfg->front.phi_i / 2 * (1 + tanh(cfg->front.Gamma * (zeta - 1.02 + 0.01 * t)));
            f->sp[GEL_SP_C][k] = cfg->model.phi_star / 4 * exp(-fabs(z - 1) / (0.3 + t)) * (t > 0);
        }
    }
    return GEL_OK;
}
