/* One run of the core's solver (1D column or 2D film) from t = 0 to t_end, with outputs
 * every dt_out: timed (nothing recorded) or recorded (h and bound copper at every output,
 * optionally with the failure classes checked on every row). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench.h"
#include "bench_util.h"
#include "sim.h"

/* A concentration below -NEG_REL times its species' scale counts as a failure. The 2D
 * film's truncated Fourier series undershoots sharp fronts by up to ~10% of the scale on
 * coarse nx even when the step is fine, so in 2D only a gross undershoot counts. */
static const double NEG_REL_1D = 1e-6, NEG_REL_2D = 0.2;
static const double H_HUGE = 10.0;   /* |h| beyond this is a blow-up (h is about 1) */
enum { OSC_ALTERNATIONS = 8 };       /* consecutive sign changes of dh that make an oscillation */
static const double OSC_MIN_DH = 1e-7;

double bench_cpu_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int bench_trace_alloc(bench_trace *tr, int rows, int nx, double dt_out)
{
    *tr = (bench_trace){ .rows = rows, .nx = nx, .dt_out = dt_out };
    tr->h = malloc(sizeof(double) * (size_t)rows * (size_t)nx);
    tr->bcu = malloc(sizeof(double) * (size_t)rows);
    if (tr->h && tr->bcu)
        return 0;
    bench_trace_free(tr);
    return -1;
}

void bench_trace_free(bench_trace *tr)
{
    free(tr->h);
    free(tr->bcu);
    tr->h = tr->bcu = NULL;
}

const char *bench_check_row(const double *h, int nx, double h_prev, bench_osc *osc)
{
    for (int j = 0; j < nx; j++)
        if (!isfinite(h[j]) || fabs(h[j]) > H_HUGE)
            return "blowup";
    if (!osc)
        return NULL;
    double dh = h[nx / 2] - h_prev; /* the centre: where the 2D dip is */
    if (fabs(dh) > OSC_MIN_DH && dh * osc->last_dh < 0)
        osc->alternations++;
    else if (fabs(dh) > OSC_MIN_DH)
        osc->alternations = 0;
    if (fabs(dh) > OSC_MIN_DH)
        osc->last_dh = dh;
    return osc->alternations >= OSC_ALTERNATIONS ? "oscillation" : NULL;
}

double bench_species_scale(const gel_config *cfg, gel_field f)
{
    double acid = fmax(cfg->front.phi_i, isnan(cfg->event.time) ? 0 : cfg->event.phi_i);
    switch (f) {
    case GEL_FIELD_A: return acid;
    case GEL_FIELD_BETA: return cfg->model.phi_star;
    default: return 0.5 * cfg->model.phi_star; /* copper: the initial bound copper */
    }
}

int bench_negative(const double *v, size_t n, double floor)
{
    for (size_t i = 0; i < n; i++)
        if (v[i] < -floor)
            return 1;
    return 0;
}

static const char *status_class(gel_status st)
{
    switch (st) {
    case GEL_ENEWTON: return "newton";
    case GEL_ENAN: return "blowup";
    default: return "solver";
    }
}

/* ---- either scene, through gel_sim (sim.h) */

typedef struct {
    gel_sim *s;
    const gel_config *cfg;
    int nx;
} sim;

static gel_status sim_create(sim *m, const gel_config *cfg, gel_error *err)
{
    *m = (sim){ .cfg = cfg, .nx = cfg->dimension == 2 ? cfg->grid.nx : 1 };
    return gel_sim_create(cfg, &m->s, err);
}

static void sim_free(sim *m) { gel_sim_free(&m->s); }

static gel_status sim_advance(sim *m, double t, gel_error *err)
{
    return gel_sim_advance(m->s, t, err);
}

static const gel_stats *sim_stats(const sim *m) { return gel_sim_stats(m->s); }

static long sim_unknowns(const sim *m) { return (long)gel_sim_unknowns(m->s); }

/* h over x (the column: its one point) and the bound copper of the whole scene (the mean over
 * x of its column integral), from the field snapshot. Returns 1 for negative concentrations
 * (relative to the scene's tolerance), -1 if the snapshot failed. */
