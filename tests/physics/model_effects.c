/* What each term of the model does to a scene (docs/validation.md "The model each scene needs",
 * docs/model_effects.md; not a pass/fail test). For each scene it runs the full model and
 * variants that drop or change one term, and prints Markdown tables:
 *  1. max |dh| over the whole interface h(x, t) (every output row, at the x points both runs
 *     share) and the median CPU and wall time of RUNS paired repetitions (each repetition
 *     runs the reference and every variant back to back);
 *  2. the error of every other output a run shows, from one more run of each variant that
 *     reads the fields (gel_sim_fields) at every output row and feeds the derived-quantity
 *     tracker (derived.h): bound copper b(x, z), the CSV's p_avg, the pore pressure p, the
 *     interface flux q_z(x, 1), the flow-reversal and break-up times;
 *  3. the lab-frame velocity at the frame times (render.frame_every): in the supernatant,
 *     where the frames draw streamlines, and in the gel (q), relative to its max at that time;
 *  4. each field the VTK files hold (src/io/vtk.c), over every frame time: max |error| over
 *     max |value|.
 * Fields are compared on the cells (the VTK files interpolate them to points), at the x
 * points both runs share; where the z grids differ (the lid at 2 alpha) the variant is
 * interpolated linearly in z to the reference's rows, the reference's supernatant only.
 *
 * usage: model_effects PRESET_DIR [--runs N] [SCENE[:T_END]...]   (scenes: strong_acid,
 * weak_acid, strong_acid_1d, weak_acid_1d; default all four, strong_acid over t <= 3 and
 * the others over their whole run). SCENE:T_END runs only the model options (a) and (f) of a
 * film, over t <= T_END. --runs N: timing repetitions (default 3; 0: the errors only).
 * Run with OMP_NUM_THREADS=1. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_util.h"
#include "derived.h"
#include "grid1d.h"
#include "preset.h"
#include "sim.h"

enum { RUNS_DEFAULT = 3, RUNS_MAX = 9, MAX_VARIANTS = 12, MAX_FRAMES = 4096 };
static int RUNS = RUNS_DEFAULT;

/* The frame times the velocity table lists (Fig. 3b-e). */
static const double SHOWN_TIMES[] = { 0.1, 0.3, 0.5, 0.7 };
enum { N_SHOWN = sizeof SHOWN_TIMES / sizeof SHOWN_TIMES[0] };

/* Everything a run shows, from the measuring run: h, b, p, q_z(x, 1) and p_avg at every
 * output row, the whole fields at the frame times, the derived quantities. */
typedef struct {
    int nx, rows, dim, n_gel, ib;   /* ib: the species index of b */
    gel_fields shape;               /* the grid (the arrays unused) */
    double *h, *b, *p, *qz, *pavg;  /* rows x (nx, n_gel nx, n_gel nx, nx, 1) */
    int nframes;
    gel_fields *frame;
    derived_result d;
    double p_off;                   /* K phi_p^2 / 2: p' = p + p_off */
} meas;

/* A timing run: h is read at every row as before the measuring runs existed (so the timed
 * loop is unchanged); the errors come from the measuring run. */
typedef struct {
    int nx, rows;  /* nx = 1: a 1D column */
    double *h;     /* rows x nx */
    double cpu, wall;
    long steps;
} record;

typedef struct {
    const char *name;
    gel_config cfg;
    int ref;       /* the variant it is compared with */
} variant;

static double cpu_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void die(const char *what, const gel_error *err)
{
    fprintf(stderr, "model_effects: %s: %s (t = %g)\n", what, err->msg, err->t);
    exit(1);
}

/* h(x, t) at every output row up to t_end, with the run's time. */
static record run(const gel_config *cfg, double t_end)
{
    record r = { .nx = cfg->dimension == 2 ? cfg->grid.nx : 1 };
    r.rows = (int)llround(t_end / cfg->run.output_dt);
    r.h = malloc(sizeof(double) * (size_t)r.rows * (size_t)r.nx);
    gel_error err;
    gel_sim *s = NULL;
    double w0 = bench_seconds(), c0 = cpu_seconds();
    if (!r.h || gel_sim_create(cfg, &s, &err))
        die("create", &err);
    for (int k = 0; k < r.rows; k++) {
        if (gel_sim_advance(s, (k + 1) * cfg->run.output_dt, &err))
            die("advance", &err);
        gel_sim_heights(s, r.h + (size_t)k * r.nx);
    }
    r.cpu = cpu_seconds() - c0;
    r.wall = bench_seconds() - w0;
    r.steps = gel_sim_stats(s)->steps;
    gel_sim_free(&s);
    return r;
}

