/* The sweeps: for every scene and method, tolerances (adaptive) or steps (fixed), grids
 * (1D) and Fourier modes (2D), each point timed (median of in-process runs) and compared
 * with the scene's converged reference; then the stability probes. One CSV per scene,
 * stability.csv, reference.csv and orders.csv in the output directory. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "bench.h"
#include "bench_util.h"
#include "preset.h"
#include "provenance.h"
#include "scenes.h"

/* The methods, selected through solver.method (codes of the parameter table). Without that
 * key (older core) only code 0 exists. cvode_bdf is the outside comparator (1D only). */
static const bench_method METHODS[] = {
    { "esdirk32", 0, ENGINE_CORE, 1, 0, 0 },
    { "esdirk32_fixed", 0, ENGINE_CORE, 0, 1, 1e-3 },
    { "bdf1", 1, ENGINE_CORE, 0, 1, 1e-3 },
    { "bdf2", 2, ENGINE_CORE, 0, 1, 1e-3 },
    { "cn", 3, ENGINE_CORE, 0, 1, 1e-3 },
    { "imex", 4, ENGINE_CORE, 0, 1, 1e-5 },
    { "strang", 5, ENGINE_CORE, 0, 1, 1e-5 },
    { "euler", 6, ENGINE_CORE, 0, 1, 1e-7 },
    { "cvode_bdf", -1, ENGINE_CVODE, 1, 0, 0 },
};
enum { N_METHODS = sizeof METHODS / sizeof METHODS[0] };

static const char *const COLUMNS =
    "scene,method,sweep,setting,value,gel_cells,sup_cells,nx,unknowns,steps,rejected,newton,"
    "linear,factorizations,median_s,runs,err_h_max,err_bound_cu_max,status,err_h_time,median_cpu_s";

int bench_method_available(const bench_method *m, int dimension)
{
    if (m->engine == ENGINE_CVODE)
        return dimension == 1 && bench_have_cvode();
    return m->code == 0 || gel_param_find("solver.method") != NULL;
}

const bench_method *bench_methods(int *n)
{
    *n = N_METHODS;
    return METHODS;
}

/* cfg with the method and its setting (rtol, or the fixed step). */
int bench_with_method(gel_config *cfg, const bench_method *m, double setting)
{
    const gel_param_desc *d = gel_param_find("solver.method");
    gel_error err;
    if (m->code > 0 && (!d || gel_param_set(cfg, d, m->code, &err) != GEL_OK))
        return -1;
    if (m->adaptive) {
        cfg->solver.fixed_dt = 0;
        cfg->solver.rtol = setting;
        cfg->solver.atol = 1e-4 * setting;
    } else {
        cfg->solver.fixed_dt = setting;
    }
    return 0;
}

void bench_scale_cells(gel_config *cfg, double f)
{
    cfg->grid.gel_cells = (int)lround(cfg->grid.gel_cells * f);
    cfg->grid.sup_cells = (int)lround(cfg->grid.sup_cells * f);
    cfg->grid.sup_first /= f;
}

/* ---- errors against the reference */

/* max |dh| over the run's output times (and, in 2D, its nx points, which are every k-th
 * point of the reference's), and max |d bound copper|. NaN if the grids do not nest. */
void bench_errors(const bench_trace *run, const bench_trace *ref, double *eh, double *eb)
{
    long m = lround(run->dt_out / ref->dt_out);
    int stride = run->nx ? ref->nx / run->nx : 0;
    *eh = *eb = NAN;
    if (m < 1 || stride < 1 || stride * run->nx != ref->nx)
        return;
    *eh = *eb = 0;
    for (long k = 0; k < run->rows && k * m < ref->rows; k++) {
        const double *a = run->h + k * run->nx, *b = ref->h + k * m * ref->nx;
        for (int j = 0; j < run->nx; j++)
            *eh = fmax(*eh, fabs(a[j] - b[j * stride]));
        *eb = fmax(*eb, fabs(run->bcu[k] - ref->bcu[k * m]));
    }
}

