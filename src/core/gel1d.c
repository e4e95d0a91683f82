/* The uniaxial column (model.md "1D").
 *
 * Discretization. The column is cut into finite volumes: gel cells on 0 < z < 1 and
 * supernatant cells up to the lid. c and a are cell averages on the whole column (one field,
 * piecewise diffusivity); b and beta live in gel cells. Fluxes between cells use the
 * harmonic transmissibility 1/(dL/xiL + dR/xiR), exact for piecewise-linear profiles, which
 * gives continuity of value and flux at z = 1 with different diffusivities on each side.
 * Sums of volume times value therefore change only through reactions that cancel pairwise:
 * copper and acid are conserved to round-off.
 *
 * The displacement u lives on the gel's cell faces ("nodes", u(0) = 0). Its equation is a
 * conservation law, du/dt = dS/dz with S = du/dz + gamma b + chi beta - nu c = p + K phi_p^2/2
 * (from sigma_zz = 0 and q = 0), integrated over dual cells between cell centres; S is
 * evaluated at cell centres, where the cell averages b, beta, c sit, so it is second order.
 * The top dual cell is half a cell with the flux S(1) = -nu c(1) from the traction-free top,
 * p(1) = -nu c(1) - K phi_p^2/2. h = 1 + u at the top node, with no extrapolation.
 *
 * 1D has q = 0 and V = 0, so there is no advection and no supernatant flow (model.md). */
#include "gel1d.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "column.h"
#include "ode.h"
#include "linsys_klu.h"
#include "sparse.h"

/* Linear functionals of the state that make up the outputs. */
enum { F_U_TOP, F_BOUND_CU, F_BOUND_ACID, F_FREE_CU, F_FREE_ACID, F_P_INT, F_C_IF, GEL1D_N_FUN };

struct gel1d {
    gel_config cfg;
    gel_grid1d grid;
    int ng, n;            /* gel cells (copied from the grid: used everywhere), unknowns */
    gel_column col;       /* transmissibilities, dual widths, interface weights */
    sp_pattern pattern;
    linsys_klu lin;
    ode_integrator *integ;
    gel_stats stats;
    double t_out;         /* current output time */
    gel_outputs out;    /* outputs at t_out */
    /* The state at t_out is interpolated lazily: outputs are linear functionals of the
     * state, so they are interpolated from the functionals of the step's end points (once
     * per step, not once per output row); the whole state is formed only when asked for
     * or before the integrator leaves the step that holds t_out. */
    double *y_out;        /* state at t_out when y_out_fresh */
    int y_out_fresh;
    double *y_work;       /* scratch state for restarts */
    double fun[4][GEL1D_N_FUN]; /* functionals of y_old, f_old, y, f of the current step */
    int fun_fresh;
    int event_pending;
};

/* ---- state layout: gel cell i holds [c, a, b, beta, u at its top node]; each supernatant
 * cell holds [c, a]. Interleaving keeps the Jacobian banded. */
static int ic(const gel1d *s, int cell) { return cell < s->ng ? 5 * cell : 5 * s->ng + 2 * (cell - s->ng); }
static int ia(const gel1d *s, int cell) { return ic(s, cell) + 1; }
static int ib(int i) { return 5 * i + 2; }
static int ibeta(int i) { return 5 * i + 3; }
static int iu(int node) { return 5 * (node - 1) + 4; } /* node >= 1 */

/* ---- one assembly routine serves the pattern (rows/cols recorded) and the Jacobian
 * (values written), so the two can never disagree. */
typedef struct {
    int k;
    int *rows, *cols;
    double *vals;
} sink;

static void emit(sink *sk, int row, int col, double v)
{
    if (sk->rows) {
        sk->rows[sk->k] = row;
        sk->cols[sk->k] = col;
    } else {
        sk->vals[sk->k] = v;
    }
    sk->k++;
}

/* ---- right-hand side */

static void rhs_diffusion(const gel1d *s, const double *y, double *f)
{
    const double *w = s->grid.width;
    for (int j = 0; j + 1 < s->grid.n; j++) {
        double fc = s->col.Tc[j] * (y[ic(s, j + 1)] - y[ic(s, j)]);
        double fa = s->col.Ta[j] * (y[ia(s, j + 1)] - y[ia(s, j)]);
        f[ic(s, j)] += fc / w[j];
        f[ic(s, j + 1)] -= fc / w[j + 1];
        f[ia(s, j)] += fa / w[j];
        f[ia(s, j + 1)] -= fa / w[j + 1];
    }
}