static int is_frame(double t, double every)
{
    double q = t / every;
    if (fabs(q - nearbyint(q)) < 1e-6)
        return 1;
    for (int i = 0; i < N_SHOWN; i++)
        if (fabs(t - SHOWN_TIMES[i]) < 1e-9)
            return 1;
    return 0;
}

/* The measuring run: every output row up to t_end through gel_sim, its fields and its
 * derived quantities. */
static meas measure(const gel_config *cfg, double t_end)
{
    meas r = { .nx = cfg->dimension == 2 ? cfg->grid.nx : 1, .dim = cfg->dimension, .ib = -1 };
    r.rows = (int)llround(t_end / cfg->run.output_dt);
    r.p_off = 0.5 * cfg->model.K * cfg->model.phi_p * cfg->model.phi_p;
    gel_error err;
    gel_sim *s = NULL;
    gel_derived *d = NULL;
    if (gel_sim_create(cfg, &s, &err) || gel_derived_create(cfg, &d, &err) ||
        gel_sim_track(s, d, &err))
        die("create (measuring run)", &err);
    r.frame = malloc(sizeof(gel_fields) * MAX_FRAMES);
    r.h = malloc(sizeof(double) * (size_t)r.rows * (size_t)r.nx);
    r.qz = malloc(sizeof(double) * (size_t)r.rows * (size_t)r.nx);
    r.pavg = malloc(sizeof(double) * (size_t)r.rows);
    if (!r.frame || !r.h || !r.qz || !r.pavg) {
        fprintf(stderr, "model_effects: out of memory\n");
        exit(1);
    }
    size_t nx = (size_t)r.nx;
    for (int k = 0; k < r.rows; k++) {
        double t = (k + 1) * cfg->run.output_dt;
        gel_fields f;
        gel_outputs o;
        if (gel_sim_advance(s, t, &err) || gel_sim_fields(s, &f, &err))
            die("advance (measuring run)", &err);
        if (k == 0) {
            r.n_gel = f.z.n_gel;
            for (int i = 0; i < f.chem->n; i++)
                if (strcmp(f.chem->sp[i].name, "b") == 0)
                    r.ib = i;
            size_t g = (size_t)r.rows * (size_t)r.n_gel * nx;
            r.b = malloc(sizeof(double) * g);
            r.p = malloc(sizeof(double) * g);
            if (r.ib < 0 || !r.b || !r.p || gel_fields_alloc(&r.shape, f.nx, f.Lambda, &f.z, f.chem, &err)) {
                fprintf(stderr, "model_effects: out of memory or no species b\n");
                exit(1);
            }
        }
        size_t g = (size_t)r.n_gel * nx;
        for (size_t i = 0; i < nx; i++)
            r.h[(size_t)k * nx + i] = 1.0 + f.uz[(size_t)r.n_gel * nx + i];
        memcpy(r.b + (size_t)k * g, f.sp[r.ib], sizeof(double) * g);
        memcpy(r.p + (size_t)k * g, f.p, sizeof(double) * g);
        memcpy(r.qz + (size_t)k * nx, f.vz_top, sizeof(double) * nx);
        gel_sim_outputs(s, &o);
        r.pavg[k] = o.p_avg;
        if (is_frame(t, cfg->render.frame_every) && r.nframes < MAX_FRAMES)
            r.frame[r.nframes++] = f;
        else
            gel_fields_free(&f);
    }
    gel_derived_result(d, &r.d);
    gel_derived_free(&d);
    gel_sim_free(&s);
    return r;
}

static void meas_free(meas *r)
{
    for (int i = 0; i < r->nframes; i++)
        gel_fields_free(&r->frame[i]);
    gel_fields_free(&r->shape);
    free(r->frame), free(r->h), free(r->b), free(r->p), free(r->qz), free(r->pavg);
    memset(r, 0, sizeof *r);
}

/* max |difference| and max |reference| */
typedef struct {
    double d, m;
} dm;