/* ---- one point of a sweep */

typedef struct {
    gel_config cfg;
    bench_engine engine;
    bench_row row;
} memo_entry;

typedef struct {
    const bench_scene *sc;
    const bench_settings *set;
    const bench_trace *ref;
    const gel_config *base;
    bench_trace grid_ref;  /* 1D: the base grid at the reference tolerance (time error only) */
    FILE *csv;
    memo_entry *memo;
    int n_memo, cap_memo;
    bench_row *rows;      /* every row written, for the orders and the summary */
    int n_rows, cap_rows;
} sweep_ctx;

static int grow(void **p, int *cap, int n, size_t size)
{
    if (n < *cap)
        return 0;
    int c = *cap ? 2 * *cap : 64;
    void *q = realloc(*p, size * (size_t)c);
    if (!q)
        return -1;
    *p = q;
    *cap = c;
    return 0;
}

static const bench_row *memo_find(const sweep_ctx *x, const gel_config *cfg, bench_engine e)
{
    for (int i = 0; i < x->n_memo; i++)
        if (x->memo[i].engine == e && !memcmp(&x->memo[i].cfg, cfg, sizeof *cfg))
            return &x->memo[i].row;
    return NULL;
}

enum { SLOW_POINT_S = 20 };

/* The untimed run with the error measurement, then the timed runs if it succeeded. */
static void measure(const sweep_ctx *x, const gel_config *cfg, bench_engine e, bench_row *row)
{
    double dt_out = fmax(x->sc->dt_out, cfg->solver.fixed_dt);
    bench_trace tr;
    bench_result r;
    int rows = (int)llround(cfg->run.t_end / dt_out) + 1;
    int nx = cfg->dimension == 2 ? cfg->grid.nx : 1;
    if (bench_trace_alloc(&tr, rows, nx, dt_out) != 0) {
        snprintf(row->status, sizeof row->status, "nomem");
        return;
    }
    bench_run_opts o = { .cfg = cfg, .engine = e, .dt_out = dt_out, .trace = &tr, .classify = 0,
                         .wall_limit = x->sc->wall_limit };
    (e == ENGINE_CVODE ? bench_run_cvode : bench_run)(&o, &r);
    row->unknowns = r.unknowns;
    row->stats = r.stats;
    row->err_h = row->err_bcu = NAN;
    row->median_s = NAN;
    snprintf(row->status, sizeof row->status, "%s", r.ok ? "ok" : r.fail);
    row->err_h_time = NAN;
    if (r.ok) {
        double unused;
        bench_errors(&tr, x->ref, &row->err_h, &row->err_bcu);
        if (x->grid_ref.h && cfg->grid.gel_cells == x->base->grid.gel_cells)
            bench_errors(&tr, &x->grid_ref, &row->err_h_time, &unused);
    }
    bench_trace_free(&tr);
    int runs = x->set->quick ? 1 : x->sc->runs;
    double w[16], c[16];
    o.trace = NULL;
    o.classify = 0;
    row->median_cpu_s = NAN;
    if (r.ok && r.wall > SLOW_POINT_S) {
        /* Timed once, by the measuring run itself: repeating a point this slow (2D Strang,
         * ~0.8 s a step at nx = 128) would triple the sweep for a figure already far off
         * the chart's fast end; its trace costs well under 1 % of such a run. */
        row->runs = 1;
        row->median_s = r.wall;
        row->median_cpu_s = r.cpu;
        return;
    }
    for (row->runs = 0; r.ok && row->runs < runs; row->runs++) {
        (e == ENGINE_CVODE ? bench_run_cvode : bench_run)(&o, &r);
        w[row->runs] = r.wall;
        c[row->runs] = r.cpu;
    }
    if (row->runs > 0) {
        row->median_s = bench_median(w, row->runs);
        row->median_cpu_s = bench_median(c, row->runs);
    }
}