static void rhs_reactions(const gel1d *s, const double *y, double *f)
{
    const gel_model *m = &s->cfg.model;
    for (int i = 0; i < s->ng; i++) {
        double c = y[ic(s, i)], a = y[ia(s, i)], b = y[ib(i)], be = y[ibeta(i)];
        double Rcu = m->r * (a * b - c * (m->phi_star - 2 * b - be));
        double Ra = m->r * a * (m->phi_star - be);
        f[ic(s, i)] += Rcu;
        f[ib(i)] -= Rcu;
        f[ia(s, i)] -= Ra;
        f[ibeta(i)] += Ra;
    }
}

static double flux_S(const gel1d *s, const double *y, int i)
{
    const gel_model *m = &s->cfg.model;
    double u_top = y[iu(i + 1)], u_bot = i > 0 ? y[iu(i)] : 0.0;
    return (u_top - u_bot) / s->grid.width[i] + m->gamma * y[ib(i)] + m->chi * y[ibeta(i)] -
           m->nu * y[ic(s, i)];
}

static double c_interface(const gel1d *s, const double *y)
{
    return s->col.wL * y[ic(s, s->ng - 1)] + s->col.wR * y[ic(s, s->ng)];
}

static void rhs_displacement(const gel1d *s, const double *y, double *f)
{
    for (int i = 0; i < s->ng; i++) {
        double S = flux_S(s, y, i);
        f[iu(i + 1)] -= S / s->col.W[i];
        if (i > 0)
            f[iu(i)] += S / s->col.W[i - 1];
    }
    f[iu(s->ng)] += -s->cfg.model.nu * c_interface(s, y) / s->col.W[s->ng - 1];
}

static void rhs(void *ctx, const double *y, double *f)
{
    const gel1d *s = ctx;
    memset(f, 0, sizeof(double) * (size_t)s->n);
    rhs_diffusion(s, y, f);
    rhs_reactions(s, y, f);
    rhs_displacement(s, y, f);
}

/* ---- Jacobian, same term order as the right-hand side */

static void jac_diffusion(const gel1d *s, sink *sk)
{
    const double *w = s->grid.width;
    for (int j = 0; j + 1 < s->grid.n; j++) {
        int l[2] = { ic(s, j), ia(s, j) }, r[2] = { ic(s, j + 1), ia(s, j + 1) };
        double T[2] = { s->col.Tc[j], s->col.Ta[j] };
        for (int q = 0; q < 2; q++) {
            emit(sk, l[q], l[q], -T[q] / w[j]);
            emit(sk, l[q], r[q], T[q] / w[j]);
            emit(sk, r[q], r[q], -T[q] / w[j + 1]);
            emit(sk, r[q], l[q], T[q] / w[j + 1]);
        }
    }
}

static void jac_reactions(const gel1d *s, const double *y, sink *sk)
{
    const gel_model *m = &s->cfg.model;
    double r = m->r;
    for (int i = 0; i < s->ng; i++) {
        int C = ic(s, i), A = ia(s, i), B = ib(i), E = ibeta(i);
        double c = y ? y[C] : 0, a = y ? y[A] : 0, b = y ? y[B] : 0, be = y ? y[E] : 0;
        int cols[4] = { C, A, B, E };
        double dR[4] = { -r * (m->phi_star - 2 * b - be), r * b, r * (a + 2 * c), r * c };
        for (int q = 0; q < 4; q++) {
            emit(sk, C, cols[q], dR[q]);
            emit(sk, B, cols[q], -dR[q]);
        }
        double dRa_a = r * (m->phi_star - be), dRa_be = -r * a;
        emit(sk, A, A, -dRa_a);
        emit(sk, A, E, -dRa_be);
        emit(sk, E, A, dRa_a);
        emit(sk, E, E, dRa_be);
    }
}

/* Derivatives of S_i, sent to the rows of the nodes whose dual cells it bounds. */
static void jac_flux_S(const gel1d *s, int i, int row, double scale, sink *sk)
{
    const gel_model *m = &s->cfg.model;
    double inv = 1.0 / s->grid.width[i];
    emit(sk, row, iu(i + 1), scale * inv);
    if (i > 0)
        emit(sk, row, iu(i), -scale * inv);
    emit(sk, row, ib(i), scale * m->gamma);
    emit(sk, row, ibeta(i), scale * m->chi);
    emit(sk, row, ic(s, i), -scale * m->nu);
}

