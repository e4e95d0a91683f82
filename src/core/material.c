#include "material.h"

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