static void dm_max(dm *e, dm x)
{
    e->d = fmax(e->d, x.d);
    e->m = fmax(e->m, x.m);
}

static double rel(dm e) { return e.m > 0 ? e.d / e.m : NAN; }

/* Rows [a_lo, a_hi) of the reference a (nxa points in x, row r at height za[r]) against b
 * (rows [b_lo, b_hi) at zb[]) interpolated linearly in z to each of a's rows inside b's, at
 * the x points both have (a column, nx = 1, has every x). a1, b1: a vector's second
 * component (NULL: a scalar). off is added to a for its magnitude. */
static dm cmp(const double *a0, const double *a1, int nxa, const double *za, int a_lo, int a_hi,
              const double *b0, const double *b1, int nxb, const double *zb, int b_lo, int b_hi,
              double off)
{
    dm e = { 0, 0 };
    int n, sa, sb;
    if (nxa == 1)
        n = nxb, sa = 0, sb = 1;
    else if (nxb == 1)
        n = nxa, sa = 1, sb = 0;
    else if (nxa <= nxb)
        n = nxa, sa = 1, sb = nxb / nxa;
    else
        n = nxb, sa = nxa / nxb, sb = 1;
    for (int r = a_lo; r < a_hi; r++) {
        double z = za[r], slack = 1e-12 * (1 + fabs(z)), tz = 0;
        if (z < zb[b_lo] - slack || z > zb[b_hi - 1] + slack)
            continue;
        int j0 = b_lo, j1 = b_lo;
        if (b_hi - b_lo > 1) {
            while (j0 + 2 < b_hi && zb[j0 + 1] <= z)
                j0++;
            j1 = j0 + 1;
            tz = fmin(1, fmax(0, (z - zb[j0]) / (zb[j1] - zb[j0])));
        }
        for (int i = 0; i < n; i++) {
            size_t ia = (size_t)r * nxa + (size_t)(i * sa);
            size_t ib0 = (size_t)j0 * nxb + (size_t)(i * sb), ib1 = (size_t)j1 * nxb + (size_t)(i * sb);
            double d0 = a0[ia] - ((1 - tz) * b0[ib0] + tz * b0[ib1]);
            if (a1) {
                double d1 = a1[ia] - ((1 - tz) * b1[ib0] + tz * b1[ib1]);
                e.d = fmax(e.d, hypot(d0, d1));
                e.m = fmax(e.m, hypot(a0[ia], a1[ia]));
            } else {
                e.d = fmax(e.d, fabs(d0));
                e.m = fmax(e.m, fabs(a0[ia] + off));
            }
        }
    }
    return e;
}

/* Which rows of the fields: the gel's faces (u), the gel's cells, the supernatant's, all. */
typedef enum { Z_FACES, Z_GEL, Z_SUP, Z_ALL } zrows;

static dm cmp_fields(const gel_fields *a, const double *a0, const double *a1, const gel_fields *b,
                     const double *b0, const double *b1, zrows w, double off)
{
    const double *za = w == Z_FACES ? a->z.face : a->z.center, *zb = w == Z_FACES ? b->z.face : b->z.center;
    int alo = w == Z_SUP ? a->z.n_gel : 0, blo = w == Z_SUP ? b->z.n_gel : 0;
    int ahi = w == Z_FACES ? a->z.n_gel + 1 : w == Z_GEL ? a->z.n_gel : a->z.n;
    int bhi = w == Z_FACES ? b->z.n_gel + 1 : w == Z_GEL ? b->z.n_gel : b->z.n;
    return cmp(a0, a1, a->nx, za, alo, ahi, b0, b1, b->nx, zb, blo, bhi, off);
}

/* A gel-cell array of every output row (b, p). */
static dm cmp_rows_gel(const meas *a, const double *av, const meas *b, const double *bv, double off)
{
    dm e = { 0, 0 };
    size_t ga = (size_t)a->n_gel * a->nx, gb = (size_t)b->n_gel * b->nx;
    for (int k = 0; k < a->rows && k < b->rows; k++)
        dm_max(&e, cmp_fields(&a->shape, av + k * ga, NULL, &b->shape, bv + k * gb, NULL, Z_GEL, off));
    return e;
}

