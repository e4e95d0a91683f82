/* The solver module's settings: the integrator (a row of ode_methods.h, by name) and its
 * tolerances and steps. Rows of the parameter table (gel_config.h). */
#ifndef SETTINGS_SOLVER_H
#define SETTINGS_SOLVER_H

#include "gel_config.h"
#include "ode.h"

#define GEL_SETTINGS_SOLVER                                                                   \
    GEL_PARAM("solver.rtol", "-", "relative local error tolerance", DOUBLE, solver.rtol, 0, 0.1, 1, LIVE, 0, NULL) \
    GEL_PARAM("solver.atol", "volume fraction, H", "absolute local error tolerance", DOUBLE, solver.atol, 0, 1, 1, LIVE, 0, NULL) \
    GEL_PARAM("solver.dt_init", "tau", "first step (0: automatic)", DOUBLE, solver.dt_init, 0, 1e3, 0, LIVE, 0, NULL) \
    GEL_PARAM("solver.dt_max", "tau", "largest step (0: unlimited)", DOUBLE, solver.dt_max, 0, 1e6, 0, LIVE, 0, NULL) \
    GEL_PARAM("solver.dt_min", "tau", "step floor: a smaller step is a failure", DOUBLE, solver.dt_min, 0, 1, 1, LIVE, 0, NULL) \
    GEL_PARAM("solver.fixed_dt", "tau", "constant step without error control (0: adaptive)", DOUBLE, solver.fixed_dt, 0, 1e3, 0, LIVE, 0, NULL) \
    GEL_PARAM("solver.method", "-", "time integrator; all but the adaptive esdirk32 need fixed_dt > 0", INT, solver.method, 0, ODE_METHOD_COUNT - 1, 0, RESTART, 0, ode_method_names) \
    GEL_PARAM("solver.flow_every_step", "-", "2D: 1 flow computed after every step, 0 only when advection needs it", INT, solver.flow_every_step, 0, 1, 0, LIVE, 0, NULL) \
    GEL_PARAM("solver.mirror", "-", "2D: 1 solves the cosine half of each mode (the film is mirror-symmetric about its centre), 0 both halves (twice the work, the same film to rounding)", INT, solver.mirror, 0, 1, 0, RESTART, 0, NULL)

#endif
