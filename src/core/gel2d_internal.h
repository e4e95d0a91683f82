/* The 2D film's internals, shared by its files: gel2d.c (state, reactions, the Newton
 * solves, time stepping, outputs), gel2d_ops.c (the per-mode linear operators and mass
 * matrix), gel2d_flow.c (the lab-frame flow, advection and the physical fields),
 * gel2d_prec.c (the preconditioner's species columns) and gel2d_split.c. Not for use outside
 * src/core/gel2d*.c. */
#ifndef GEL2D_INTERNAL_H
#define GEL2D_INTERNAL_H

#include <complex.h>
#include <fftw3.h>

#include "column.h"
#include "explicit_limits.h"
#include "gel_clock.h"
#include "ode.h"
#include "gel2d.h"
#include "driver.h"
#include "gmres.h"
#include "sparse.h"
#include "thread_tuner.h"

/* The mechanics unknowns of a gel cell, after its species: offsets from ch->n (the reduced
 * film has no U: p', u_z). */
enum { MECH_P, MECH_UX, MECH_UZ, N_MECH };
_Static_assert(GEL2D_P == (int)GEL_SP_DEFAULT_COUNT && GEL2D_UX == GEL2D_P + MECH_UX &&
                   GEL2D_UZ == GEL2D_P + MECH_UZ,
               "gel2d_var lists the default cell layout: species, then p', U, u_z");
_Static_assert(GEL2D_C == (int)GEL_SP_C && GEL2D_A == (int)GEL_SP_A && GEL2D_B == (int)GEL_SP_B &&
                   GEL2D_BETA == (int)GEL_SP_BETA,
               "gel2d_var's species are the default chemistry's, in its order");
enum { GMRES_RESTART = 30 };
static const double BAND_HALF_WIDTH = 1e-4; /* of the centre band, in Lambda */


struct gel2d {
    gel_config cfg;
    gel_driver drv;      /* the run: integrator, output time and state, event (driver.h) */
    const gel_chemistry *ch;
    gel_chem_coefs co;   /* the chemistry's parameters on cfg */
    int role[GEL_SP_DEFAULT_COUNT]; /* where c, a, b, beta are in ch */
    gel_grid1d grid;
    gel_column col;
    int ng, nb;          /* gel cells (copied from the grid), unknowns per mode part */
    int nf, vp, vux, vuz; /* unknowns per gel cell; offsets of p', U (-1: none), u_z in it */
    /* reactions: the species with a rate (n_rate, their indices), and the entries of dR
     * the chemistry declares (n_dr, as (row, col) species pairs; row as a rate index) */
    int n_rate, rate_sp[GEL_SPECIES_MAX];
    int n_dr, dr_row[GEL_SPECIES_MAX * GEL_SPECIES_MAX], dr_col[GEL_SPECIES_MAX * GEL_SPECIES_MAX];
    /* rate q is line_sign[q] times physical rate line line_of[q] (n_line lines: the rates
     * that negate another (gel_species.rate_negates) share its line, sign -1) */
    int n_line, line_of[GEL_SPECIES_MAX];
    double line_sign[GEL_SPECIES_MAX];
    int nx, nm, nxp;     /* physical points, modes, padded points */
    int np;              /* parts kept per mode: 2 (real and imaginary), or 1 (the real part:
                            the film is mirror-symmetric about its centre, so the imaginary
                            parts of its fields' modes vanish; solver.mirror) */
    int n;               /* all unknowns: np nm nb */
    double mu, lam;      /* m and l of model.md from the Poisson ratio, 2m + l = 1 */
    /* per-mode linear operator L and mass M, as (row, col) lists shared by all modes and
     * values per mode */
    int nL, nM, nR;
    int *Lr, *Lc, *Mr, *Mc;
    double *Lv, *Mv;     /* nm x nL, nm x nM */
    double *Rv;          /* nR: x-averaged reaction Jacobian (same for every mode) */
    sp_pattern pat;      /* of M - gdt (L + R): emissions M, then L, then R */
    sp_solver *prec;     /* one per mode */
    /* physical space */
    fftw_plan c2r, r2c;  /* n ng species lines to physical space, n_rate ng rate lines back */
    fftw_complex *spec;
    double *phys;        /* the species' lines, then the rates' */
    double *dR;          /* n_dr ng lines: dR at the Newton solve's state, per physical point */
    gmres_work gm;
    /* the species columns of the preconditioner (gel2d_prec.c) */
    double *col_m, *col_l;     /* per cell: mode 0's M and L on its species, n x n */
    double *col_lo, *col_up;   /* per cell: L's link of each species to the cell below, above */
    double *col_dR;            /* nxp x ng blocks n x n: dR at each padded gel point */
    double *col_ginv, *col_sinv; /* the eliminated blocks' inverses: gel per point, supernatant */
    double *col_rhs;           /* per mode part: the gel's top cell, the supernatant folded in */
    double col_g;              /* gdt of the factors */
    fftw_complex *col_spec;    /* the gel's species lines: spectra, values on the nxp points */
    double *col_phys;
    fftw_plan col_c2r, col_r2c;
    double *col_z, *col_r;     /* the columns' solve and the remainder for the modes, n each */
    double *col_xi;            /* nb: each unknown's lateral diffusivity (0: none) */
    int *lat_rp, *lat_p;       /* per mechanics row: its entries (in nlv) in species columns */
    double fact_gdt;           /* of the modes' factors */
    double gdt_solve;
    double *nlv;         /* nm x pat.nnz: M - nl_gdt L_k per mode, by rows (newton_linear_values) */
    double *lrow;        /* nm x pat.nnz: L_k per mode, by rows (the right-hand side's) */
    int *nl_rp, *nl_ci, *nl_at; /* pat by rows: starts, columns, CSC index -> row-wise index */
    double nl_gdt;       /* 0: nlv not built for the current operators */
    thread_tuner tuner;  /* threads of the per-mode loops, timed per Krylov iteration */
    double tuner_mark;   /* clock at the last preconditioner application */
    unsigned char *mask;
    gel_stats stats;
    double *trig_cos, *trig_sin; /* cos, sin of k_m x_j, nm x nx: syntheses at a few points */
    double *band_w;              /* mode m's weight in the centre band's average */
    double *height_line;         /* nx: the surface's heights, for gel2d_height_max */
    fftw_plan fld_c2r;           /* one line of nx points (gel2d_fields, new-array execute) */
    gel_outputs out;
    gel2d_timing timing;
    /* advection by the flow of the last accepted step (see advection()) */
    int adv_on;
    fftw_plan adv_c2r, adv_r2c;  /* n lines of every cell, padded */
    fftw_complex *adv_spec;
    double *adv_vx, *adv_vz;     /* physical V_x at cell centres, V_z at inner faces */
    double *adv_c, *adv_flux;
    /* the probe (gel2d_flow.c): per mode part, at the last step's four end points (y_old,
     * f_old, y, f), the column functionals PF_*; the height's modes at the last probe */
    double *probe_fun;           /* 4 x PF_N x 2 nm */
    int probe_fresh;
    double *probe_h;             /* nm real parts, then nm imaginary parts */
    /* the split methods and the step check (gel2d_split.c) */
    int transport_only;          /* the Newton matrix and its preconditioner leave out R */
    fftw_plan pt_c2r, pt_r2c;    /* the gel's species and top u_z on the nx points, and back */
    fftw_complex *pt_spec;
    double *pt_phys;
};