/* One value per x of every output row (h, q_z(x, 1)). */
static dm cmp_rows_x(const meas *a, const double *av, const meas *b, const double *bv)
{
    dm e = { 0, 0 };
    const double z0 = 0;
    for (int k = 0; k < a->rows && k < b->rows; k++)
        dm_max(&e, cmp(av + (size_t)k * a->nx, NULL, a->nx, &z0, 0, 1, bv + (size_t)k * b->nx, NULL,
                       b->nx, &z0, 0, 1, 0));
    return e;
}

/* The frame of a and of b at time t (-1: none). */
static int frame_at(const meas *r, double t)
{
    for (int i = 0; i < r->nframes; i++)
        if (fabs(r->frame[i].t - t) < 1e-9)
            return i;
    return -1;
}

/* The errors of one variant against its reference. */
typedef struct {
    double dh, b_abs, b_rel, pavg_rel, pavg1_rel, p_rel, p1_rel, qz_rel, dt_rev, dt_break;
    double t_rev, t_break;   /* the variant's own times (NaN: none, or a column) */
    double v_shown[N_SHOWN], v_max, q_max, t_v_max;
    double vtk_ux, vtk_uz, vtk_vel, vtk_p, vtk_sp[GEL_SPECIES_MAX];
    int n_sp, flow;   /* flow: both films, so that the flow compares */
    const char *sp_name[GEL_SPECIES_MAX];
    /* the reference's largest |value| behind each ratio: the reference row */
    double m_b, m_pavg, m_pavg1, m_p, m_p1, m_qz, m_v_shown[N_SHOWN], m_v, m_q;
    double m_ux, m_uz, m_vel, m_pf, m_sp[GEL_SPECIES_MAX];
} errors;

static double dt_of(double ta, double tb)
{
    if (isnan(ta) && isnan(tb))
        return NAN;
    if (isnan(ta) || isnan(tb))
        return INFINITY;  /* one of them has no such event: printed as "none" */
    return fabs(ta - tb);
}

