/* gelview-bench: work-precision, convergence and stability of the integrators on the
 * paper's four scenes; CSVs and a summary, then the charts with gnuplot.
 *
 *     gelview-bench [--out DIR] [--quick] [--scene NAME] [--fresh] [--charts-only]
 *
 * DIR (default media/bench) gets SCENE.csv, stability.csv, reference.csv, orders.csv, the
 * PNG charts and cache/ (the converged references). */
#include <errno.h>
#include <math.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "bench.h"
#include "bench_util.h"
#include "preset.h"
#include "scenes.h"

extern char **environ;

#define L(...) { sizeof((double[]){ __VA_ARGS__ }) / sizeof(double), { __VA_ARGS__ } }
#define NONE { 0, { 0 } }

/* Full sweeps: about 15 minutes on 2 cores. The 1D wall limit leaves room for Strang's
 * 200000-step stability probes on the weak acid (about 50 s idle; 60 s timed out under load). The 2D runs stop after the burst (strong acid:
 * peak at t = 0.3, relaxed by t = 1) or just after the acid replacement (weak acid, event at
 * 8.4): a 2D step costs ~0.15-0.2 s at nx = 128-176, and these windows hold the features
 * that decide the step size. */
static const bench_scene FULL[] = {
    { "strong_acid_1d", 12, 0.01, 0, L(1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7),
      L(0.04, 0.02, 0.01, 0.005, 0.0025, 0.00125), L(16, 32, 64, 128), NONE, 1e-7,
      8, 1, 1e-9, 5, 180, 0, 200000, 2.56, NULL, 0 },
    /* the same column at finite strain, beside it on its chart */
    { "strong_acid_1d_finite", 12, 0.01, 0, L(1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7), NONE,
      L(16, 32, 64, 128), NONE, 1e-7, 8, 1, 1e-9, 5, 180, 0, 0, 0, "strong_acid_1d", 1 },
    { "weak_acid_1d", 24, 0.01, 0, L(1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7),
      L(0.04, 0.02, 0.01, 0.005, 0.0025, 0.00125), L(16, 32, 64, 128), NONE, 1e-7,
      8, 1, 1e-9, 5, 180, 0, 200000, 2.56, NULL, 0 },
    { "strong_acid", 1, 0.02, 176, L(1e-2, 1e-3, 1e-4, 1e-5), L(0.04, 0.02, 0.01), NONE,
      L(16, 32, 88, 176), 1e-5, 2, 352, 1e-6, 3, 120, 32, 200, 0.512, NULL, 0 },
    { "weak_acid", 10, 0.1, 128, L(1e-2, 1e-3, 1e-4, 1e-5), L(0.2, 0.1), NONE,
      L(16, 32, 64, 128), 1e-5, 2, 256, 1e-6, 3, 120, 32, 200, 2.048, NULL, 0 },
};

/* --quick (the meson test): every code path once, on small problems, in seconds. */
static const bench_scene QUICK[] = {
    { "strong_acid_1d", 1, 0.01, 0, L(1e-3, 1e-4), L(0.02, 0.01), L(18, 36), NONE, 1e-6,
      2, 1, 1e-7, 1, 20, 0, 2000, 0.016, NULL, 0 },
    { "strong_acid_1d_finite", 1, 0.01, 0, L(1e-3, 1e-4), NONE, L(18, 36), NONE, 1e-6,
      2, 1, 1e-7, 1, 20, 0, 0, 0, "strong_acid_1d", 1 },
    { "weak_acid_1d", 9, 0.01, 0, L(1e-3), L(0.04), L(18), NONE, 1e-6,
      2, 1, 1e-7, 1, 20, 0, 2000, 0.016, NULL, 0 },
    { "strong_acid", 0.1, 0.02, 16, L(1e-3), L(0.02), NONE, L(8, 16), 1e-4,
      2, 32, 1e-5, 1, 20, 16, 10, 0.004, NULL, 0 },
    { "weak_acid", 0.2, 0.1, 16, L(1e-3), L(0.1), NONE, L(8), 1e-4,
      2, 16, 1e-5, 1, 20, 8, 4, 0.004, NULL, 0 },
};
enum { N_SCENES = sizeof FULL / sizeof FULL[0] };