/* ---- indices in a mode part: gel cell i holds [the species in the chemistry's order, p', U,
 * u_z] (U and u_z at its top node), a supernatant cell the mobile species; part im of mode m
 * is the block 2 m + im. The default chemistry gives [c, a, b, beta, p', U, u_z] and [c, a]. */
static inline int jsp(const gel2d *s, int cell, int k)
{
    return cell < s->ng ? s->nf * cell + k : s->nf * s->ng + s->ch->n_mobile * (cell - s->ng) + k;
}
static inline int jc(const gel2d *s, int cell) { return jsp(s, cell, s->role[GEL_SP_C]); }
static inline int ja(const gel2d *s, int cell) { return jsp(s, cell, s->role[GEL_SP_A]); }
static inline int jg(const gel2d *s, int cell, int v) { return s->nf * cell + v; }
static inline int jp(const gel2d *s, int cell) { return s->nf * cell + s->vp; }
static inline int jux(const gel2d *s, int node) { return s->nf * (node - 1) + s->vux; } /* node >= 1, vux >= 0 */
static inline int juz(const gel2d *s, int node) { return s->nf * (node - 1) + s->vuz; }
/* Value at z = 1 of mobile species k in one mode part. */
static inline double jinterface(const gel2d *s, const double *yp, int k)
{
    return s->col.wL[k] * yp[jsp(s, s->ng - 1, k)] + s->col.wR[k] * yp[jsp(s, s->ng, k)];
}
static inline double kx(const gel2d *s, int m) { return 2.0 * 3.14159265358979323846 * m / s->cfg.model.Lambda; }
/* Part im of mode m among the np nm parts (im < np). */
static inline size_t part_index(const gel2d *s, int m, int im) { return (size_t)(s->np * m + im); }
static inline double *part(const gel2d *s, double *y, int m, int im) { return y + part_index(s, m, im) * s->nb; }
/* Mode m's complex coefficient of entry idx of c, whose parts lie stride values apart (the
 * imaginary part 0 where it is not kept). */