static errors compare(const meas *a, const meas *b)
{
    errors e = { .flow = a->dim == 2 && b->dim == 2 };
    e.dh = cmp_rows_x(a, a->h, b, b->h).d;
    dm bb = cmp_rows_gel(a, a->b, b, b->b, 0);
    e.b_abs = bb.d;
    e.b_rel = rel(bb);
    e.m_b = bb.m;
    dm pp = cmp_rows_gel(a, a->p, b, b->p, 0), pp1 = cmp_rows_gel(a, a->p, b, b->p, a->p_off);
    e.p_rel = rel(pp);
    e.p1_rel = rel(pp1);
    e.m_p = pp.m, e.m_p1 = pp1.m;
    dm pa = { 0, 0 }, pa1 = { 0, 0 };
    for (int k = 0; k < a->rows && k < b->rows; k++) {
        double d = fabs(a->pavg[k] - b->pavg[k]);
        dm_max(&pa, (dm){ d, fabs(a->pavg[k]) });
        dm_max(&pa1, (dm){ d, fabs(a->pavg[k] + a->p_off) });
    }
    e.pavg_rel = rel(pa);
    e.pavg1_rel = rel(pa1);
    e.m_pavg = pa.m, e.m_pavg1 = pa1.m;
    dm qz = cmp_rows_x(a, a->qz, b, b->qz);
    e.qz_rel = e.flow ? rel(qz) : NAN;
    e.m_qz = e.flow ? qz.m : NAN;
    e.dt_rev = e.flow ? dt_of(a->d.t_flow_reversal, b->d.t_flow_reversal) : NAN;
    e.dt_break = e.flow ? dt_of(a->d.t_leave_centre, b->d.t_leave_centre) : NAN;
    e.t_rev = b->dim == 2 ? b->d.t_flow_reversal : NAN;
    e.t_break = b->dim == 2 ? b->d.t_leave_centre : NAN;
    for (int i = 0; i < N_SHOWN; i++)
        e.v_shown[i] = e.m_v_shown[i] = NAN;
    e.v_max = e.q_max = e.t_v_max = e.m_v = e.m_q = NAN;
    dm ux = { 0, 0 }, uz = { 0, 0 }, vel = { 0, 0 }, p = { 0, 0 }, sp[GEL_SPECIES_MAX] = { { 0, 0 } };
    e.n_sp = a->shape.chem->n;
    for (int k = 0; k < e.n_sp; k++)
        e.sp_name[k] = a->shape.chem->sp[k].name;
    for (int i = 0; i < a->nframes; i++) {
        const gel_fields *fa = &a->frame[i];
        int j = frame_at(b, fa->t);
        if (j < 0)
            continue;
        const gel_fields *fb = &b->frame[j];
        if (e.flow) {
            dm vs = cmp_fields(fa, fa->vx, fa->vz, fb, fb->vx, fb->vz, Z_SUP, 0);
            dm qs = cmp_fields(fa, fa->vx, fa->vz, fb, fb->vx, fb->vz, Z_GEL, 0);
            double v = rel(vs), q = rel(qs);
            if (isnan(e.v_max) || v > e.v_max)
                e.v_max = v, e.t_v_max = fa->t;
            e.q_max = isnan(e.q_max) ? q : fmax(e.q_max, q);
            e.m_v = isnan(e.m_v) ? vs.m : fmax(e.m_v, vs.m);
            e.m_q = isnan(e.m_q) ? qs.m : fmax(e.m_q, qs.m);
            for (int s = 0; s < N_SHOWN; s++)
                if (fabs(fa->t - SHOWN_TIMES[s]) < 1e-9)
                    e.v_shown[s] = v, e.m_v_shown[s] = vs.m;
            dm_max(&ux, cmp_fields(fa, fa->ux, NULL, fb, fb->ux, NULL, Z_FACES, 0));
            dm_max(&vel, cmp_fields(fa, fa->vx, fa->vz, fb, fb->vx, fb->vz, Z_GEL, 0));
            dm_max(&vel, cmp_fields(fa, fa->vx, fa->vz, fb, fb->vx, fb->vz, Z_SUP, 0));
        }
        dm_max(&uz, cmp_fields(fa, fa->uz, NULL, fb, fb->uz, NULL, Z_FACES, 0));
        dm_max(&p, cmp_fields(fa, fa->p, NULL, fb, fb->p, NULL, Z_GEL, 0));
        for (int k = 0; k < e.n_sp; k++) {
            int mobile = fa->chem->sp[k].mobile;
            dm_max(&sp[k], cmp_fields(fa, fa->sp[k], NULL, fb, fb->sp[k], NULL, Z_GEL, 0));
            if (mobile)
                dm_max(&sp[k], cmp_fields(fa, fa->sp[k], NULL, fb, fb->sp[k], NULL, Z_SUP, 0));
        }
    }
    e.vtk_ux = e.flow ? rel(ux) : NAN;
    e.vtk_vel = e.flow ? rel(vel) : NAN;
    e.vtk_uz = rel(uz);
    e.vtk_p = rel(p);
    e.m_ux = e.flow ? ux.m : NAN, e.m_vel = e.flow ? vel.m : NAN, e.m_uz = uz.m, e.m_pf = p.m;
    for (int k = 0; k < e.n_sp; k++)
        e.vtk_sp[k] = rel(sp[k]), e.m_sp[k] = sp[k].m;
    return e;
}

/* A table cell: "–" where the comparison does not apply, "none" where one run has no such
 * event. */
static const char *num(char *buf, double v)
{
    if (isnan(v))
        return "–";
    if (isinf(v))
        return "none";
    snprintf(buf, 32, "%.2g", v);
    return buf;
}

/* The lid at twice the height with the acid where it was in z: zeta = 1 + (z-1)/alpha, so
 * the front's offsets in zeta halve and its steepness doubles; the supernatant keeps its
 * first cell and growth ratio, with as many more cells as reach the new lid. */
static gel_config double_lid(gel_config c)
{
    double q = gel_geometric_ratio(c.grid.sup_first, c.grid.sup_cells, c.model.alpha);
    double a2 = 2 * c.model.alpha;
    c.grid.sup_cells = (int)lround(log(1 + a2 * (q - 1) / c.grid.sup_first) / log(q));
    c.model.alpha = a2;
    c.front.z0 = 1 + 0.5 * (c.front.z0 - 1);
    c.front.Gamma *= 2;
    c.front.dip_depth *= 0.5;
    return c;
}

/* The full model: what the variants drop terms from. */
static gel_config full_model(gel_config c)
{
    c.model.advection = 1;
    c.model.lateral_mechanics = 1;
    c.solver.flow_every_step = 0;
    return c;
}

