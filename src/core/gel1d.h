/* The uniaxial (1D) gel-supernatant column, model.md "1D" (paper Eqs. 13-14, S1-S5).
 *
 * The caller owns the run loop: gel1d_advance() integrates to a requested output time and
 * returns; between calls the caller may read outputs and profiles, or change the state.
 * Internally the integrator takes adaptive steps that may end past the output time; outputs
 * are interpolated (dense output), so output intervals do not limit the step size. */
#ifndef GEL1D_H
#define GEL1D_H

#include <signal.h>
#include <stddef.h>

#include "driver.h"
#include "explicit_limits.h"
#include "gel_config.h"
#include "gel_error.h"
#include "gel_outputs.h"
#include "gel_probe.h"
#include "gel_stats.h"
#include "grid1d.h"
#include "material.h"
#include "species.h"

typedef struct gel1d gel1d;

typedef enum {
    GEL_FIELD_U,     /* displacement at the gel nodes z_1..z_N (u(0) = 0 not stored) */
    GEL_FIELD_C,     /* free copper, every cell of the column */
    GEL_FIELD_A,     /* free acid, every cell of the column */
    GEL_FIELD_B,     /* bound copper, gel cells */
    GEL_FIELD_BETA,  /* bound acid, gel cells */
    GEL_FIELD_P      /* pore pressure, gel cells */
} gel_field;

/* Builds the grid and the initial state of cfg (model.md "Initial conditions") at t = 0,
 * with the default chemistry (species.h). */
gel_status gel1d_create(const gel_config *cfg, gel1d **out, gel_error *err);
/* The same with another chemistry, which must keep the default's species c, a (mobile), b
 * and beta (bound) under those names: the initial state, the event and the outputs are
 * stated in terms of them. Other species start at 0 (gel1d_species_set changes that).
 * ch must outlive the solver. docs/adding_a_species.md has an example. */
gel_status gel1d_create_chem(const gel_config *cfg, const gel_chemistry *ch, gel1d **out,
                             gel_error *err);
/* The same with another material (material.h; the others take linear Biot, or the
 * neo-Hookean law for model.mechanics = finite), which must outlive the solver: a law that is
 * not linear has its mechanics Jacobian evaluated again at every Jacobian; with
 * model.mechanics = linear its p_avg output is NaN (S is no longer linear in the state, which
 * the dense outputs assume), with finite it is the current gel's (finite_strain.md). */
gel_status gel1d_create_material(const gel_config *cfg, const gel_chemistry *ch,
                                 const gel_material *mat, gel1d **out, gel_error *err);
void gel1d_free(gel1d **s);

/* A flag the driver sets (a signal handler, say) to stop a long advance between two steps:
 * gel1d_advance then returns GEL_EINTR with the output time moved to the integrator's time,
 * a consistent state to save or continue from. NULL: never stop early. */
void gel1d_set_stop_flag(gel1d *s, const volatile sig_atomic_t *flag);

/* Integrates to t_out >= the current output time, applying events on the way.
 * On failure the last good output state stays readable and err says when and why. */
gel_status gel1d_advance(gel1d *s, double t_out, gel_error *err);

double gel1d_time(const gel1d *s);

/* Called after every accepted step with its interval [t_old, t] (an accumulator reads the
 * step through gel1d_probe there); NULL: none. It must not change the solver. */
void gel1d_set_step_hook(gel1d *s, gel_step_hook hook, void *ctx);
/* h, dh/dt, bound_cu and p_avg at t within the last accepted step, from its dense output
 * (the CSV's values at an output time); qz = 0: the column has no flow. */
void gel1d_probe(gel1d *s, double t, gel_probe *p);
void gel1d_outputs_get(const gel1d *s, gel_outputs *out);
const gel_stats *gel1d_stats(const gel1d *s);
const gel_config *gel1d_config(const gel1d *s);
/* Its run (driver.h), for the geometry table (geometry.h). */
gel_driver *gel1d_driver(gel1d *s);
const gel_grid1d *gel1d_grid(const gel1d *s);

/* Number of values of a field, and a copy of them at the current output time. */
size_t gel1d_field_size(const gel1d *s, gel_field f);
void gel1d_field_get(const gel1d *s, gel_field f, double *values);
/* Replaces a field (not P) at the current output time and restarts the integrator there. */
gel_status gel1d_field_set(gel1d *s, gel_field f, const double *values, gel_error *err);

/* Any species k of the chemistry (0 <= k < n): every cell of the column if it is mobile,
 * the gel cells if bound. Setting restarts the integrator at the current output time. */
const gel_chemistry *gel1d_chemistry(const gel1d *s);
size_t gel1d_species_size(const gel1d *s, int k);
void gel1d_species_get(const gel1d *s, int k, double *values);
gel_status gel1d_species_set(gel1d *s, int k, const double *values, gel_error *err);

/* Changes parameters that may apply mid-run (GEL_APPLY_LIVE in the table): the integrator
 * restarts at the current output time with a fresh Jacobian. Restart-class changes are refused. */
gel_status gel1d_reconfigure(gel1d *s, const gel_config *cfg, gel_error *err);

/* Checkpoints: the whole state at the current output time as doubles. Saving makes the
 * solver drop its Jacobian, so a run continues exactly as one restored from the snapshot. */
size_t gel1d_snapshot_size(const gel1d *s);
void gel1d_snapshot_save(gel1d *s, double *buf);
void gel1d_snapshot_load(gel1d *s, const double *buf);

/* Compares the analytic Jacobian with centred differences of the right-hand side at the
 * current output state, column by column (entries outside the pattern count too).
 * Returns the largest difference relative to the largest Jacobian entry of its row, or a
 * negative value if memory ran out. A diagnostic for tests. */
double gel1d_jacobian_check(const gel1d *s);

/* The analytic Jacobian df/dy in compressed-column form (for outside integrators such as
 * CVODE with KLU): its pattern is fixed at creation; the values are those at y. The linear
 * column's only: for the finite column nnz is -1 and values fail. */
int gel1d_jacobian_nnz(const gel1d *s);
void gel1d_jacobian_pattern(const gel1d *s, int *colptr, int *rowind);
/* vals[nnz] at y; returns 0, or -1 if memory ran out. */
int gel1d_jacobian_values(const gel1d *s, const double *y, double *vals);

/* The semi-discrete system itself, for tests of other integrators (e.g. where explicit ones
 * fail): the size of the state vector, a copy of it at the output time, and f(y). */
size_t gel1d_state_size(const gel1d *s);
void gel1d_state_get(const gel1d *s, double *y);
void gel1d_rhs(const gel1d *s, const double *y, double *f);
/* The explicit stability limits (explicit_limits.h) on this grid, the reactions' at the
 * current output state (the contracted gel at t = 0). */
void gel1d_explicit_limits(const gel1d *s, gel_explicit_limits *lim);

#endif
