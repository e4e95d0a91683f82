/* The column's state and layout, shared by gel1d.c and the finite-strain variant
 * (gel1d_finite.c). Not for callers outside the column. */
#ifndef GEL1D_INTERNAL_H
#define GEL1D_INTERNAL_H

#include "column.h"
#include "driver.h"
#include "gel1d.h"
#include "linsys_klu.h"
#include "material.h"
#include "react_point.h"
#include "sparse.h"

/* A gel cell's mechanics: the material's stress and permeability at its strain, and
 * S = sigma_e + s = p + K phi_p^2/2, which drives the displacement. */
typedef struct cell_law {
    double sig, dsig, k, dk, S;
} cell_law;

/* A gel cell's finite-strain laws (gel1d_finite.c): stretch, S = p', dS/de, the mobility
 * k/lambda and its derivative in e. The entry after the gel's holds the supernatant's
 * stretch and S(1). */
typedef struct {
    double lam, inv, S, dS, mob, dmob; /* inv = 1 / lam */
} fin_cell;

/* Linear functionals of the state that make up the outputs. */
enum { F_U_TOP, F_BOUND_CU, F_BOUND_ACID, F_FREE_CU, F_FREE_ACID, F_P_INT, F_C_IF, GEL1D_N_FUN };

struct gel1d {
    gel_config cfg;
    gel_driver drv;       /* the run: integrator, output time and state, event (driver.h) */
    const gel_chemistry *ch;
    gel_chem_coefs co;    /* the chemistry's parameters on cfg */
    int role[GEL_SP_DEFAULT_COUNT]; /* where c, a, b, beta are in ch */
    gel_grid1d grid;
    int ng, n;            /* gel cells (copied from the grid: used everywhere), unknowns */
    int nf;               /* unknowns per gel cell: the species, then u */
    gel_column col;       /* transmissibilities, dual widths, interface weights */
    /* per mobile species k and face j, at 2 (k (n_cells - 1) + j): T / w of the cell left
     * of the face, then of the cell right of it (the linear column's diffusion) */
    double *rate;
    const gel_material *mat; /* the stress law and the permeability */
    gel_elastic el;       /* its constants on cfg */
    double k_lin;         /* a linear material's permeability */
    struct cell_law *law; /* each gel cell's laws at the last Jacobian's state */
    sp_pattern pattern;
    /* The Jacobian's contributions in emission order with the reaction entries zero: all but
     * the reactions (and the mechanics of a material that is not linear) are linear, so only
     * those are evaluated per Jacobian. */
    double *jac_fixed;
    int k_react, k_mech;  /* indices of the first reaction and mechanics entries */
    linsys_klu lin;
    linsys_klu lin_transport; /* the transport part's, for the split methods only */
    gel_stats stats;
    gel_outputs out;    /* outputs at the driver's t_out */
    /* The driver forms the state at t_out lazily: outputs are linear functionals of the
     * state, so they are interpolated from the functionals of the step's end points (once
     * per step, not once per output row); the whole state is formed only when asked for
     * or before the integrator leaves the step that holds t_out. */
    double fun[4][GEL1D_N_FUN]; /* functionals of y_old, f_old, y, f of the current step */
    int fun_fresh;
    /* fun[2], fun[3] belong to the step ending at fun_t_end: the next step's y_old, f_old
     * are copies of that y, f, so their functionals carry over (NaN after a restart, when
     * nothing carries over). */
    double fun_t_end;
    /* the finite-strain column (model.mechanics = finite, gel1d_finite.c) */
    int finite;
    fin_cell *fin;        /* ng + 1 cells' laws at the last evaluation */
    /* per cell j of the grid: 1 / w_j, and for mobile species k at [k n_cells + j] the face
     * conductance 2 xi / w_j of the cell's half and its inverse (on the configuration) */
    double *inv_w, *fin_a, *fin_ia;
    double *fin_share;    /* face j's share of its node's velocity (1 in the gel) */
    double *fin_inv;      /* every cell's inverse stretch at the last evaluation */
    double *fin_speed;    /* every face's speed there */
    double *fin_du;       /* the nodes' velocities there (index 1..ng) */
    /* Its Jacobian as (I + A) J0 (linsys_klu_eliminate): the advection's share of a node's
     * velocity is A's entry from the node's row, not a copy of that row */
    int n_elim;
    int *elim_k, *elim_row, *elim_col;
    double phi_star_ref;  /* Phi_star: sites per reference volume, fixed by the initial state */
    gel_model model_ref;  /* the model with phi_star = Phi_star, for reactions on stored amounts */
    /* the accepted steps' heights, for check_state's oscillation test */
    double h_prev, dh_prev;
    int n_growing;
};

/* ---- state layout: gel cell i holds [the species in the chemistry's order, u at its top
 * node]; each supernatant cell holds the mobile species. Interleaving keeps the Jacobian
 * banded. The default chemistry gives [c, a, b, beta, u] and [c, a]. */
static inline int isp(const gel1d *s, int cell, int k)
{
    return cell < s->ng ? s->nf * cell + k : s->nf * s->ng + s->ch->n_mobile * (cell - s->ng) + k;
}
static inline int iu(const gel1d *s, int node) { return s->nf * (node - 1) + s->ch->n; } /* node >= 1 */

/* 1, or 0 where model.interface_pressure drops the osmotic jump at the surface (p'(1) = 0). */
static inline double gel1d_top_jump(const gel1d *s)
{
    return s->cfg.model.interface_pressure ? 0.0 : 1.0;
}

/* gel1d_finite.c */
gel_status gel1d_fin_eval(const gel1d *s, const double *y, gel_error *err);
gel_status gel1d_fin_rhs(const gel1d *s, const double *y, double *f, int reactions,
                         int transport, gel_error *err);
gel_status gel1d_fin_jac(const gel1d *s, const double *y, double *contrib, int reactions,
                         gel_error *err);
gel_status gel1d_fin_pattern(gel1d *s, gel_error *err);
void gel1d_fin_initial_state(gel1d *s, double *y);
void gel1d_fin_resolve(gel1d *s);
void gel1d_fin_set_supernatant_acid(const gel1d *s, double phi_i, double *y);
double gel1d_fin_stretch(const gel1d *s, const double *y, int i);
double gel1d_fin_sup_stretch(const gel1d *s, const double *y);
void gel1d_fin_nonlinear(const gel1d *s, const double *y, const double *ydot, double F[2],
                         double dF[2]);
gel_status gel1d_fin_react_advance(const gel1d *s, double *y, double dt,
                                   const react_point_opts *o, gel_error *err);
gel_status gel1d_fin_check_chemistry(const gel1d *s, gel_error *err);

#endif