static int add(variant *v, int *n, const char *name, gel_config cfg, int ref)
{
    v[*n] = (variant){ .name = name, .cfg = cfg, .ref = ref };
    return (*n)++;
}

/* The model options only: what a preset can switch off. */
/* (f): the reduced film, with and without advection; returns the new count. */
static int add_reduced(const gel_config *base, variant *v, int n)
{
    gel_config c = *base;
    c.model.lateral_mechanics = 0;
    add(v, &n, "(f) reduced film", c, 0);
    c.model.advection = 0;
    add(v, &n, "(f) reduced film, no advection", c, 0);
    return n;
}

static int option_variants(const gel_config *base, variant *v)
{
    int n = 0;
    gel_config c = *base;
    add(v, &n, "full model (reference)", c, 0);
    c.model.advection = 0;
    add(v, &n, "(a) no advection", c, 0);
    return add_reduced(base, v, n);
}

static int film_variants(const gel_config *base, variant *v)
{
    int n = 0;
    gel_config c = *base;
    add(v, &n, "full model (reference)", c, 0);
    c.model.advection = 0;
    int noadv = add(v, &n, "(a) no advection", c, 0);
    c.solver.flow_every_step = 1;
    add(v, &n, "(b) no advection, flow every step", c, noadv);
    c = *base;
    c.grid.nx = base->grid.nx / 2;
    add(v, &n, "(c) nx/2 modes", c, 0);
    c.grid.nx = base->grid.nx * 2;
    add(v, &n, "(c) 2 nx modes", c, 0);
    c = *base;
    c.front.dip_depth = 0;
    gel_config c1 = c;
    c1.dimension = 1;
    int col = add(v, &n, "(d) 1D column, uniform front", c1, 0);
    add(v, &n, "(d) 2D film, uniform front", c, col);
    c1 = *base;
    c1.dimension = 1;
    c1.front.dip_depth = 0; /* the same total acid: the dip's mean depth taken off z0 */
    c1.front.z0 -= base->front.dip_depth * base->front.dip_width * sqrt(2 * 3.14159265358979323846);
    add(v, &n, "(d) 1D column with the same acid", c1, 0);
    add(v, &n, "(e) lid at 2 alpha", double_lid(*base), 0);
    return add_reduced(base, v, n);
}

static int column_variants(const gel_config *base, variant *v)
{
    int n = 0;
    add(v, &n, "full model (reference)", *base, 0);
    add(v, &n, "(e) lid at 2 alpha", double_lid(*base), 0);
    gel_config tight = *base; /* the lid's own effect, below the integrator's error */
    tight.solver.rtol = 1e-7;
    int ref = add(v, &n, "full model, rtol 1e-7", tight, 0);
    add(v, &n, "(e) lid at 2 alpha, rtol 1e-7", double_lid(tight), ref);
    return n;
}

static double loadavg(void)
{
    double l = NAN;
    FILE *f = fopen("/proc/loadavg", "r");
    if (f) {
        if (fscanf(f, "%lf", &l) != 1)
            l = NAN;
        fclose(f);
    }
    return l;
}

static const char *time3(char *buf, double t)
{
    if (isnan(t))
        return "–";
    snprintf(buf, 32, "%.3f", t);
    return buf;
}

/* The velocity at the frame times (films only). */
static void velocity_table(const char *name, const variant *v, int n, const errors *e)
{
    char b[16][32];
    printf("\n%s: the lab-frame velocity at the frame times, max |dV| over max |V| at that time: "
           "in the supernatant (where the frames draw streamlines) at t =", name);
    for (int s = 0; s < N_SHOWN; s++)
        printf(" %g", SHOWN_TIMES[s]);
    printf(" and the largest over every frame time (at t); in the gel (q), the largest\n\n");
    printf("| term |");
    for (int s = 0; s < N_SHOWN; s++)
        printf(" V, t = %g |", SHOWN_TIMES[s]);
    printf(" V, every frame | at t | q, every frame |\n|---|");
    for (int s = 0; s < N_SHOWN + 3; s++)
        printf("---|");
    printf("\n| %s: its largest \\|V\\| |", v[0].name);
    for (int s = 0; s < N_SHOWN; s++)
        printf(" %s |", num(b[s], e[0].m_v_shown[s]));
    printf(" %s | – | %s |\n", num(b[8], e[0].m_v), num(b[10], e[0].m_q));
    for (int i = 1; i < n; i++) {
        const errors *x = &e[i];
        printf("| %s |", v[i].name);
        for (int s = 0; s < N_SHOWN; s++)
            printf(" %s |", num(b[s], x->v_shown[s]));
        printf(" %s | %s | %s |\n", num(b[8], x->v_max),
               isnan(x->t_v_max) ? "–" : (snprintf(b[9], 32, "%g", x->t_v_max), b[9]), num(b[10], x->q_max));
    }
}