static void write_row(FILE *f, const bench_row *r)
{
    const gel_stats *s = &r->stats;
    fprintf(f, "%s,%s,%s,%s,%.6g,%d,%d,%d,%ld,%ld,%ld,%ld,%ld,%ld,%.6g,%d,%.6e,%.6e,%s,%.6e,%.6g\n",
            r->scene, r->method, r->sweep, r->setting, r->value, r->gel_cells, r->sup_cells,
            r->nx, r->unknowns, s->steps, s->rejected, s->newton_iters, s->krylov_iters,
            s->factorizations + s->refactorizations, r->median_s, r->runs, r->err_h, r->err_bcu,
            r->status, r->err_h_time, r->median_cpu_s);
    fflush(f);
}

static void point(sweep_ctx *x, const bench_method *m, const char *sweep, const gel_config *cfg,
                  double setting)
{
    bench_row row = { 0 };
    const bench_row *seen = memo_find(x, cfg, m->engine);
    if (seen)
        row = *seen;
    else
        measure(x, cfg, m->engine, &row);
    snprintf(row.scene, sizeof row.scene, "%s", x->sc->name);
    snprintf(row.method, sizeof row.method, "%s", m->name);
    snprintf(row.sweep, sizeof row.sweep, "%s", sweep);
    snprintf(row.setting, sizeof row.setting, "%s", m->adaptive ? "rtol" : "dt");
    row.value = setting;
    row.gel_cells = cfg->grid.gel_cells;
    row.sup_cells = cfg->grid.sup_cells;
    row.nx = cfg->dimension == 2 ? cfg->grid.nx : 1;
    write_row(x->csv, &row);
    printf("  %-15s %-6s %-5s %-9.3g cells %4d nx %4d: %9.4f s (cpu %9.4f s)  steps %6ld  "
           "err_h %9.2e  err_cu %9.2e  (time only %9.2e)  %s\n", row.method, row.sweep,
           row.setting, row.value, row.gel_cells, row.nx, row.median_s, row.median_cpu_s,
           row.stats.steps, row.err_h, row.err_bcu, row.err_h_time, row.status);
    fflush(stdout);
    if (!seen && grow((void **)&x->memo, &x->cap_memo, x->n_memo, sizeof *x->memo) == 0)
        x->memo[x->n_memo++] = (memo_entry){ .cfg = *cfg, .engine = m->engine, .row = row };
    if (grow((void **)&x->rows, &x->cap_rows, x->n_rows, sizeof *x->rows) == 0)
        x->rows[x->n_rows++] = row;
}

/* ---- the sweeps of one method */

static void sweep_method(sweep_ctx *x, const gel_config *base, const bench_method *m)
{
    const bench_scene *sc = x->sc;
    const bench_list *settings = m->adaptive ? &sc->rtols : &sc->dts;
    for (int i = 0; i < settings->n; i++) {
        gel_config c = *base;
        if (bench_with_method(&c, m, settings->v[i]) == 0)
            point(x, m, m->adaptive ? "tol" : "dt", &c, settings->v[i]);
    }
    if (m->engine != ENGINE_CORE || !m->adaptive)
        return; /* grids and modes with the default method */
    for (int i = 0; i < sc->cells.n; i++) {
        gel_config c = *base;
        bench_scale_cells(&c, sc->cells.v[i] / base->grid.gel_cells);
        if (bench_with_method(&c, m, sc->conv_rtol) == 0)
            point(x, m, "cells", &c, sc->conv_rtol);
    }
    for (int i = 0; i < sc->modes.n; i++) {
        gel_config c = *base;
        c.grid.nx = (int)sc->modes.v[i];
        if (bench_with_method(&c, m, sc->conv_rtol) == 0)
            point(x, m, "modes", &c, sc->conv_rtol);
    }
}

/* The rows of an existing table whose first field is not scene (all rows when scene is
 * NULL: none kept), as one malloc'd string, or NULL. */