static int row_values(sim *m, double *h, double *bcu, int check_negative)
{
    gel_fields f;
    gel_error err;
    if (gel_sim_fields(m->s, &f, &err) != GEL_OK)
        return -1;
    size_t ng = (size_t)f.z.n_gel, n = (size_t)f.z.n, nx = (size_t)f.nx;
    double sum = 0;
    for (size_t x = 0; x < nx; x++)
        h[x] = 1.0 + f.uz[ng * nx + x];
    for (size_t i = 0; i < ng; i++)
        for (size_t x = 0; x < nx; x++)
            sum += f.z.width[i] * f.sp[GEL_SP_B][i * nx + x];
    *bcu = sum / (double)nx;
    const gel_config *c = m->cfg;
    double rel = nx > 1 ? NEG_REL_2D : NEG_REL_1D;
    int neg = 0;
    static const gel_field fields[] = { GEL_FIELD_C, GEL_FIELD_A, GEL_FIELD_B, GEL_FIELD_BETA };
    static const int species[] = { GEL_SP_C, GEL_SP_A, GEL_SP_B, GEL_SP_BETA };
    for (size_t k = 0; check_negative && !neg && k < sizeof fields / sizeof fields[0]; k++) {
        if (nx > 1 && fields[k] == GEL_FIELD_BETA)
            continue;  /* the film's test leaves beta out, as before */
        size_t rows = species[k] == GEL_SP_B || species[k] == GEL_SP_BETA ? ng : n;
        neg = bench_negative(f.sp[species[k]], rows * nx, rel * bench_species_scale(c, fields[k]));
    }
    gel_fields_free(&f);
    return neg;
}

static void fail(bench_result *r, const char *why, double t)
{
    r->ok = 0;
    snprintf(r->fail, sizeof r->fail, "%s", why);
    r->t_fail = t;
}

/* Records row k (if tracing) and applies the failure tests; 0 to go on. */
static int record_row(sim *m, const bench_run_opts *o, int k, double *h_prev, bench_osc *osc,
                      bench_result *r)
{
    bench_trace *tr = o->trace;
    double t = k * o->dt_out, *h = tr->h + (size_t)k * (size_t)tr->nx, *bcu = tr->bcu + k;
    int neg = row_values(m, h, bcu, o->classify);
    const char *why = neg < 0 ? "setup" : neg ? "negative" : NULL;
    if (!why && k > 0)
        why = bench_check_row(h, tr->nx, *h_prev, o->classify ? osc : NULL);
    *h_prev = h[tr->nx / 2];
    if (why)
        fail(r, why, t);
    return why != NULL;
}

void bench_run(const bench_run_opts *o, bench_result *r)
{
    *r = (bench_result){ .ok = 1, .t_fail = NAN };
    int rows = (int)llround(o->cfg->run.t_end / o->dt_out) + 1;
    double t0 = bench_seconds(), c0 = bench_cpu_seconds(), h_prev = NAN;
    bench_osc osc = { 0 };
    gel_error err;
    sim m;
    if (sim_create(&m, o->cfg, &err) != GEL_OK) {
        fail(r, "setup", 0);
        return;
    }
    r->unknowns = sim_unknowns(&m);
    for (int k = 0; k < rows && r->ok; k++) {
        gel_status st = k ? sim_advance(&m, k * o->dt_out, &err) : GEL_OK;
        if (st != GEL_OK)
            fail(r, status_class(st), err.t);
        else if (o->trace && record_row(&m, o, k, &h_prev, &osc, r))
            break;
        else if (o->wall_limit > 0 && bench_seconds() - t0 > o->wall_limit)
            fail(r, "timeout", k * o->dt_out);
    }
    r->wall = bench_seconds() - t0;
    r->cpu = bench_cpu_seconds() - c0;
    r->stats = *sim_stats(&m);
    sim_free(&m);
}

void bench_limits(const gel_config *cfg, double *diffusion, double *reaction)
{
    gel_grid1d g;
    gel_error err;
    *diffusion = NAN;
    if (gel_grid1d_build(&cfg->grid, cfg->model.alpha, &g, &err) == GEL_OK) {
        double dz = INFINITY;
        for (int i = 0; i < g.n_gel; i++)
            dz = fmin(dz, g.width[i]);
        *diffusion = dz * dz / (2 * cfg->model.xi_a);
        gel_grid1d_free(&g);
    }
    *reaction = 1.0 / (cfg->model.r * cfg->model.phi_star);
}