static void jac_displacement(const gel1d *s, sink *sk)
{
    for (int i = 0; i < s->ng; i++) {
        jac_flux_S(s, i, iu(i + 1), -1.0 / s->col.W[i], sk);
        if (i > 0)
            jac_flux_S(s, i, iu(i), 1.0 / s->col.W[i - 1], sk);
    }
    double k = -s->cfg.model.nu / s->col.W[s->ng - 1];
    emit(sk, iu(s->ng), ic(s, s->ng - 1), k * s->col.wL);
    emit(sk, iu(s->ng), ic(s, s->ng), k * s->col.wR);
}

static void assemble(const gel1d *s, const double *y, sink *sk)
{
    jac_diffusion(s, sk);
    jac_reactions(s, y, sk);
    jac_displacement(s, sk);
}

static void jac(void *ctx, const double *y, double *contrib)
{
    sink sk = { .vals = contrib };
    assemble(ctx, y, &sk);
}

static gel_status build_pattern(gel1d *s, gel_error *err)
{
    sink count = { .vals = NULL };
    /* An upper bound of the contributions; assemble() counts the exact number. */
    int n_emit = 4 * 2 * (s->grid.n - 1) + 12 * s->ng + 10 * s->ng + 2;
    count.rows = malloc(sizeof(int) * (size_t)n_emit);
    count.cols = malloc(sizeof(int) * (size_t)n_emit);
    if (!count.rows || !count.cols) {
        free(count.rows);
        free(count.cols);
        return gel_fail(err, GEL_ENOMEM, NAN, "gel1d: out of memory");
    }
    assemble(s, NULL, &count);
    gel_status st = sp_pattern_build(&s->pattern, s->n, count.k, count.rows, count.cols, err);
    free(count.rows);
    free(count.cols);
    return st;
}

/* ---- initial state (model.md "Initial conditions") */

static void set_supernatant_acid(const gel1d *s, double phi_i, double *y)
{
    for (int j = s->ng; j < s->grid.n; j++)
        y[ia(s, j)] = gel_front_average(&s->cfg, phi_i, s->cfg.front.z0, s->grid.face[j],
                                        s->grid.face[j + 1]);
}

static void initial_state(const gel1d *s, double *y)
{
    const gel_model *m = &s->cfg.model;
    double b0 = 0.5 * m->phi_star;
    memset(y, 0, sizeof(double) * (size_t)s->n);
    for (int i = 0; i < s->ng; i++) {
        y[ib(i)] = b0;
        y[iu(i + 1)] = -m->gamma * b0 * s->grid.face[i + 1];
    }
    set_supernatant_acid(s, s->cfg.front.phi_i, y);
}

/* ---- life cycle */

static void update_outputs(gel1d *s);

/* Restarts the integrator at (y, t), which becomes the output state. */
static void restart(gel1d *s, const double *y, double t)
{
    ode_restart(s->integ, y, t);
    if (y != s->y_out)
        memcpy(s->y_out, y, sizeof(double) * (size_t)s->n);
    s->t_out = t;
    s->y_out_fresh = 1;
    s->fun_fresh = 0;
    update_outputs(s);
}


static gel_status alloc_arrays(gel1d *s, gel_error *err)
{
    s->y_out = malloc(sizeof(double) * (size_t)s->n);
    s->y_work = malloc(sizeof(double) * (size_t)s->n);
    if (!s->y_out || !s->y_work)
        return gel_fail(err, GEL_ENOMEM, NAN, "gel1d: out of memory");
    return gel_column_alloc(&s->col, &s->grid, err);
}

gel_status gel1d_create(const gel_config *cfg, gel1d **out, gel_error *err)
{
    *out = NULL;
    if (cfg->dimension != 1)
        return gel_fail(err, GEL_EINVAL, NAN, "gel1d: scene.dimension is %d, not 1", cfg->dimension);
    gel1d *s = calloc(1, sizeof *s);
    if (!s)
        return gel_fail(err, GEL_ENOMEM, NAN, "gel1d: out of memory");
    s->cfg = *cfg;
    gel_status st = gel_grid1d_build(&cfg->grid, cfg->model.alpha, &s->grid, err);
    if (st == GEL_OK) {
        s->ng = s->grid.n_gel;
        s->n = 5 * s->ng + 2 * s->grid.n_sup;
        st = alloc_arrays(s, err);
    }
    if (st == GEL_OK) {
        gel_column_build(&s->col, &s->grid, &s->cfg.model);
        st = build_pattern(s, err);
    }
    if (st == GEL_OK) {
        st = linsys_klu_init(&s->lin, &s->pattern, s, jac, err);
    }
    if (st == GEL_OK) {
        ode_problem p = { .n = s->n, .ctx = s, .rhs = rhs, .lin = linsys_klu_view(&s->lin) };
        ode_opts o = ode_opts_from(&cfg->solver);
        st = ode_create(&p, &o, &s->stats, &s->integ, err);
    }
    if (st != GEL_OK) {
        gel1d_free(&s);
        return st;
    }
    initial_state(s, s->y_out);
    s->event_pending = !isnan(cfg->event.time);
    restart(s, s->y_out, 0.0);
    *out = s;
    return GEL_OK;
}