static char *rows_of_other_scenes(const char *path, const char *scene)
{
    FILE *in = scene ? fopen(path, "r") : NULL;
    if (!in)
        return NULL;
    char *kept = NULL, line[1024];
    size_t len = 0, cap = 0, n = strlen(scene);
    for (int first = 1; fgets(line, sizeof line, in); first = 0) {
        size_t l = strlen(line);
        if (first || (strncmp(line, scene, n) == 0 && line[n] == ','))
            continue; /* the header, or a row the run writes again */
        if (len + l + 1 > cap) {
            char *grown = realloc(kept, cap = 2 * (len + l + 1));
            if (!grown)
                break;
            kept = grown;
        }
        memcpy(kept + len, line, l + 1);
        len += l;
    }
    fclose(in);
    return kept;
}

int bench_open_out(const char *dir, const char *name, FILE **f, const char *header,
                   const char *only_scene)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    char *kept = rows_of_other_scenes(path, only_scene);
    *f = fopen(path, "w");
    if (!*f) {
        fprintf(stderr, "gelview-bench: cannot write %s: %s\n", path, strerror(errno));
        free(kept);
        return -1;
    }
    fprintf(*f, "%s\n%s", header, kept ? kept : "");
    free(kept);
    return 0;
}

/* Least-squares slope of log err against log x over the rows of one curve (-slope for
 * cells and modes, where the error falls as x grows). In 1D the step sweeps use the error
 * against the same grid's tight-tolerance run: the converged reference's error there is
 * the grid's, which hides the order in time. */
static double fitted_order(const sweep_ctx *x, const char *method, const char *sweep, int *n)
{
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    *n = 0;
    for (int i = 0; i < x->n_rows; i++) {
        const bench_row *r = &x->rows[i];
        int dt = !strcmp(sweep, "dt");
        double e = dt && isfinite(r->err_h_time) ? r->err_h_time : r->err_h;
        if (strcmp(r->method, method) || strcmp(r->sweep, sweep) || !(e > 0))
            continue;
        double xv = !strcmp(sweep, "cells") ? r->gel_cells : !strcmp(sweep, "modes") ? r->nx / 2 : r->value;
        double lx = log(xv), ly = log(e);
        sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
        (*n)++;
    }
    if (*n < 2)
        return NAN;
    double slope = (*n * sxy - sx * sy) / (*n * sxx - sx * sx);
    return strcmp(sweep, "dt") ? -slope : slope;
}

static void write_orders(const sweep_ctx *x, FILE *orders)
{
    int nm;
    const bench_method *ms = bench_methods(&nm);
    static const char *const sweeps[] = { "cells", "modes", "dt" };
    for (int i = 0; i < nm; i++)
        for (int s = 0; s < 3; s++) {
            int n;
            double p = fitted_order(x, ms[i].name, sweeps[s], &n);
            if (n >= 2) {
                fprintf(orders, "%s,%s,%s,%.3f,%d\n", x->sc->name, sweeps[s], ms[i].name, p, n);
                printf("  order of %-15s over %-5s: %.2f (%d points)\n", ms[i].name, sweeps[s], p, n);
            }
        }
    fflush(orders);
}

static int grid_reference(const bench_scene *sc, const gel_config *base, bench_trace *tr)
{
    gel_config c = *base;
    bench_with_method(&c, &METHODS[0], sc->ref_rtol);
    int rows = (int)llround(c.run.t_end / sc->dt_out) + 1;
    if (bench_trace_alloc(tr, rows, 1, sc->dt_out) != 0)
        return -1;
    bench_run_opts o = { .cfg = &c, .engine = ENGINE_CORE, .dt_out = sc->dt_out, .trace = tr };
    bench_result r;
    bench_run(&o, &r);
    return r.ok ? 0 : -1;
}

/* The closing table: per method, the run at the preset's tolerance (or dt 0.01), and the
 * cheapest run whose max |dh| is within SUMMARY_ERR. */
static const double SUMMARY_ERR = 1e-4;

static const bench_row *cheapest_within(const sweep_ctx *x, const char *method, double err)
{
    const bench_row *best = NULL;
    for (int i = 0; i < x->n_rows; i++) {
        const bench_row *r = &x->rows[i];
        if (!strcmp(r->method, method) && r->err_h <= err && (!best || r->median_cpu_s < best->median_cpu_s))
            best = r;
    }
    return best;
}

