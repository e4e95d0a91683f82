/* The gel network's constitutive laws behind one interface: the effective (elastic) stress
 * sigma_e and the permeability k as functions of the uniaxial strain e = du/dZ (stretch
 * lambda = 1 + e; the strain is passed, not the stretch, so that the linear law returns its
 * argument to the bit), each with its derivative. Stresses are in pbar = 2 mu + lambda_Lame
 * (so the linear law is sigma_e = e), the permeability relative to the model's (k = 1). The
 * reference state is stress-free: sigma_e(0) = 0.
 *
 * A material that says it is linear has sigma_e = e (any linear law is, in units of its own
 * uniaxial modulus; gel1d checks it) and a constant k: the solver reads k once per parameter
 * set and caches the mechanics' Jacobian entries (gel1d's jac_fixed, the film's L_k, M_k).
 * Any other is called per cell at every right-hand side and has its mechanics entries
 * evaluated again at every Jacobian.
 *
 * Two laws are shipped: linear Biot and the compressible neo-Hookean network of the
 * finite-strain column (docs/finite_strain.md), sigma_e(lambda) = [m (lambda^2 - 1) +
 * l ln lambda] / lambda with m, l from gel_elastic, k = 1, and GEL_RETRY for lambda <= 0,
 * which makes the integrator retry the step smaller (ode.h). The laws hold only the
 * constitution; the finite column's kinematics (the 1/lambda of the current gradient,
 * amounts per reference volume, the moving cells) are the column's (gel1d_finite.c). A material is data: a test or a
 * new law fills one struct (with its own constants in data) and hands it to
 * gel1d_create_material. */
#ifndef MATERIAL_H
#define MATERIAL_H

#include "gel_config.h"
#include "gel_error.h"

/* The elastic constants every law is stated in, from the configuration. */
typedef struct {
    double m, l; /* mu / pbar and lambda_Lame / pbar from model.poisson, 2m + l = 1 */
} gel_elastic;

typedef struct gel_material gel_material;
/* A law's value and derivative at strain e into *v, *dv; GEL_RETRY (reason in err, via
 * gel_fail) for a strain outside the law's domain. err may be NULL. */
typedef gel_status (*gel_material_fn)(const gel_material *mat, const gel_elastic *el, double e,
                                      double *v, double *dv, gel_error *err);

struct gel_material {
    const char *name;
    int linear;                   /* 1: sigma_e = e and k constant (see above) */
    gel_material_fn stress;       /* sigma_e(e), d sigma_e / de */
    gel_material_fn permeability; /* k(e), dk / de */
    const void *data;             /* the law's own constants, or NULL */
};

/* Linear poroelasticity (Biot) of model.md: sigma_e = e, k = 1, for every strain. */
const gel_material *gel_material_linear_biot(void);
/* The compressible neo-Hookean network in uniaxial strain (finite_strain.md), k = 1. */
const gel_material *gel_material_neo_hookean(void);

/* m and l from the Poisson ratio, with 2m + l = 1 (the film's moduli too). */
void gel_elastic_moduli(double poisson, double *m, double *l);
void gel_elastic_from(const gel_config *cfg, gel_elastic *el);

#endif
