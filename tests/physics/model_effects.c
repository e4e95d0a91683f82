/* What each term of the model does to a scene (README "The model each scene needs"; not a
 * pass/fail test). For each scene it runs the full model and variants that drop or change
 * one term, and prints a Markdown table: max |dh| over the whole interface h(x, t) (every
 * output row, at the x points both runs share) and the median CPU and wall time of RUNS
 * paired repetitions (each repetition runs the reference and every variant back to back).
 *
 * usage: model_effects PRESET_DIR [SCENE[:T_END]...]   (scenes: strong_acid, weak_acid,
 * strong_acid_1d, weak_acid_1d; default all four, strong_acid over t <= 3 and the others
 * over their whole run). SCENE:T_END runs only the model options (a) and (f) of a film,
 * over t <= T_END. Run with OMP_NUM_THREADS=1. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_util.h"
#include "gel1d.h"
#include "gel2d.h"
#include "grid1d.h"
#include "preset.h"

enum { RUNS = 3, MAX_VARIANTS = 12 };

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
    gel1d *col = NULL;
    gel2d *film = NULL;
    double w0 = bench_seconds(), c0 = cpu_seconds();
    if (!r.h || (cfg->dimension == 2 ? gel2d_create(cfg, &film, &err) : gel1d_create(cfg, &col, &err)))
        die("create", &err);
    for (int k = 0; k < r.rows; k++) {
        double t = (k + 1) * cfg->run.output_dt;
        gel_outputs o;
        if (film ? gel2d_advance(film, t, &err) : gel1d_advance(col, t, &err))
            die("advance", &err);
        if (film) {
            gel2d_height_profile(film, r.h + (size_t)k * r.nx);
        } else {
            gel1d_outputs_get(col, &o);
            r.h[k] = o.h;
        }
    }
    r.cpu = cpu_seconds() - c0;
    r.wall = bench_seconds() - w0;
    r.steps = film ? gel2d_stats(film)->steps : gel1d_stats(col)->steps;
    gel2d_free(&film);
    gel1d_free(&col);
    return r;
}

/* max |h_a - h_b| over the rows and the x points both grids have (a column matches every x). */
static double max_dh(const record *a, const record *b)
{
    if (a->nx > b->nx)
        return max_dh(b, a);
    int stride = a->nx == 1 ? 0 : b->nx / a->nx, n = a->nx == 1 ? b->nx : a->nx;
    double worst = 0;
    for (int k = 0; k < a->rows && k < b->rows; k++)
        for (int j = 0; j < n; j++) {
            double ha = a->h[(size_t)k * a->nx + (a->nx == 1 ? 0 : j)];
            double hb = b->h[(size_t)k * b->nx + (a->nx == 1 ? j : j * stride)];
            worst = fmax(worst, fabs(ha - hb));
        }
    return worst;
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
    record first[MAX_VARIANTS];
    double cpu[MAX_VARIANTS][RUNS], wall[MAX_VARIANTS][RUNS], load0 = loadavg();
    for (int r = 0; r < RUNS; r++)
        for (int i = 0; i < n; i++) {
            record x = run(&v[i].cfg, t_end);
            cpu[i][r] = x.cpu;
            wall[i][r] = x.wall;
            if (r == 0)
                first[i] = x;
            else
                free(x.h);
        }
    printf("\n%s, t <= %g, rtol %g, %d runs each (load average %.1f -> %.1f)\n\n", name, t_end,
           base.solver.rtol, RUNS, load0, loadavg());
    printf("| term | compared with | max abs dh | CPU s | wall s | CPU ratio | steps |\n");
    printf("|---|---|---|---|---|---|---|\n");
    for (int i = 0; i < n; i++) {
        double ratio[RUNS];
        for (int r = 0; r < RUNS; r++)
            ratio[r] = cpu[i][r] / cpu[v[i].ref][r];
        double dh = i ? max_dh(&first[i], &first[v[i].ref]) : 0;
        printf("| %s | %s | %.2g | %.3g | %.3g | %.2f | %ld |\n", v[i].name, i ? v[v[i].ref].name : "-",
               dh, bench_median(cpu[i], RUNS), bench_median(wall[i], RUNS), bench_median(ratio, RUNS),
               first[i].steps);
    }
    for (int i = 0; i < n; i++)
        free(first[i].h);
}

int main(int argc, char **argv)
{
    static const char *all[] = { "strong_acid_1d", "weak_acid_1d", "weak_acid", "strong_acid" };
    if (argc < 2) {
        fprintf(stderr, "usage: model_effects PRESET_DIR [SCENE...]\n");
        return 2;
    }
    int ns = argc > 2 ? argc - 2 : 4;
    for (int i = 0; i < ns; i++) {
        scene(argv[1], argc > 2 ? argv[2 + i] : all[i]);
        fflush(stdout);
    }
    return 0;
}
