/* The integrator's state and the pieces its methods share (ode.c), for ode_esdirk.c,
 * ode_multistep.c and ode_split.c only. */
#ifndef ODE_INTERNAL_H
#define ODE_INTERNAL_H

#include "ode.h"

/* One row of ode_methods.h. */
typedef struct {
    const char *name;
    int adaptive;
    unsigned needs, work;
    gel_status (*advance)(ode_integrator *it, double t_stop, gel_error *err);
    gel_status (*attempt)(ode_integrator *it, double dt, gel_error *err);
    const esdirk_table *tableau;
    int history;
} ode_method_desc;

enum { ODE_HISTORY_MAX = 2 };

struct ode_integrator {
    ode_problem prob;
    ode_opts opts;
    const ode_method_desc *method;
    gel_stats *stats;
    double t, dt;         /* current time and the next step to try */
    double guess_floor;   /* a failed linear solve is retried with a smaller step while the
                             step is above this: the automatic first step after a restart
                             with a given dt_init (a guess), until a step is accepted;
                             INFINITY otherwise (a failed solve ends the run) */
    double *y;            /* state at t */
    /* k[0]: dy/dt at t; the others: stage derivatives (ESDIRK) or scratch; a method's step
     * leaves the new state in Y and its derivative in k[ESDIRK_STAGES - 1] */
    double *k[ESDIRK_STAGES];
    double *z, *Y, *delta, *resid, *err, *mz;
    double t_old, *y_old, *f_old; /* start of the last step, for dense output */
    double *hist[ODE_HISTORY_MAX]; /* the method's older history (its row's history) */
    double *block_norm;   /* ode_wrms's per block */
    int fsal;             /* k[0] holds dy/dt at y */
    int have_jac, jac_age;
    double gdt_factored;  /* gamma dt of the current factorization, 0: none */
    double eta;           /* Newton convergence rate memory */
    int max_iters;        /* most Newton iterations of a stage in the last attempt */
    gel_error cb_err;     /* the reason of the model's last failing callback */
    const double *frozen; /* ode_set_step_times: the step ends to land on, or NULL */
    size_t n_frozen, frozen_next;
};

/* Threads for a pass over the state: the problem's choice, one without it. */
static inline int ode_threads(const ode_integrator *it)
{
    return it->prob.threads ? it->prob.threads(it->prob.ctx) : 1;
}

/* for (int i = 0; i < n; i++) body, over nt threads when nt > 1 (static chunks: each
 * component is computed as the serial loop computes it, so the results do not depend on
 * the threads); serial otherwise, without entering OpenMP (the column's passes are a few
 * hundred components, shorter than a parallel region's start). */
#define ODE_FOR(nt, i, n, ...)                                                               \
    do {                                                                                     \
        int ode_for_nt_ = (nt), ode_for_n_ = (n);                                            \
        if (ode_for_nt_ > 1) {                                                               \
            _Pragma("omp parallel for schedule(static) num_threads(ode_for_nt_)")            \
            for (int i = 0; i < ode_for_n_; i++) { __VA_ARGS__; }                            \
        } else {                                                                             \
            for (int i = 0; i < ode_for_n_; i++) { __VA_ARGS__; }                            \
        }                                                                                    \
    } while (0)

/* Which system a Newton iteration solves: M (Y - z) - gdt f_part(Y) - ex = 0. */
enum { ODE_PART_ALL = -1 };
typedef struct {
    int part;               /* ODE_PART_ALL or an ode_part */
    const ode_linsys *lin;  /* M - gdt J of that part */
    const double *ex;       /* explicit term, NULL: none */
    int max_iters;
    int full;               /* 1: J re-evaluated at every iterate (after the first) */
    double kappa;           /* stop at this fraction of the tolerance (0: NEWTON_KAPPA) */
} ode_newton_sys;

/* f_part(y) (ODE_PART_ALL: f), the callback's status; its reason goes to it->cb_err. */
gel_status ode_eval(ode_integrator *it, int part, const double *y, double *f);
/* A callback's failure st where no smaller step can help, reported with the time: a fatal
 * one as it is, GEL_RETRY as retry_code (GEL_ESTEP inside a fixed step, GEL_EDOMAIN at a
 * state the integrator holds). */
gel_status ode_callback_error(const ode_integrator *it, gel_status st, gel_status retry_code,
                              gel_error *err);
double ode_wrms(const ode_integrator *it, const double *v, const double *y1, const double *y2);
/* The local error estimate's norm: the WRMS norm and the problem's output error, the larger. */
double ode_error_norm(const ode_integrator *it, const double *e, const double *y1, const double *y2);
/* Newton from it->Y with it->z; returns 1 on convergence (*st says why not when it is an
 * error of the linear solver, already in err, or GEL_RETRY from the model, in it->cb_err). */
int ode_newton(ode_integrator *it, const ode_newton_sys *ns, double gdt, gel_error *err,
               gel_status *st);
/* Makes sure k[0] holds f(y) (after a restart whose evaluation failed, say). */
gel_status ode_start_derivative(ode_integrator *it, gel_error *err);
/* Takes it->Y, it->k[ESDIRK_STAGES - 1] as the state and derivative at t + dt. */
void ode_accept(ode_integrator *it, double dt);
double ode_clamp_step(const ode_integrator *it, double dt);

/* Solves M (Y - z) - gdt f_part(Y) - ex = 0 by full Newton (a fresh J at every iterate, as
 * FEniCS's Newton solver does) from the predictor Y = z + gdt k[0], the first J at y_setup
 * (NULL: the factorization of the last call); the derivative (Y - z) / gdt goes to k[3]. */
enum { NEWTON_MAXIT_FIXED = 10 };
gel_status ode_implicit_solve(ode_integrator *it, const ode_newton_sys *ns, const double *y_setup,
                              double gdt, gel_error *err);
/* Alexander's two-stage SDIRK2 (L-stable, stiffly accurate, no explicit stage, so safe with
 * a singular M) for M y' = f_part(y) over dt from y0; leaves Y and its derivative k[3]. */
gel_status ode_sdirk2(ode_integrator *it, int part, const ode_linsys *lin, const double *y0,
                      double dt, gel_error *err);
/* z and gdt of variable-step BDF2, M (Y - z) = gdt f(Y); 0 when there is no usable previous
 * step (after a restart, or a step ratio beyond zero-stability) and BDF1 must start. */
int ode_bdf2_coefficients(const ode_integrator *it, double dt, double *gdt);

/* The methods' advance functions: one adaptive or fixed ESDIRK step (ode_esdirk.c), one step
 * of solver.fixed_dt (clipped to t_stop) by the method's attempt (ode.c). */
gel_status ode_esdirk_step(ode_integrator *it, double t_stop, gel_error *err);
gel_status ode_fixed_step(ode_integrator *it, double t_stop, gel_error *err);
/* The fixed-step methods' attempts: one step of size dt, leaving Y and k[ESDIRK_STAGES - 1]
 * (ode_multistep.c, ode_split.c). */
gel_status ode_bdf1_step(ode_integrator *it, double dt, gel_error *err);
gel_status ode_bdf2_step(ode_integrator *it, double dt, gel_error *err);
gel_status ode_cn_step(ode_integrator *it, double dt, gel_error *err);
gel_status ode_euler_step(ode_integrator *it, double dt, gel_error *err);
gel_status ode_imex_step(ode_integrator *it, double dt, gel_error *err);
gel_status ode_strang_step(ode_integrator *it, double dt, gel_error *err);

#endif
