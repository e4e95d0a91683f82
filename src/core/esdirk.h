/* Adaptive implicit Runge-Kutta integration of M dy/dt = f(y) for stiff systems, where the
 * mass matrix M is the identity (ODEs) or singular (index-1 DAEs such as quasi-static
 * poroelasticity, whose momentum balance has no time derivative).
 *
 * Method: ESDIRK3(2)4L[2]SA (Kennedy & Carpenter, the implicit part of ARK3(2)4L[2]SA):
 * third order, L-stable, stiffly accurate, with an embedded second-order error estimate and
 * one diagonal coefficient, so every stage solves with the same matrix M - gamma dt J.
 * Each stage is solved by a simplified Newton iteration through a linear-system object
 * (ode_linsys): a KLU factorization of an analytic sparse Jacobian (linsys_klu.h), or a
 * preconditioned Krylov solver. The integrator decides when the matrix is rebuilt: when
 * gamma dt moved by more than 30 %, when Newton slowed down, or when J is old; refactoring
 * only then is what keeps the cost low on this problem.
 * Dense output is cubic Hermite on each step, third order like the method.
 *
 * Why not BDF: a one-step method restarts cleanly at events and parameter changes with no
 * history to rebuild, and this one reaches the accuracy we need in ~100-200 steps. */
#ifndef ESDIRK_H
#define ESDIRK_H

#include "gel_stats.h"
#include <stddef.h>

#include "gel_config.h"
#include "gel_error.h"

/* The stage matrix M - gdt J, J = df/dy, as the integrator needs it. */
typedef struct {
    void *ctx;
    /* Prepares solves with M - gdt J; re-evaluates J at y first when new_jac is set. */
    gel_status (*setup)(void *ctx, const double *y, int new_jac, double gdt, gel_stats *st,
                        gel_error *err);
    /* Solves (M - gdt J) x = b in place, b on entry, x on return. Y is the current Newton
     * iterate (for matrix-free products); gdt may differ from setup's by up to 30 %. */
    gel_status (*solve)(void *ctx, const double *Y, double gdt, double *b, gel_stats *st,
                        gel_error *err);
} ode_linsys;

typedef struct {
    int n;
    void *ctx;
    void (*rhs)(void *ctx, const double *y, double *f);
    /* Mx for the mass matrix; NULL: M = I. */
    void (*mass)(void *ctx, const double *x, double *Mx);
    /* Per component: 1 if it enters the error and convergence norms, 0 for algebraic
     * components whose local error the method does not estimate; NULL: all enter. */
    const unsigned char *norm_mask;
    /* Norms are the largest over this many equal blocks of components (0 or 1: one). */
    int norm_blocks;
    ode_linsys lin;
} ode_problem;

typedef struct {
    double rtol, atol, dt_init, dt_max, dt_min;
    double fixed_dt; /* > 0: every step has this size and no error control */
} ode_opts;

/* The integrator's options from a configuration's solver keys. */
ode_opts ode_opts_from(const gel_solver_opts *o);

/* Butcher table, exposed for the order-condition test. */
enum { ESDIRK_STAGES = 4 };
typedef struct {
    double gamma;
    double A[ESDIRK_STAGES][ESDIRK_STAGES];
    double b[ESDIRK_STAGES], bhat[ESDIRK_STAGES], c[ESDIRK_STAGES];
} esdirk_table;
const esdirk_table *esdirk_table_get(void);

typedef struct {
    ode_problem prob;
    ode_opts opts;
    gel_stats *stats;
    double t, dt;         /* current time and the next step to try */
    double *y;            /* state at t */
    double *k[ESDIRK_STAGES];
    double *z, *Y, *delta, *resid, *err, *mz;
    double t_old, *y_old, *f_old; /* start of the last step, for dense output */
    int fsal;             /* k[0] holds f(y) */
    int have_jac, jac_age;
    double gdt_factored;  /* gamma dt of the current factorization, 0: none */
    double eta;           /* Newton convergence rate memory */
    int max_iters;        /* most Newton iterations of a stage in the last attempt */
} ode_integrator;

gel_status ode_init(ode_integrator *it, const ode_problem *p, const ode_opts *o, gel_stats *stats,
                    gel_error *err);
void ode_free(ode_integrator *it);

/* Sets the state and restarts at time t: step size, Jacobian and stage history are reset. */
void ode_restart(ode_integrator *it, const double *y, double t);
/* Changes tolerances and limits; the next step continues from the current state. */
void ode_set_opts(ode_integrator *it, const ode_opts *o);
/* One accepted step that does not pass t_stop (it lands on t_stop exactly if it would). */
gel_status ode_step(ode_integrator *it, double t_stop, gel_error *err);
/* State at t_out in [t_old, t] from the last step, whole or one component. */
void ode_interpolate(const ode_integrator *it, double t_out, double *y_out);
double ode_interpolate_component(const ode_integrator *it, double t_out, int i);
/* Snapshots of the integrator's whole state (for checkpoints): the last step's end points
 * and derivatives, the step size and the Newton memory, as a flat array of doubles. Saving
 * also drops the Jacobian, which a resumed run must rebuild, so that a run that saved a
 * snapshot continues exactly as one resumed from it. */
size_t ode_snapshot_size(const ode_integrator *it);
void ode_snapshot_save(ode_integrator *it, double *buf);
void ode_snapshot_load(ode_integrator *it, const double *buf);

/* dy/dt at t_out from the same cubic (just after a restart: the stored derivative). */
void ode_interpolate_derivative(const ode_integrator *it, double t_out, double *dy);
/* Weights w with y(t_out) = w0 y_old + w1 f_old + w2 y + w3 f (f: derivatives), so that
 * linear functionals of the state can be interpolated without forming it. */
void ode_hermite_weights(const ode_integrator *it, double t_out, double w[4]);

#endif
