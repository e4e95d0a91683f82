/* The periodic 2D film (model.md): gel 0 < z < 1 under the supernatant, periodic in x with
 * period Lambda. Fourier in x (nx/2 modes, products de-aliased with the 3/2 rule), the 1D
 * column's finite volumes in z for every mode, the full linear Biot problem for the gel
 * (u_x, u_z, p), reactions in physical space.
 *
 * Like gel1d, the caller owns the run loop: advance to an output time, read, repeat. */
#ifndef GEL2D_H
#define GEL2D_H

#include <signal.h>
#include <stddef.h>

#include "driver.h"
#include "explicit_limits.h"
#include "gel_fields.h"
#include "gel_config.h"
#include "gel_error.h"
#include "gel_outputs.h"
#include "gel_probe.h"
#include "gel_stats.h"
#include "grid1d.h"

typedef struct gel2d gel2d;

/* With the default chemistry; _chem as gel1d_create_chem (gel1d.h). */
gel_status gel2d_create(const gel_config *cfg, gel2d **out, gel_error *err);
gel_status gel2d_create_chem(const gel_config *cfg, const gel_chemistry *ch, gel2d **out,
                             gel_error *err);
void gel2d_free(gel2d **s);

gel_status gel2d_advance(gel2d *s, double t_out, gel_error *err);
/* As gel1d_set_stop_flag (gel1d.h). */
void gel2d_set_stop_flag(gel2d *s, const volatile sig_atomic_t *flag);
double gel2d_time(const gel2d *s);
/* h, bound_cu, p_avg and c_interface in the centre band x/Lambda = 0.5 +- 1e-4; the totals
 * over the whole film per unit length (comparable with the 1D column's). */
void gel2d_outputs_get(const gel2d *s, gel_outputs *out);
const gel_stats *gel2d_stats(const gel2d *s);
/* As gel1d_set_step_hook (gel1d.h). */
void gel2d_set_step_hook(gel2d *s, gel_step_hook hook, void *ctx);
/* The centre band's h, dh/dt, bound_cu, p_avg and vertical interface flux q_z, and the
 * height's modes, at t within the last accepted step, from its dense output. q_z follows
 * from the discrete mass balance (gel2d_flow.c), not from differencing du_z/dt. */
void gel2d_probe(gel2d *s, double t, gel_probe *p);
const gel_config *gel2d_config(const gel2d *s);
/* Its run (driver.h), for the geometry table (geometry.h). */
gel_driver *gel2d_driver(gel2d *s);
const gel_grid1d *gel2d_grid(const gel2d *s);
gel_status gel2d_reconfigure(gel2d *s, const gel_config *cfg, gel_error *err);

/* Where the wall time goes (seconds since creation), for the benchmark. */
typedef struct {
    double transforms;  /* the advection's FFTs and the gathering/scattering around them */
    double linear;      /* per-mode factorizations, preconditioner solves and the linear
                         * part of the Newton products */
    double reactions;   /* the reaction terms and their Jacobian products, cell by cell in
                         * physical space, with their FFTs */
    double columns;     /* the preconditioner's species columns: factors, solves with their
                         * FFTs, the remainder for the per-mode solves */
} gel2d_timing;
const gel2d_timing *gel2d_timing_get(const gel2d *s);

/* Diagnostics for tests of the per-mode operators: unknowns of one part of a mode, the
 * index of a variable (cell i; for GEL2D_UX/UZ the node i + 1; -1 for GEL2D_UX in the
 * reduced film, which has no U), the wavenumber of mode m,
 * and the linear operator L_m of M y' = L y + reactions applied to one part. The species
 * are the default chemistry's (found by name in another one); the order is the default
 * cell layout's. */
typedef enum { GEL2D_C, GEL2D_A, GEL2D_B, GEL2D_BETA, GEL2D_P, GEL2D_UX, GEL2D_UZ } gel2d_var;
int gel2d_block_size(const gel2d *s);
int gel2d_block_index(const gel2d *s, gel2d_var v, int i);
double gel2d_wavenumber(const gel2d *s, int m);
void gel2d_apply_linear(const gel2d *s, int m, const double *x, double *Lx);

/* Checks of the Newton solves' ingredients at the current output state, for tests; each
 * returns the largest difference relative to the scale of what it compares, or a negative
 * value if memory ran out.
 * jacobian_check: the product J v GMRES uses (linear part, reactions in physical space,
 * advection) against centred differences of the right-hand side along a fixed v whose
 * entries are a percent of the state's; scaled per kind of unknown (species k, p', U, u_z).
 * prec_reaction_check: the preconditioner's x-averaged reaction block against centred
 * differences of the chemistry's reaction function at the mean fields, every cell and
 * every (rate, species) pair, declared or not; scaled by the largest derivative. */
double gel2d_jacobian_check(gel2d *s);
double gel2d_prec_reaction_check(const gel2d *s);

/* Checkpoints, as for gel1d (gel1d.h). */
size_t gel2d_snapshot_size(const gel2d *s);
void gel2d_snapshot_save(gel2d *s, double *buf);
void gel2d_snapshot_load(gel2d *s, const double *buf);

/* All fields on the nx physical points at the current output time (gel_fields.h). */
gel_status gel2d_fields(const gel2d *s, gel_fields *f, gel_error *err);

/* The explicit stability limits (explicit_limits.h): diffusion with the fastest mode's
 * lateral term, the reactions' at the x-mean fields of the output state. */
void gel2d_explicit_limits(const gel2d *s, gel_explicit_limits *lim);

/* Gel height 1 + u_z(x, 1) at nx points, for tests and the panel. */
void gel2d_height_profile(const gel2d *s, double *h);

#endif
