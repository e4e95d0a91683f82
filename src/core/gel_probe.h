/* What the derived quantities (derived.h) read of a run at one time inside the integrator's
 * last step, evaluated from its dense output: the centre-band scalars (the 1D column: the
 * column's) and, for the 2D film, the height profile as Fourier coefficients. */
#ifndef GEL_PROBE_H
#define GEL_PROBE_H

typedef struct {
    double t;
    double h, dhdt;     /* gel height 1 + u_z(1) and its rate (Hermite derivative) */
    double bound_cu;    /* integral of b over the gel */
    double p_avg;       /* integral of the pore pressure p over the gel */
    double qz;          /* vertical lab-frame flux at z = 1 (2D: centre band; 1D: 0) */
    /* 2D: h(x) = 1 + sum_m w_m (re_m cos(k_m x) - im_m sin(k_m x)), k_m = 2 pi m / Lambda,
     * w_0 = 1, w_m = 2; nm = 0 for the column. Valid until the next probe. */
    int nm;
    double Lambda;
    const double *h_re, *h_im;
} gel_probe;

/* Evaluates the probe at t (within the last accepted step). */
typedef void (*gel_probe_fn)(void *ctx, double t, gel_probe *p);

/* Called by a solver after every accepted step with its interval [t_old, t], where the
 * solver's probe reads it. It must not change the solver. */
typedef void (*gel_step_hook)(void *ctx, double t_old, double t);

#endif
