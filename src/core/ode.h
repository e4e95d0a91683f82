/* Time integration of M dy/dt = f(y) for stiff systems, where the mass matrix M is the
 * identity (ODEs) or singular (index-1 DAEs such as quasi-static poroelasticity, whose
 * momentum balance has no time derivative). One opaque integrator, several methods
 * (solver.method):
 *
 * - ESDIRK3(2)4L[2]SA (Kennedy & Carpenter, the implicit part of ARK3(2)4L[2]SA), the
 *   default: third order, L-stable, stiffly accurate, with an embedded second-order error
 *   estimate and one diagonal coefficient, so every stage solves with the same matrix
 *   M - gamma dt J. Adaptive or fixed steps. Stages are solved by a simplified Newton
 *   iteration whose matrix is rebuilt only when gamma dt moved by more than 30 %, when Newton
 *   slowed down, or when J is old: that is what keeps the cost low on this problem. A
 *   one-step method restarts cleanly at events and parameter changes with no history.
 * - BDF1, BDF2 (variable-coefficient, started by one SDIRK2 step), Crank-Nicolson: fixed
 *   steps, full Newton with a fresh Jacobian at every iterate (as the authors' FEniCS
 *   code does). CN is A-stable, not L-stable: stiff modes flip sign each step, undamped.
 *   With a singular M it is the trapezoidal rule on the differential rows and holds the
 *   constraint at each step's end (ode_multistep.c).
 * - IMEX (SBDF2: reactions extrapolated explicitly, transport by BDF2) and Strang splitting
 *   (reactions for dt/2 point-wise, transport by L-stable SDIRK2, reactions for dt/2): fixed
 *   steps, and the problem split into transport and reactions (the optional callbacks).
 * - Forward Euler (M = I only): for stability maps; a blow-up is reported, not hidden.
 * Dense output is cubic Hermite on each step's end points for every method. Each method is
 * one row of ode_methods.h (its name, whether it adapts, what it needs, its work vectors,
 * step functions, Butcher table and snapshot history); ESDIRK's table is data in
 * ode_tableaus.c. */
#ifndef ODE_H
#define ODE_H

#include <stddef.h>

#include "gel_config.h"
#include "gel_error.h"
#include "gel_stats.h"
#include "ode_methods.h"

#define ODE_METHOD_ID(id, ...) id,
typedef enum { ODE_METHODS(ODE_METHOD_ID) ODE_METHOD_COUNT } ode_method;
#undef ODE_METHOD_ID

/* "esdirk32", "bdf1", ... (NULL for a code out of range). */
const char *ode_method_name(int method);
/* The code of the method called name, or -1. */
int ode_method_find(const char *name);
/* 1 if the method controls its step size (the others need solver.fixed_dt > 0). */
int ode_method_adaptive(int method);
/* 1 if the method needs the problem split into transport and reactions (ode_problem's
 * rhs_part, lin_transport and, for some, react_advance). */
int ode_method_needs_split(int method);
/* Every method's name and code, for solver.method ({NULL} ends the list). */
extern const gel_param_name ode_method_names[ODE_METHOD_COUNT + 1];

/* The matrix M - gdt J, J = df/dy (or the transport part's), as the integrator needs it. */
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

/* The two parts of f for the split methods: f = f_transport + f_reaction. */
typedef enum { ODE_PART_TRANSPORT, ODE_PART_REACTION } ode_part;

/* The model's callbacks (rhs, mass, rhs_part, check) return a status, as SUNDIALS' do: GEL_OK;
 * GEL_RETRY (> 0) when the state lies outside the model's domain (a stretch <= 0, say) but a
 * smaller step may avoid it: the step is rejected and retried at a quarter of its size
 * (counted in stats.newton_fails, as CVODE counts it); a fixed step, a step shrunk below
 * solver.dt_min, or a state the integrator already holds stops the run with the reason;
 * < 0: the run stops with that status. A failing callback puts its reason in err (gel_fail);
 * the integrator reports it with the time. */
typedef struct {
    int n;
    void *ctx;
    gel_status (*rhs)(void *ctx, const double *y, double *f, gel_error *err);
    /* Mx for the mass matrix; NULL: M = I. */
    gel_status (*mass)(void *ctx, const double *x, double *Mx, gel_error *err);
    /* Per component: 1 if it enters the error and convergence norms, 0 for algebraic
     * components whose local error the method does not estimate; NULL: all enter. */
    const unsigned char *norm_mask;
    /* Norms are the largest over this many equal blocks of components (0 or 1: one). */
    int norm_blocks;
    ode_linsys lin;
    /* Optional: the local error e measured on what the user reads (linear functionals of
     * the state such as the height), scaled so that 1 is the tolerance atol + rtol |F(y)|;
     * y1, y2 are the step's end states. An adaptive step's error is the larger of this and
     * the state's WRMS norm, which dilutes the error of a single output row over all the
     * unknowns. NULL: the state's norm alone. */
    double (*output_error)(void *ctx, const double *e, const double *y1, const double *y2,
                           double rtol, double atol);
    /* Optional, for solver.method = imex and strang. One part of f; the reaction part must
     * only touch differential rows (rows where M is the identity). */
    gel_status (*rhs_part)(void *ctx, ode_part part, const double *y, double *f,
                           gel_error *err);
    /* M - gdt J_transport (imex, strang). */
    ode_linsys lin_transport;
    /* Strang only: advances y by dt under the reactions alone (point-wise, e.g. with
     * react_point_advance), leaving the other components unchanged. Its GEL_RETRY stops the
     * fixed step as the other callbacks' do. */
    gel_status (*react_advance)(void *ctx, double *y, double dt, gel_error *err);
    /* Optional: called with the state after every accepted step. The model reports a state
     * it cannot continue from (non-finite, negative volume fractions, no gel left: a method
     * beyond its stability limit) as a failure naming t and the cause; ode_step returns it
     * (the step stays taken). GEL_RETRY takes the step back (its dense output too) and
     * retries it smaller, calling check again on the new one. */
    gel_status (*check)(void *ctx, double t, const double *y, gel_error *err);
    /* Optional tuning of the adaptive method's Newton (0: the defaults 0.1 and 2): the
     * iteration stops when its estimated error is this fraction of the tolerance, and a
     * stage needing more than slow_iters iterations asks for a fresh Jacobian. */
    double newton_kappa;
    int slow_iters;
    /* Optional: how many threads the integrator's own passes over the state may use now
     * (NULL: one). The film's state is large enough for its vector passes to be a serial
     * share of a threaded run; the column's is not. */
    int (*threads)(void *ctx);
} ode_problem;