void gel1d_free(gel1d **ps)
{
    gel1d *s = *ps;
    if (!s)
        return;
    ode_free(&s->integ);
    linsys_klu_free(&s->lin);
    sp_pattern_free(&s->pattern);
    gel_grid1d_free(&s->grid);
    gel_column_free(&s->col);
    free(s->y_out);
    free(s->y_work);
    free(s);
    *ps = NULL;
}

/* ---- time stepping */

/* Forms the state at t_out before the integrator leaves the step that holds it. */
static void keep_output_state(gel1d *s)
{
    if (!s->y_out_fresh) {
        ode_interpolate(s->integ, s->t_out, s->y_out);
        s->y_out_fresh = 1;
    }
}

static gel_status step_to(gel1d *s, double t_target, double t_stop, gel_error *err)
{
    while (ode_get_time(s->integ) < t_target) {
        keep_output_state(s);
        gel_status st = ode_step(s->integ, t_stop, err);
        if (st != GEL_OK)
            return st;
        s->fun_fresh = 0;
    }
    return GEL_OK;
}

/* The acid replacement of model.md: the supernatant acid takes the front profile with the
 * event's phi_i; the gel and everything else carry on. The integrator restarts there. */
static void apply_event(gel1d *s)
{
    memcpy(s->y_work, ode_get_state(s->integ), sizeof(double) * (size_t)s->n);
    set_supernatant_acid(s, s->cfg.event.phi_i, s->y_work);
    restart(s, s->y_work, s->cfg.event.time);
    s->event_pending = 0;
}

gel_status gel1d_advance(gel1d *s, double t_out, gel_error *err)
{
    if (!(t_out >= s->t_out))
        return gel_fail(err, GEL_EINVAL, s->t_out, "gel1d_advance: t_out = %g is before t = %g",
                        t_out, s->t_out);
    if (s->event_pending && t_out >= s->cfg.event.time) {
        gel_status st = step_to(s, s->cfg.event.time, s->cfg.event.time, err);
        if (st != GEL_OK)
            return st;
        apply_event(s);
    }
    double t_stop = s->event_pending ? s->cfg.event.time : INFINITY;
    gel_status st = step_to(s, t_out, t_stop, err);
    if (st != GEL_OK)
        return st;
    if (t_out != s->t_out) {
        s->t_out = t_out;
        s->y_out_fresh = 0;
    }
    update_outputs(s);
    return GEL_OK;
}

/* ---- outputs */

double gel1d_time(const gel1d *s) { return s->t_out; }
const gel_stats *gel1d_stats(const gel1d *s) { return &s->stats; }
const gel_config *gel1d_config(const gel1d *s) { return &s->cfg; }
const gel_grid1d *gel1d_grid(const gel1d *s) { return &s->grid; }

static double pressure_offset(const gel_model *m) { return 0.5 * m->K * m->phi_p * m->phi_p; }

/* The linear parts of the outputs (constants such as h = 1 + u and the pressure offset are
 * added when the outputs are assembled). Also valid for derivatives of the state. */
static void functionals(const gel1d *s, const double *y, double *F)
{
    const double *w = s->grid.width;
    for (int q = 0; q < GEL1D_N_FUN; q++)
        F[q] = 0;
    F[F_U_TOP] = y[iu(s->ng)];
    F[F_C_IF] = c_interface(s, y);
    for (int i = 0; i < s->ng; i++) {
        F[F_BOUND_CU] += w[i] * y[ib(i)];
        F[F_BOUND_ACID] += w[i] * y[ibeta(i)];
        F[F_P_INT] += w[i] * flux_S(s, y, i);
    }
    for (int j = 0; j < s->grid.n; j++) {
        F[F_FREE_CU] += w[j] * y[ic(s, j)];
        F[F_FREE_ACID] += w[j] * y[ia(s, j)];
    }
}

