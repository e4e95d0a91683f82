/* The integrators, each described once (included by ode.h; the step functions are in
 * ode_internal.h). ode.c expands the rows into the integrator's descriptors, ode_methods.c
 * into the names and properties that code without a solver needs. One row per method:
 *
 *   X(ID, name, adaptive, needs, work, advance, attempt, tableau, history)
 *
 *   name      its solver.method value in presets and messages
 *   adaptive  1: error-controlled steps; 0: fixed steps only (solver.fixed_dt > 0)
 *   needs     what it asks of the problem beyond rhs and lin (ODE_NEEDS_*)
 *   work      the work vectors it uses beyond the state, the last step's end points and the
 *             new point's state and derivative (ODE_WORK_*), allocated at creation
 *   advance   one accepted step not past t_stop
 *   attempt   fixed-step methods: one step of size dt leaving Y and its derivative (else NULL)
 *   tableau   Runge-Kutta methods: their Butcher table (ode_tableaus.c; else NULL)
 *   history   state vectors a snapshot holds beyond the last step's end points: what a
 *             multistep method of higher order would add (none yet)
 *
 * The codes are the row order: presets that say solver.method = 2 must keep meaning bdf2,
 * so new methods go at the end. */
#ifndef ODE_METHODS_H
#define ODE_METHODS_H

enum {
    ODE_NEEDS_SPLIT = 1,          /* rhs_part and lin_transport */
    ODE_NEEDS_REACT_STEP = 2,     /* react_advance */
    ODE_NEEDS_IDENTITY_MASS = 4,  /* no mass matrix (explicit methods) */
};

enum {
    ODE_WORK_NEWTON = 1,  /* z, delta, resid, mz: an implicit solve */
    ODE_WORK_STAGE = 2,   /* k[1]: one more stage (SDIRK2 starts, Strang's transport) */
    ODE_WORK_STAGE2 = 4,  /* k[2] */
    ODE_WORK_STAGES = ODE_WORK_STAGE | ODE_WORK_STAGE2,
    ODE_WORK_ERROR = 8,   /* err: the embedded error estimate */
};

#define ODE_METHODS(X)                                                                        \
    X(ODE_ESDIRK32, "esdirk32", 1, 0, ODE_WORK_NEWTON | ODE_WORK_STAGES | ODE_WORK_ERROR,     \
      ode_esdirk_step, NULL, &ode_tableau_ark324l2sa, 0)                                      \
    X(ODE_BDF1, "bdf1", 0, 0, ODE_WORK_NEWTON, ode_fixed_step, ode_bdf1_step, NULL, 0)         \
    X(ODE_BDF2, "bdf2", 0, 0, ODE_WORK_NEWTON | ODE_WORK_STAGE, ode_fixed_step, ode_bdf2_step, \
      NULL, 0)                                                                                \
    X(ODE_CN, "cn", 0, 0, ODE_WORK_NEWTON | ODE_WORK_STAGE, ode_fixed_step, ode_cn_step, NULL, \
      0)                                                                                      \
    X(ODE_IMEX, "imex", 0, ODE_NEEDS_SPLIT, ODE_WORK_NEWTON | ODE_WORK_STAGES, ode_fixed_step, \
      ode_imex_step, NULL, 0)                                                                 \
    X(ODE_STRANG, "strang", 0, ODE_NEEDS_SPLIT | ODE_NEEDS_REACT_STEP,                        \
      ODE_WORK_NEWTON | ODE_WORK_STAGES, ode_fixed_step, ode_strang_step, NULL, 0)            \
    X(ODE_EULER, "euler", 0, ODE_NEEDS_IDENTITY_MASS, 0, ode_fixed_step, ode_euler_step, NULL, \
      0)

#endif
