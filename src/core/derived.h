/* The numbers the paper reports, computed in-process from the integrator's dense output
 * (docs/validation.md "Paper against gelview", docs/model.md "Derived quantities" state each
 * definition): fed every accepted step, it samples the step on a fixed fine time grid
 * (DERIVED_DT) plus the step's end, integrates the hysteresis work exactly on each step
 * (Gauss-Legendre on the cubic interpolant), and locates peaks and crossings between
 * samples. Pure computation, no I/O: src/io/summary.c writes the result. */
#ifndef DERIVED_H
#define DERIVED_H

#include "gel_config.h"
#include "gel_error.h"
#include "gel_probe.h"

#define DERIVED_DT 1e-3           /* tau: the sampling grid */
enum { DERIVED_SEGMENTS = 2, DERIVED_FITS = 2, DERIVED_RELEASE = 3, DERIVED_SIGNS = 16 };

/* The SI's sample figures (Sec. S6, Table S1) that turn the unitless work into energy and
 * power: H pbar L^2 joules per unit of Delta w, a 3.2 mg dry gel, a 4 tau cycle. */
#define SI_H_M 1e-5
#define SI_PBAR_PA 1e5
#define SI_L_M 2.5e-2
#define SI_TAU_S 2.5
#define SI_DRY_MASS_KG 3.2e-6
#define SI_CYCLE_TAU 4.0

typedef struct {
    double t_start, h_start;      /* where the segment starts (t = 0, or an acid event) */
    double h_peak, t_peak;        /* its largest h */
    double swelling;              /* h_peak - h_start, H */
} derived_segment;

typedef struct {
    double t_from, t_to;          /* the window */
    double tau;                   /* -1 / least-squares slope of ln(h - h(0)) over it */
    double tau_local_min, tau_local_max; /* -(h - h0)/(dh/dt) in the window: equal if straight */
    long samples;
} derived_fit;

typedef struct {
    double t_end;
    int dimension;
    double h0, h_end;
    double h_peak, t_peak;        /* over the run */
    int n_segments;               /* 1, or 2 with an acid event */
    derived_segment seg[DERIVED_SEGMENTS];
    double b0, b_at_peak;         /* bound copper (integral over the gel) */
    double release_fraction[DERIVED_RELEASE]; /* 0.5, 0.9, 0.99 released */
    double t_release[DERIVED_RELEASE];        /* first time that fraction is released */
    derived_fit fit[DERIVED_FITS];            /* tau_r1, tau_r2 */
    double dw;                    /* Delta w = -integral of p_avg dh over the run (SI S6) */
    double dw_without_offset;     /* the same with p' = p + K phi_p^2/2 in place of p */
    double dw_coarse;             /* trapezoids on samples DERIVED_COARSE_DT apart from t = 0 */
    double dw_coarse_min, dw_coarse_max; /* the same over DERIVED_PHASES starting times */
    double dW_uJ;                 /* Delta w H pbar L^2, microjoules */
    double power_mW_per_kg;       /* Delta W / (dry mass x 4 tau) */
    double strain_peak;           /* (h_peak - h0) / h0 */
    double strain_rate_mean;      /* strain_peak / t_peak, 1/s */
    double strain_rate_max;       /* max (dh/dt) / h0, 1/s */
    /* 2D film (NaN or 0 in 1D) */
    double t_leave_centre;        /* h_xx at x = Lambda/2 first turns from < 0 to >= 0 */
    int n_flow_signs;             /* sign changes of q_z(Lambda/2, 1), |q_z| > 1e-9 U0 */
    double t_flow_sign[DERIVED_SIGNS];
    int flow_first_sign;          /* +1 up, -1 down: the sign before the first change */
    double qz_max_abs, qz_up_max; /* largest |q_z|, largest upward q_z */
    double t_flow_reversal;       /* q_z turns from up to down after its upward maximum */
    double front_window[2];       /* tau: where the front speeds are fitted */
    double front_speed_left, front_speed_right; /* d x_max / dt of the two maxima, H/tau */
    double front_x_right_at[3];   /* x/Lambda of the right maximum at t = 0.5, 0.7, 1.0 */
    double range_max, t_range_max; /* max over t of (max_x h - min_x h) */
} derived_result;

#define DERIVED_COARSE_DT 0.12
#define DERIVED_PHASES 4          /* coarse loops starting at 0, 0.03, 0.06, 0.09 */
#define DERIVED_FRONT_TIMES { 0.5, 0.7, 1.0 }

typedef struct gel_derived gel_derived;

/* For the scene of cfg (its dimension, event time, K phi_p^2/2 and run.t_end, beyond which
 * steps are not read). */
gel_status gel_derived_create(const gel_config *cfg, gel_derived **out, gel_error *err);
void gel_derived_free(gel_derived **d);

/* One accepted step [t0, t1] (t0 = t1: the initial state); eval reads it anywhere in it.
 * Steps must come in order. Fails only on out of memory (2D profile buffers). */
gel_status gel_derived_step(gel_derived *d, double t0, double t1, gel_probe_fn eval, void *ctx,
                            gel_error *err);

/* The quantities over everything fed so far. */
void gel_derived_result(const gel_derived *d, derived_result *r);

#endif
