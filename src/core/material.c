#include "material.h"

#include <math.h>

static gel_status biot_stress(const gel_material *mat, const gel_elastic *el, double e,
                              double *s, double *ds, gel_error *err)
{
    (void)mat, (void)el, (void)err; /* 2m + l = 1 in pbar: the uniaxial modulus is 1 */
    *s = e;
    *ds = 1.0;
    return GEL_OK;
}

static gel_status biot_permeability(const gel_material *mat, const gel_elastic *el, double e,
                                    double *k, double *dk, gel_error *err)
{
    (void)mat, (void)el, (void)e, (void)err;
    *k = 1.0;
    *dk = 0.0;
    return GEL_OK;
}

static const gel_material linear_biot = {
    .name = "linear_biot", .linear = 1, .stress = biot_stress,
    .permeability = biot_permeability,
};

const gel_material *gel_material_linear_biot(void) { return &linear_biot; }

void gel_elastic_moduli(double poisson, double *m, double *l)
{
    double ratio = poisson / (1.0 - 2.0 * poisson); /* l / (2m) */
    *m = 0.5 / (1.0 + ratio);
    *l = 1.0 - 2.0 * *m;
}

void gel_elastic_from(const gel_config *cfg, gel_elastic *el)
{
    gel_elastic_moduli(cfg->model.poisson, &el->m, &el->l);
}

/* A stretch lambda = 1 + e <= 0 inverts the network: outside every law's domain, so the
 * step is retried smaller (ode.h). */
static gel_status stretch_of(double e, double *lam, gel_error *err)
{
    *lam = 1.0 + e;
    if (*lam > 0)
        return GEL_OK;
    return gel_fail(err, GEL_RETRY, NAN, "stretch lambda = %.3g <= 0 (the network inverts)", *lam);
}

/* sigma_e = [m (lambda^2 - 1) + l ln lambda] / lambda, in e and log1p(e) so that it keeps
 * its digits at small strain. */
static gel_status neo_hookean_stress(const gel_material *mat, const gel_elastic *el, double e,
                                     double *s, double *ds, gel_error *err)
{
    (void)mat;
    double lam;
    gel_status st = stretch_of(e, &lam, err);
    if (st != GEL_OK)
        return st;
    double ln = log1p(e), inv = 1.0 / lam;
    *s = (el->m * e * (2.0 + e) + el->l * ln) * inv;
    *ds = el->m * (1.0 + inv * inv) + el->l * (1.0 - ln) * inv * inv;
    return GEL_OK;
}

/* The network's permeability stays the model's; the column's finite kinematics add the 1/lambda
 * of the current configuration's gradient (gel1d_finite.c). */
static gel_status neo_hookean_permeability(const gel_material *mat, const gel_elastic *el,
                                           double e, double *k, double *dk, gel_error *err)
{
    (void)mat, (void)el;
    double lam;
    *k = 1.0, *dk = 0.0;
    return stretch_of(e, &lam, err);
}

static const gel_material neo_hookean = {
    .name = "neo_hookean", .linear = 0, .stress = neo_hookean_stress,
    .permeability = neo_hookean_permeability,
};

const gel_material *gel_material_neo_hookean(void) { return &neo_hookean; }
