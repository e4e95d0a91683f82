/* Status codes and error reports of the solver core.
 * Core functions return a gel_status (0 on success, negative on error) and, on error,
 * fill a caller-provided gel_error with the code, the simulated time and a message.
 * The core never prints and never exits. */
#ifndef GEL_ERROR_H
#define GEL_ERROR_H

typedef enum {
    /* Only the model's callbacks (ode_problem) return it, as SUNDIALS' > 0: the state is
     * outside the model's domain (a stretch <= 0, say), a smaller step may avoid it. */
    GEL_RETRY = 1,
    GEL_OK = 0,
    GEL_EINVAL = -1,   /* a parameter or argument is out of range */
    GEL_ENOMEM = -2,   /* allocation failed */
    GEL_ESOLVE = -3,   /* the sparse direct solver failed (singular matrix) */
    GEL_ENEWTON = -4,  /* Newton's method did not converge even with a fresh Jacobian */
    GEL_ESTEP = -5,    /* the step size collapsed below its floor */
    GEL_ENAN = -6,     /* a non-finite value appeared in the state (blow-up) */
    /* The model's checks of a step (ode_problem.check) or an output (gel_sim_check) found the
     * state invalid: */
    GEL_ENEGATIVE = -7,    /* a volume fraction below zero beyond round-off */
    GEL_EHEIGHT = -8,      /* the gel height is not positive */
    GEL_EOSCILLATION = -9, /* the height oscillates from step to step with growing amplitude */
    GEL_EINTR = -10,       /* the driver's stop flag was set: stopped between two steps, with
                              the output time moved to where the integrator stands */
    GEL_EDOMAIN = -11      /* a state outside the model's domain that no smaller step avoids */
} gel_status;

typedef struct {
    gel_status code;
    double t;        /* simulated time at which the error occurred (NaN if none) */
    char msg[1024];  /* room for several paths, e.g. every place a file was looked for */
} gel_error;

/* Fill *err (if non-NULL) and return code. printf-style message. */
gel_status gel_fail(gel_error *err, gel_status code, double t, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

const char *gel_status_name(gel_status code);

#endif