static int load_scene(const bench_settings *set, const bench_scene *sc, gel_config *cfg)
{
    char path[1024];
    preset_error err;
    snprintf(path, sizeof path, "%s/%s", set->preset_dir, sc->preset ? sc->preset : sc->name);
    if (preset_config_load(path, cfg, &err) != IO_OK) {
        fprintf(stderr, "gelview-bench: %s\n", err.msg);
        return -1;
    }
    if (sc->finite)
        cfg->model.mechanics = GEL_MECH_FINITE;
    cfg->run.t_end = sc->t_end;
    if (sc->nx > 0)
        cfg->grid.nx = sc->nx;
    cfg->run.output_dt = sc->dt_out;
    return 0;
}

static int run_scene(const bench_settings *set, const bench_scene *sc, FILE *ref_csv,
                     FILE *stab_csv, FILE *orders)
{
    gel_config base;
    bench_trace ref;
    double t0 = bench_seconds();
    if (load_scene(set, sc, &base) != 0 || bench_reference(set, sc, &base, &ref, ref_csv) != 0)
        return -1;
    int rc = bench_sweep_scene(set, sc, &base, &ref, orders);
    bench_trace_free(&ref);
    if (rc == 0 && !sc->finite)
        bench_stability(set, sc, &base, stab_csv);
    printf("%s: done in %.0f s\n\n", sc->name, bench_seconds() - t0);
    return rc;
}

/* ---- the charts */

static const char *find_gnuplot(char *buf, size_t n)
{
    const char *path = getenv("PATH");
    while (path && *path) {
        size_t len = strcspn(path, ":");
        snprintf(buf, n, "%.*s/gnuplot", (int)len, path);
        if (access(buf, X_OK) == 0)
            return buf;
        path += len + (path[len] == ':');
    }
    return NULL;
}

static int gnuplot(const char *exe, const char *vars, const char *script)
{
    char *argv[] = { (char *)exe, "-e", (char *)vars, (char *)script, NULL };
    pid_t pid;
    int status;
    if (posix_spawn(&pid, exe, NULL, NULL, argv, environ) != 0 || waitpid(pid, &status, 0) < 0)
        return -1;
    return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? 0 : -1;
}

/* "o_SCENE_SWEEP_METHOD=ORDER;" for every fitted order, for the legends. */
static void order_vars(const char *dir, char *buf, size_t n)
{
    char path[1100], line[256], scene[64], sweep[16], method[64];
    double p;
    snprintf(path, sizeof path, "%s/orders.csv", dir);
    FILE *f = fopen(path, "r");
    buf[0] = 0;
    while (f && fgets(line, sizeof line, f))
        if (sscanf(line, "%63[^,],%15[^,],%63[^,],%lf", scene, sweep, method, &p) == 4 && isfinite(p))
            snprintf(buf + strlen(buf), n - strlen(buf), "o_%s_%s_%s=%.2f;", scene, sweep, method, p);
    if (f)
        fclose(f);
}

static void method_names(int dimension, int adaptive_or_fixed, char *buf, size_t n)
{
    int nm;
    const bench_method *ms = bench_methods(&nm);
    buf[0] = 0;
    for (int i = 0; i < nm; i++)
        if (bench_method_available(&ms[i], dimension) && (adaptive_or_fixed ? ms[i].fixed : 1))
            snprintf(buf + strlen(buf), n - strlen(buf), "%s%s", buf[0] ? " " : "", ms[i].name);
}

static int charts(const bench_settings *set)
{
    char exe[1024];
    if (!find_gnuplot(exe, sizeof exe)) {
        printf("gnuplot not found (apt-get install gnuplot-nox): CSVs written, no charts\n");
        return 0;
    }
    static const char *const scripts[] = { "work_precision.gp", "convergence.gp", "stability.gp" };
    static char vars[8192], orders[4096], m1[512], m2[512], mf[512];
    order_vars(set->out_dir, orders, sizeof orders);
    method_names(1, 0, m1, sizeof m1);
    method_names(2, 0, m2, sizeof m2);
    method_names(1, 1, mf, sizeof mf);
    snprintf(vars, sizeof vars, "dir='%s'; methods1='%s'; methods2='%s'; fixed='%s'; %s",
             set->out_dir, m1, m2, mf, orders);
    int rc = 0;
    for (size_t i = 0; i < sizeof scripts / sizeof scripts[0]; i++) {
        char script[1100];
        snprintf(script, sizeof script, "%s/%s", set->gp_dir, scripts[i]);
        if (gnuplot(exe, vars, script) != 0) {
            fprintf(stderr, "gelview-bench: gnuplot failed on %s\n", script);
            rc = -1;
        }
    }
    printf("charts: %s/*.png\n", set->out_dir);
    return rc;
}