static void update_outputs(gel1d *s)
{
    const ode_integrator *it = s->integ;
    if (!s->fun_fresh) {
        ode_step_points p = ode_get_last_step(it);
        const double *v[4] = { p.y_old, p.f_old, p.y, p.f };
        for (int q = 0; q < 4; q++)
            functionals(s, v[q], s->fun[q]);
        s->fun_fresh = 1;
    }
    double w[4], F[GEL1D_N_FUN];
    ode_hermite_weights(it, s->t_out, w);
    for (int q = 0; q < GEL1D_N_FUN; q++)
        F[q] = w[0] * s->fun[0][q] + w[1] * s->fun[1][q] + w[2] * s->fun[2][q] + w[3] * s->fun[3][q];
    s->out = (gel_outputs){
        .t = s->t_out, .h = 1.0 + F[F_U_TOP], .bound_cu = F[F_BOUND_CU],
        .bound_acid = F[F_BOUND_ACID], .cu_total = F[F_BOUND_CU] + F[F_FREE_CU],
        .acid_total = F[F_BOUND_ACID] + F[F_FREE_ACID],
        .p_avg = F[F_P_INT] - pressure_offset(&s->cfg.model), /* gel depth 1 */
        .c_interface = F[F_C_IF],
    };
}

void gel1d_outputs_get(const gel1d *s, gel_outputs *o) { *o = s->out; }

size_t gel1d_field_size(const gel1d *s, gel_field f)
{
    return (f == GEL_FIELD_C || f == GEL_FIELD_A) ? (size_t)s->grid.n : (size_t)s->ng;
}

/* Index of value k of a field in the state vector (P is derived, not stored). */
static int field_index(const gel1d *s, gel_field f, int k)
{
    switch (f) {
    case GEL_FIELD_U: return iu(k + 1);
    case GEL_FIELD_C: return ic(s, k);
    case GEL_FIELD_A: return ia(s, k);
    case GEL_FIELD_B: return ib(k);
    case GEL_FIELD_BETA: return ibeta(k);
    case GEL_FIELD_P: break;
    }
    return -1;
}

static double state_value(const gel1d *s, int i)
{
    return s->y_out_fresh ? s->y_out[i] : ode_interpolate_component(s->integ, s->t_out, i);
}

static double pressure_at(const gel1d *s, int i)
{
    const gel_model *m = &s->cfg.model;
    double u_top = state_value(s, iu(i + 1)), u_bot = i > 0 ? state_value(s, iu(i)) : 0.0;
    return (u_top - u_bot) / s->grid.width[i] + m->gamma * state_value(s, ib(i)) +
           m->chi * state_value(s, ibeta(i)) - m->nu * state_value(s, ic(s, i)) - pressure_offset(m);
}

void gel1d_field_get(const gel1d *s, gel_field f, double *v)
{
    int n = (int)gel1d_field_size(s, f);
    for (int k = 0; k < n; k++)
        v[k] = f == GEL_FIELD_P ? pressure_at(s, k) : state_value(s, field_index(s, f, k));
}

gel_status gel1d_field_set(gel1d *s, gel_field f, const double *v, gel_error *err)
{
    if (f == GEL_FIELD_P)
        return gel_fail(err, GEL_EINVAL, s->t_out, "the pressure is derived and cannot be set");
    keep_output_state(s);
    int n = (int)gel1d_field_size(s, f);
    for (int k = 0; k < n; k++)
        s->y_out[field_index(s, f, k)] = v[k];
    restart(s, s->y_out, s->t_out);
    return GEL_OK;
}

gel_status gel1d_reconfigure(gel1d *s, const gel_config *cfg, gel_error *err)
{
    const char *key = NULL;
    if (!gel_config_restart_equal(&s->cfg, cfg, &key))
        return gel_fail(err, GEL_EINVAL, s->t_out, "%s changes the initial state or grid: restart needed", key);
    s->cfg = *cfg;
    gel_column_build(&s->col, &s->grid, &s->cfg.model);
    ode_opts o = ode_opts_from(&cfg->solver);
    ode_set_opts(s->integ, &o);
    keep_output_state(s);
    restart(s, s->y_out, s->t_out);
    return GEL_OK;
}

/* ---- diagnostics */