static inline double complex mode_coef(const gel2d *s, const double *c, size_t stride, int m,
                                       int idx)
{
    double re = c[part_index(s, m, 0) * stride + (size_t)idx];
    return s->np > 1 ? re + I * c[part_index(s, m, 1) * stride + (size_t)idx] : re;
}
/* Entry idx of mode m of c = v (the parts kept). */
static inline void mode_set(const gel2d *s, double *c, size_t stride, int m, int idx,
                            double complex v)
{
    c[part_index(s, m, 0) * stride + (size_t)idx] = creal(v);
    if (s->np > 1)
        c[part_index(s, m, 1) * stride + (size_t)idx] = cimag(v);
}
static inline int nh(const gel2d *s) { return s->nxp / 2 + 1; }
/* The padded points whose values a point-wise pass computes: the mirror-symmetric film's
 * point nxp - x holds point x's values, so 0 .. nxp/2 suffice (mirror_points copies them). */
static inline int distinct_points(const gel2d *s) { return s->np == 1 ? s->nxp / 2 + 1 : s->nxp; }
/* The other half of the mirror-symmetric film's points from the first: point nxp - x of
 * count values each, at stride apart, takes point x's (nothing with both parts). */
static inline void mirror_points(const gel2d *s, double *v, size_t stride, size_t count)
{
    for (int x = 1; s->np == 1 && x < s->nxp / 2; x++)
        for (size_t c = 0; c < count; c++)
            v[(size_t)(s->nxp - x) * stride + c] = v[(size_t)x * stride + c];
}

/* gel2d_ops.c */
/* The x-averaged reaction Jacobian of the gel cells from mean fields (NULL: the pattern). */
void gel2d_emit_reactions(const gel2d *s, const double *mean, sp_sink *sk);
/* Lists and values of L and M for every mode, and the preconditioner's pattern. */
gel_status gel2d_build_operators(gel2d *s, gel_error *err);
/* The values again, after parameters changed. */
void gel2d_refill_operators(gel2d *s);

/* gel2d_flow.c */
/* The highest of the nx points of the surface 1 + u_z(x, 1) whose modes' parts are re and
 * im (nm each) and its x: the first (smallest x) within 1e-9 of the maximum, so that a
 * mirror-symmetric film's two equal maxima, equal to round-off, always give the same one. */
void gel2d_height_max(const gel2d *s, const double *re, const double *im, double *h_max,
                      double *x_at);
/* The outputs at t (within the last step) from the probe's functionals, without forming the
 * state: an output row of the whole state's interpolation was 4 % of a film run. */
void gel2d_probe_outputs(gel2d *s, double t, gel_outputs *o);
/* The output state y_out at t_out, formed on first read (the film's outputs come from the
 * probe's functionals; only fields, profiles and checks read the whole state). */
static inline const double *gel2d_output_state(const gel2d *s)
{
    return gel_driver_state((gel_driver *)&s->drv); /* a cache: logically const */
}

/* gel2d_split.c */
gel_status gel2d_split_build(gel2d *s, gel_error *err);
void gel2d_split_free(gel2d *s);
/* ode_problem.react_advance: every gel point's chemistry over dt (react_point.h). */
gel_status gel2d_react_advance(void *ctx, double *y, double dt, gel_error *err);
/* ode_problem.check: non-finite values, h <= 0, negative volume fractions in the gel. */
gel_status gel2d_check_state(void *ctx, double t, const double *y, gel_error *err);

/* gel2d.c: out = (M - gdt L_m) x on both parts of mode m (nlv built for gdt). */
void gel2d_linear_apply_mode(const gel2d *s, int m, const double *x, double *out);

/* gel2d_prec.c */
gel_status gel2d_columns_build(gel2d *s, gel_error *err);
void gel2d_columns_free(gel2d *s);
/* Mode 0's species blocks again, after parameters changed. */
void gel2d_columns_refill(gel2d *s);
gel_status gel2d_columns_factor(gel2d *s, double g, gel_error *err);
/* o = the columns' solve of the species rows of r (zero on the mechanics rows). */
void gel2d_columns_solve(gel2d *s, const double *r, double *o);
/* r = the residual v - A z of z = the columns' solve of v, up to the truncation to the modes:
 * the lateral diffusion z missed on the species rows, v - (M - gdt L_k) z on the rest. */
void gel2d_columns_lateral(gel2d *s, const double *v, const double *z, double *r);

/* gel2d_flow.c */
/* Advection of the mobile species by the flow frozen at the last accepted step (adds to f). */
void gel2d_advection(gel2d *s, const double *y, double *f);
/* Freezes the flow at the end of the step just accepted. */
void gel2d_update_flow(gel2d *s);
/* The column functionals of the probe (gel2d_probe), per mode part. */
enum { PF_UZ_TOP, PF_BOUND_CU, PF_P_INT, PF_U_INT, PF_C_IFACE, PF_BOUND_ACID, PF_CU_TOTAL,
       PF_ACID_TOTAL, PF_N };

#endif