static void print_tables(const char *name, const variant *v, int n, const errors *e)
{
    char b[16][32];
    printf("\n%s: the outputs. h: max |dh| over every row and x; b: max |db| over every gel cell and "
           "row, and over max b; p_avg (the CSV's centre band) and p (every gel cell): max |d| over "
           "max |p|, and over max |p'| with p' = p + K phi_p^2/2 (p' = 0 at t = 0); q_z(x, 1): over "
           "max |q_z|; the flow reversal and break-up times (derived.h): |dt| in tau\n\n", name);
    printf("| term | compared with | h | b | b rel | p_avg rel | p_avg' rel | p rel | p' rel | q_z rel "
           "| t reversal | its \\|dt\\| | t break-up | its \\|dt\\| |\n"
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    printf("| %s: its largest \\|value\\| | – | – | %s | – | %s | %s | %s | %s | %s | %s | – | %s | – |\n",
           v[0].name, num(b[0], e[0].m_b), num(b[1], e[0].m_pavg), num(b[2], e[0].m_pavg1),
           num(b[3], e[0].m_p), num(b[4], e[0].m_p1), num(b[5], e[0].m_qz), time3(b[10], e[0].t_rev),
           time3(b[11], e[0].t_break));
    for (int i = 1; i < n; i++) {
        const errors *x = &e[i];
        printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", v[i].name,
               v[v[i].ref].name, num(b[0], x->dh), num(b[1], x->b_abs), num(b[2], x->b_rel),
               num(b[3], x->pavg_rel), num(b[4], x->pavg1_rel), num(b[5], x->p_rel),
               num(b[6], x->p1_rel), num(b[7], x->qz_rel), time3(b[10], x->t_rev), num(b[8], x->dt_rev),
               time3(b[11], x->t_break), num(b[9], x->dt_break));
    }
    int flow = 0;
    for (int i = 1; i < n; i++)
        flow |= e[i].flow;
    if (flow)
        velocity_table(name, v, n, e);
    printf("\n%s: the VTK fields over every frame time, max |error| over max |value| (velocity: the "
           "vector, gel and supernatant; mobile species in both)\n\n| term | u_x | u_z | velocity |", name);
    for (int k = 0; k < e[n > 1].n_sp; k++)
        printf(" %s |", e[n > 1].sp_name[k]);
    printf(" p |\n|---|---|---|---|");
    for (int k = 0; k <= e[n > 1].n_sp; k++)
        printf("---|");
    printf("\n| %s: its largest \\|value\\| | %s | %s | %s |", v[0].name, num(b[0], e[0].m_ux),
           num(b[1], e[0].m_uz), num(b[2], e[0].m_vel));
    for (int k = 0; k < e[0].n_sp; k++)
        printf(" %s |", num(b[3 + k], e[0].m_sp[k]));
    printf(" %s |\n", num(b[12], e[0].m_pf));
    for (int i = 1; i < n; i++) {
        const errors *x = &e[i];
        printf("| %s | %s | %s | %s |", v[i].name, num(b[0], x->vtk_ux), num(b[1], x->vtk_uz),
               num(b[2], x->vtk_vel));
        for (int k = 0; k < x->n_sp; k++)
            printf(" %s |", num(b[3 + k], x->vtk_sp[k]));
        printf(" %s |\n", num(b[12], x->vtk_p));
    }
}