size_t gel1d_state_size(const gel1d *s) { return (size_t)s->n; }
void gel1d_state_get(const gel1d *s, double *y)
{
    if (s->y_out_fresh)
        memcpy(y, s->y_out, sizeof(double) * (size_t)s->n);
    else
        ode_interpolate(s->integ, s->t_out, y);
}
void gel1d_rhs(const gel1d *s, const double *y, double *f) { rhs((void *)s, y, f); }

int gel1d_jacobian_nnz(const gel1d *s) { return s->pattern.nnz; }

void gel1d_jacobian_pattern(const gel1d *s, int *colptr, int *rowind)
{
    memcpy(colptr, s->pattern.Ap, sizeof(int) * (size_t)(s->n + 1));
    memcpy(rowind, s->pattern.Ai, sizeof(int) * (size_t)s->pattern.nnz);
}

int gel1d_jacobian_values(const gel1d *s, const double *y, double *vals)
{
    const sp_pattern *p = &s->pattern;
    double *contrib = malloc(sizeof(double) * (size_t)p->n_emit);
    if (!contrib)
        return -1;
    jac((void *)s, y, contrib);
    memset(vals, 0, sizeof(double) * (size_t)p->nnz);
    for (int k = 0; k < p->n_emit; k++)
        vals[p->slot[k]] += contrib[k];
    free(contrib);
    return 0;
}

static double column_mismatch(const gel1d *s, const double *Ax, const double *rowmax, double *y,
                              int j, double *fp, double *fm)
{
    const sp_pattern *p = &s->pattern;
    double y0 = y[j], h = 1e-6 * fmax(fabs(y0), 1e-3);
    y[j] = y0 + h;
    rhs((void *)s, y, fp);
    y[j] = y0 - h;
    rhs((void *)s, y, fm);
    y[j] = y0;
    for (int i = 0; i < s->n; i++)
        fp[i] = (fp[i] - fm[i]) / (2 * h);
    for (int q = p->Ap[j]; q < p->Ap[j + 1]; q++)
        fp[p->Ai[q]] -= Ax[q];
    double worst = 0;
    for (int i = 0; i < s->n; i++)
        worst = fmax(worst, fabs(fp[i]) / fmax(rowmax[i], 1.0)); /* rows may be all zero */
    return worst;
}

double gel1d_jacobian_check(const gel1d *s)
{
    const sp_pattern *p = &s->pattern;
    size_t n = (size_t)s->n;
    double *Ax = calloc((size_t)p->nnz, sizeof(double));
    double *contrib = calloc((size_t)p->n_emit, sizeof(double));
    double *rowmax = calloc(n, sizeof(double)), *y = malloc(sizeof(double) * n);
    double *fp = malloc(sizeof(double) * n), *fm = malloc(sizeof(double) * n);
    double worst = -1;
    if (Ax && contrib && rowmax && y && fp && fm) {
        gel1d_state_get(s, y);
        jac((void *)s, y, contrib);
        for (int k = 0; k < p->n_emit; k++)
            Ax[p->slot[k]] += contrib[k];
        for (int j = 0; j < s->n; j++)
            for (int q = p->Ap[j]; q < p->Ap[j + 1]; q++)
                rowmax[p->Ai[q]] = fmax(rowmax[p->Ai[q]], fabs(Ax[q]));
        worst = 0;
        for (int j = 0; j < s->n; j++)
            worst = fmax(worst, column_mismatch(s, Ax, rowmax, y, j, fp, fm));
    }
    free(Ax);
    free(contrib);
    free(rowmax);
    free(y);
    free(fp);
    free(fm);
    return worst;
}

/* ---- checkpoints: [t_out, event pending, counters, integrator] */

enum { SNAP_HEAD = 2 + GEL_STATS_PACKED };

size_t gel1d_snapshot_size(const gel1d *s) { return SNAP_HEAD + ode_snapshot_size(s->integ); }

void gel1d_snapshot_save(gel1d *s, double *buf)
{
    buf[0] = s->t_out;
    buf[1] = s->event_pending;
    gel_stats_pack(&s->stats, buf + 2);
    ode_snapshot_save(s->integ, buf + SNAP_HEAD);
}

void gel1d_snapshot_load(gel1d *s, const double *buf)
{
    s->t_out = buf[0];
    s->event_pending = buf[1] != 0;
    gel_stats_unpack(&s->stats, buf + 2);
    ode_snapshot_load(s->integ, buf + SNAP_HEAD);
    s->y_out_fresh = 0;
    s->fun_fresh = 0;
    update_outputs(s);
}