static const bench_row *at_default(const sweep_ctx *x, const bench_method *m)
{
    double v = m->adaptive ? x->base->solver.rtol : 0.01;
    for (int i = 0; i < x->n_rows; i++) {
        const bench_row *r = &x->rows[i];
        if (!strcmp(r->method, m->name) && strcmp(r->sweep, "cells") && strcmp(r->sweep, "modes") &&
            fabs(r->value - v) <= 1e-9 * v)
            return r;
    }
    return NULL;
}

static void summary_line(FILE *f, const char *scene, const char *what, const bench_row *r)
{
    if (r)
        fprintf(f, "%-15s %-15s %-20s %-5s %-8.3g %5d %5d %10.4f %10.4f %7ld %10.2e %10.2e %s\n",
                scene, r->method, what, r->setting, r->value, r->gel_cells, r->nx, r->median_cpu_s,
                r->median_s, r->stats.steps, r->err_h, r->err_bcu, r->status);
}

static void summarize(const sweep_ctx *x, FILE *f)
{
    for (int i = 0; i < N_METHODS; i++) {
        const bench_method *m = &METHODS[i];
        if (!bench_method_available(m, x->base->dimension))
            continue;
        summary_line(f, x->sc->name, m->adaptive ? "preset rtol" : "dt 0.01", at_default(x, m));
        summary_line(f, x->sc->name, "fastest, err_h<=1e-4", cheapest_within(x, m->name, SUMMARY_ERR));
    }
}

void bench_summary_header(FILE *f)
{
    fprintf(f, "%-15s %-15s %-20s %-5s %-8s %5s %5s %10s %10s %7s %10s %10s %s\n", "scene",
            "method", "point", "set", "value", "cells", "nx", "cpu_s", "wall_s", "steps", "err_h",
            "err_cu", "status");
}

/* DIR/NAME.meta.json beside the scene's results: its base configuration (provenance.h). */
static int write_record(const bench_settings *set, const gel_config *base, const char *name)
{
    char path[1024];
    const char *outs[][2] = { { "csv", path } };
    prov_info info = { .version = GELVIEW_VERSION, .argc = set->argc, .argv = set->argv,
                       .outputs = outs, .n_outputs = 1, .header = COLUMNS };
    preset p;
    io_error err;
    snprintf(path, sizeof path, "%s/%s", set->out_dir, name);
    if (preset_init(&p, &err) != IO_OK)
        return -1;
    p.cfg = *base;
    char *record = provenance_record(&info, &p, &err);
    int bad = !record || provenance_write(path, record, &err) != IO_OK;
    if (bad)
        fprintf(stderr, "gelview-bench: %s\n", err.msg);
    free(record);
    return bad ? -1 : 0;
}

int bench_sweep_scene(const bench_settings *set, const bench_scene *sc, const gel_config *base,
                      const bench_trace *ref, FILE *orders)
{
    char name[128];
    snprintf(name, sizeof name, "%s.csv", sc->name);
    sweep_ctx x = { .sc = sc, .set = set, .ref = ref, .base = base };
    if (write_record(set, base, name) != 0 ||
        bench_open_out(set->out_dir, name, &x.csv, COLUMNS, NULL) != 0)
        return -1;
    if (base->dimension == 1 && grid_reference(sc, base, &x.grid_ref) != 0)
        bench_trace_free(&x.grid_ref);
    printf("%s: sweeps (median of %d runs per point, t <= %g)\n", sc->name, set->quick ? 1 : sc->runs,
           base->run.t_end);
    for (int i = 0; i < N_METHODS; i++)
        if (bench_method_available(&METHODS[i], base->dimension) && (!sc->finite || i == 0))
            sweep_method(&x, base, &METHODS[i]);
    write_orders(&x, orders);
    if (set->summary)
        summarize(&x, set->summary);
    fclose(x.csv);
    bench_trace_free(&x.grid_ref);
    free(x.memo);
    free(x.rows);
    return 0;
}