/* arg is SCENE or SCENE:T_END (then the model options only). */
static void scene(const char *dir, const char *arg)
{
    char path[512], name[128];
    gel_config cfg;
    preset_error perr;
    const char *colon = strchr(arg, ':');
    snprintf(name, sizeof name, "%.*s", colon ? (int)(colon - arg) : (int)strlen(arg), arg);
    snprintf(path, sizeof path, "%s/%s", dir, name);
    if (preset_config_load(path, &cfg, &perr) != IO_OK) {
        fprintf(stderr, "model_effects: %s\n", perr.msg);
        exit(2);
    }
    gel_config base = full_model(cfg);
    int two_d = base.dimension == 2, strong = strcmp(name, "strong_acid") == 0;
    double t_end = colon ? atof(colon + 1) : strong ? 3.0 : base.run.t_end;
    variant v[MAX_VARIANTS];
    int n = !two_d ? column_variants(&base, v) : colon ? option_variants(&base, v) : film_variants(&base, v);
    /* the measuring runs: each variant against its reference as it ends; only references kept */
    meas m[MAX_VARIANTS];
    errors e[MAX_VARIANTS];
    int is_ref[MAX_VARIANTS] = { 0 };
    double c0 = cpu_seconds();
    for (int i = 1; i < n; i++)
        is_ref[v[i].ref] = 1;
    for (int i = 0; i < n; i++) {
        m[i] = measure(&v[i].cfg, t_end);
        if (i)
            e[i] = compare(&m[v[i].ref], &m[i]);
        else
            e[0] = compare(&m[0], &m[0]); /* its own times */
        if (!is_ref[i])
            meas_free(&m[i]);
    }
    for (int i = 0; i < n; i++)
        if (is_ref[i])
            meas_free(&m[i]);
    double c_meas = cpu_seconds() - c0;
    double cpu[MAX_VARIANTS][RUNS_MAX], wall[MAX_VARIANTS][RUNS_MAX], load0 = loadavg();
    long steps[MAX_VARIANTS] = { 0 };
    for (int r = 0; r < RUNS; r++)
        for (int i = 0; i < n; i++) {
            record x = run(&v[i].cfg, t_end);
            cpu[i][r] = x.cpu;
            wall[i][r] = x.wall;
            steps[i] = x.steps;
            free(x.h);
        }
    printf("\n%s, t <= %g, rtol %g, nx %d, %d runs each (load average %.1f -> %.1f); the measuring "
           "runs took %.1f s of CPU\n\n", name, t_end, base.solver.rtol, two_d ? base.grid.nx : 1, RUNS,
           load0, loadavg(), c_meas);
    printf("| term | compared with | max abs dh | CPU s | wall s | CPU ratio | steps |\n");
    printf("|---|---|---|---|---|---|---|\n");
    for (int i = 0; i < n; i++) {
        double ratio[RUNS_MAX];
        char b[4][32];
        for (int r = 0; r < RUNS; r++)
            ratio[r] = cpu[i][r] / cpu[v[i].ref][r];
        double dh = i ? e[i].dh : 0;
        if (RUNS)
            printf("| %s | %s | %.2g | %.3g | %.3g | %.2f | %ld |\n", v[i].name, i ? v[v[i].ref].name : "-",
                   dh, bench_median(cpu[i], RUNS), bench_median(wall[i], RUNS), bench_median(ratio, RUNS),
                   steps[i]);
        else
            printf("| %s | %s | %.2g | %s | %s | %s | %s |\n", v[i].name, i ? v[v[i].ref].name : "-", dh,
                   num(b[0], NAN), num(b[1], NAN), num(b[2], NAN), num(b[3], NAN));
    }
    print_tables(name, v, n, e);
}

int main(int argc, char **argv)
{
    static const char *all[] = { "strong_acid_1d", "weak_acid_1d", "weak_acid", "strong_acid" };
    if (argc < 2) {
        fprintf(stderr, "usage: model_effects PRESET_DIR [--runs N] [SCENE[:T_END]...]\n");
        return 2;
    }
    const char *scenes[8];
    int ns = 0;
    for (int i = 2; i < argc; i++) {
        if (strcmp(argv[i], "--runs") == 0 && i + 1 < argc) {
            RUNS = atoi(argv[++i]);
            if (RUNS < 0 || RUNS > RUNS_MAX) {
                fprintf(stderr, "model_effects: --runs 0..%d\n", RUNS_MAX);
                return 2;
            }
        } else if (ns < 8) {
            scenes[ns++] = argv[i];
        }
    }
    if (!ns)
        for (; ns < 4; ns++)
            scenes[ns] = all[ns];
    for (int i = 0; i < ns; i++) {
        scene(argv[1], scenes[i]);
        fflush(stdout);
    }
    return 0;
}