/* ---- the command */

static const char USAGE[] =
    "usage: gelview-bench [--out DIR] [--quick] [--scene NAME] [--fresh] [--charts-only]\n"
    "  --out DIR     where the CSVs, charts and cached references go (default media/bench)\n"
    "  --quick       tiny sweeps, one timed run each (a smoke test, not a measurement)\n"
    "  --scene NAME  only this scene (strong_acid_1d, strong_acid_1d_finite, weak_acid_1d,\n"
    "                strong_acid, weak_acid)\n"
    "  --fresh       recompute the cached converged references\n"
    "  --charts-only redraw the charts from the CSVs in DIR\n";

static int parse(int argc, char **argv, bench_settings *set)
{
    *set = (bench_settings){ .out_dir = "media/bench", .preset_dir = BENCH_PRESET_DIR,
                             .gp_dir = BENCH_GP_DIR };
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--out") && i + 1 < argc)
            set->out_dir = argv[++i];
        else if (!strcmp(argv[i], "--scene") && i + 1 < argc)
            set->only_scene = argv[++i];
        else if (!strcmp(argv[i], "--quick"))
            set->quick = 1;
        else if (!strcmp(argv[i], "--fresh"))
            set->fresh = 1;
        else if (!strcmp(argv[i], "--charts-only"))
            set->charts_only = 1;
        else
            return -1;
    }
    return 0;
}

static int open_tables(const char *dir, const char *scene, FILE **ref, FILE **stab,
                       FILE **orders)
{
    *ref = *stab = *orders = NULL;
    if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "gelview-bench: cannot create %s: %s\n", dir, strerror(errno));
        return -1;
    }
    return bench_open_out(dir, "reference.csv", ref,
                          "scene,t_end,gel_cells,sup_cells,nx,rtol,check_gel_cells,"
                          "check_sup_cells,check_nx,check_rtol,check_err_h,check_err_bound_cu",
                          scene) ||
           bench_open_out(dir, "stability.csv", stab,
                          "scene,method,gel_cells,nx,probe_steps,dt_first,largest_stable_dt,"
                          "failed_dt,failure,t_fail,pred_diffusion,pred_reaction", scene) ||
           bench_open_out(dir, "orders.csv", orders, "scene,sweep,method,order,points", scene);
}

static void print_summary(FILE *f)
{
    char line[512];
    if (!f)
        return;
    printf("Summary (max |dh| and bound copper against the converged reference; CPU and wall "
           "time: medians of the timed runs; cheapest by CPU time)\n");
    bench_summary_header(stdout);
    rewind(f);
    while (fgets(line, sizeof line, f))
        fputs(line, stdout);
    fclose(f);
    putchar('\n');
}

int main(int argc, char **argv)
{
    bench_settings set;
    if (parse(argc, argv, &set) != 0) {
        fputs(USAGE, stderr);
        return 2;
    }
    set.argc = argc;
    set.argv = argv;
    if (set.charts_only)
        return charts(&set) == 0 ? 0 : 1;
    FILE *ref, *stab, *orders;
    double t0 = bench_seconds();
    set.summary = tmpfile();
    int rc = open_tables(set.out_dir, set.only_scene, &ref, &stab, &orders), found = 0;
    printf("gelview-bench: %s run, CVODE %s, solver.method %s\n", set.quick ? "quick" : "full",
           bench_have_cvode() ? "on" : "not built", gel_param_find("solver.method") ? "present" :
           "absent (only esdirk32)");
    for (int i = 0; rc == 0 && i < N_SCENES; i++) {
        const bench_scene *sc = set.quick ? &QUICK[i] : &FULL[i];
        if (set.only_scene && strcmp(set.only_scene, sc->name))
            continue;
        found = 1;
        rc = run_scene(&set, sc, ref, stab, orders);
    }
    FILE *files[] = { ref, stab, orders };
    for (int i = 0; i < 3; i++)
        if (files[i])
            fclose(files[i]);
    if (rc == 0 && !found) {
        fprintf(stderr, "gelview-bench: no scene %s\n%s", set.only_scene, USAGE);
        return 2;
    }
    print_summary(set.summary);
    if (rc == 0)
        rc = charts(&set);
    printf("gelview-bench: %.0f s in all\n", bench_seconds() - t0);
    return rc == 0 ? 0 : 1;
}