typedef struct {
    double rtol, atol, dt_init, dt_max, dt_min;
    double fixed_dt; /* > 0: every step has this size and no error control */
    int method;      /* ode_method */
} ode_opts;

/* The integrator's options from a configuration's solver keys. */
ode_opts ode_opts_from(const gel_solver_opts *o);

/* A Butcher table of an ESDIRK method with an embedded error estimate (ode_tableaus.c).
 * ESDIRK_STAGES is the most stages a table may have. */
enum { ESDIRK_STAGES = 4 };
typedef struct {
    const char *name;             /* as the literature (and ARKODE) names it */
    int stages, order, embedded_order;
    double gamma;                 /* the diagonal */
    double A[ESDIRK_STAGES][ESDIRK_STAGES];
    double b[ESDIRK_STAGES], bhat[ESDIRK_STAGES], c[ESDIRK_STAGES];
} esdirk_table;
extern const esdirk_table ode_tableau_ark324l2sa;
/* The default method's table (for the order-condition test and point-wise reactions). */
const esdirk_table *esdirk_table_get(void);

typedef struct ode_integrator ode_integrator;

/* Fails with GEL_EINVAL if the method needs what the problem or options lack (split
 * callbacks, M = I, a fixed step). stats is the caller's and must outlive the integrator. */
gel_status ode_create(const ode_problem *p, const ode_opts *o, gel_stats *stats,
                      ode_integrator **out, gel_error *err);
void ode_free(ode_integrator **pit);

/* Sets the state and restarts at time t: step size, Jacobian and stage history are reset. */
void ode_restart(ode_integrator *it, const double *y, double t);
/* Changes tolerances and limits (not the method, fixed at creation); the next step continues
 * from the current state. */
void ode_set_opts(ode_integrator *it, const ode_opts *o);
/* Steps that land exactly on t[0..n) in order (then on t_stop), with no error control and
 * Newton iterated far below the tolerance: a step sequence recorded from an adaptive run
 * replayed at nearby parameters, so that the outputs are smooth in them (difference
 * Jacobians for fits). ESDIRK only; t must outlive its use; NULL: the configured steps. */
void ode_set_step_times(ode_integrator *it, const double *t, size_t n);
/* One accepted step that does not pass t_stop (it lands on t_stop exactly if it would);
 * then the problem's check, whose failure it returns. */
gel_status ode_step(ode_integrator *it, double t_stop, gel_error *err);

/* ---- what the integrator holds */

double ode_get_time(const ode_integrator *it);
/* The state at ode_get_time and its time derivative (n values each, valid until the next
 * step or restart). */
const double *ode_get_state(const ode_integrator *it);
const double *ode_get_derivative(const ode_integrator *it);
/* The last step's end points: states and time derivatives at t_old and t (after a restart
 * both ends are the restart point). */
typedef struct {
    double t_old, t;
    const double *y_old, *f_old, *y, *f;
} ode_step_points;
ode_step_points ode_get_last_step(const ode_integrator *it);
const gel_stats *ode_get_stats(const ode_integrator *it);
ode_method ode_get_method(const ode_integrator *it);

/* ---- dense output on the last step [t_old, t] */

/* State at t_out, whole or one component. */
void ode_interpolate(const ode_integrator *it, double t_out, double *y_out);
double ode_interpolate_component(const ode_integrator *it, double t_out, int i);
/* dy/dt at t_out from the same cubic (just after a restart: the stored derivative). */
void ode_interpolate_derivative(const ode_integrator *it, double t_out, double *dy);
/* Weights w with y(t_out) = w0 y_old + w1 f_old + w2 y + w3 f (f: derivatives), so that
 * linear functionals of the state can be interpolated without forming it. */
void ode_hermite_weights(const ode_integrator *it, double t_out, double w[4]);
/* The same for dy/dt at t_out (ode_interpolate_derivative's weights). */
void ode_hermite_derivative_weights(const ode_integrator *it, double t_out, double w[4]);

/* ---- snapshots of the integrator's whole state (for checkpoints): the last step's end
 * points and derivatives, the step size, the Newton memory and the method's older history
 * (its row's history in ode_methods.h), as a flat array of doubles whose layout depends on
 * the method (checkpoints name it).
 * Saving also drops the Jacobian, which a resumed run must rebuild, so that a run that saved
 * a snapshot continues exactly as one resumed from it. */
size_t ode_snapshot_size(const ode_integrator *it);
void ode_snapshot_save(ode_integrator *it, double *buf);
void ode_snapshot_load(ode_integrator *it, const double *buf);

#endif
