/* The reactions at one point (one cell or one collocation point) over a time interval:
 * dv/dt = R(v) for the chemistry's n species, stiff (r phi* ~ 450), advanced by the same
 * ESDIRK3(2) as the whole system, with its own adaptive sub-steps and a full Newton on the
 * dense n x n block. For Strang splitting (ode_problem.react_advance): a model calls it per
 * point; its error, set by the tolerances, should sit well below the splitting error. */
#ifndef REACT_POINT_H
#define REACT_POINT_H

#include "gel_config.h"
#include "gel_error.h"
#include "species.h"

typedef struct {
    double rtol, atol;  /* local error per sub-step, per species */
    int max_substeps;   /* more is a failure (GEL_ESTEP) */
} react_point_opts;

/* Advances v (ch->n values) by dt >= 0 in place. On failure v is unchanged. */
gel_status react_point_advance(const gel_chemistry *ch, const gel_model *m, double *v, double dt,
                               const react_point_opts *o, gel_error *err);

#endif
