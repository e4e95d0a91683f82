/* The converged reference of a scene: the default integrator on a finer grid (and more
 * modes in 2D) with a much tighter tolerance. Checked against one refinement level less
 * (half the extra cells and modes, 10x the tolerance): that difference bounds the error of
 * the coarser level and so, with room to spare, of the reference. Both runs are cached in
 * OUT/cache/ref_SCENE.txt, keyed by their settings, so that reruns are cheap. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "bench.h"
#include "bench_util.h"
#include "scenes.h"

static gel_config level(const bench_scene *sc, const gel_config *base, int finest)
{
    int nm;
    gel_config c = *base;
    const bench_method *esdirk = &bench_methods(&nm)[0];
    bench_scale_cells(&c, finest ? sc->ref_cells : sc->ref_cells / 2);
    if (c.dimension == 2)
        c.grid.nx = finest ? sc->ref_nx : sc->ref_nx / 2;
    bench_with_method(&c, esdirk, finest ? sc->ref_rtol : 10 * sc->ref_rtol);
    return c;
}

static void signature(const bench_scene *sc, const gel_config *c, char *sig, size_t n)
{
    snprintf(sig, n, "# %s t_end=%.6g dt_out=%.6g cells=%d+%d nx=%d rtol=%.3g atol=%.3g", sc->name,
             c->run.t_end, sc->dt_out, c->grid.gel_cells, c->grid.sup_cells,
             c->dimension == 2 ? c->grid.nx : 1, c->solver.rtol, c->solver.atol);
}

static int run_trace(const bench_scene *sc, const gel_config *c, bench_trace *tr, double *wall)
{
    int rows = (int)llround(c->run.t_end / sc->dt_out) + 1;
    if (bench_trace_alloc(tr, rows, c->dimension == 2 ? c->grid.nx : 1, sc->dt_out) != 0)
        return -1;
    bench_run_opts o = { .cfg = c, .engine = ENGINE_CORE, .dt_out = sc->dt_out, .trace = tr };
    bench_result r;
    bench_run(&o, &r);
    *wall = r.wall;
    return r.ok ? 0 : -1;
}

static int cache_load(const char *path, const char *sig, bench_trace *tr, double *check_h,
                      double *check_cu)
{
    FILE *f = fopen(path, "r");
    char line[512];
    int rows, nx, ok = 0;
    double dt_out;
    if (!f)
        return -1;
    if (fgets(line, sizeof line, f) && !strncmp(line, sig, strlen(sig)) && line[strlen(sig)] == '\n' &&
        fscanf(f, "# check %lf %lf\n%d %d %lf", check_h, check_cu, &rows, &nx, &dt_out) == 5 &&
        bench_trace_alloc(tr, rows, nx, dt_out) == 0) {
        ok = 1;
        for (int k = 0; ok && k < rows; k++) {
            ok = fscanf(f, "%lf", &tr->bcu[k]) == 1;
            for (int j = 0; ok && j < nx; j++)
                ok = fscanf(f, "%lf", &tr->h[(size_t)k * nx + j]) == 1;
        }
        if (!ok)
            bench_trace_free(tr);
    }
    fclose(f);
    return ok ? 0 : -1;
}

static void cache_save(const char *path, const char *sig, const bench_trace *tr, double check_h,
                       double check_cu)
{
    char tmp[1200];
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    FILE *f = fopen(tmp, "w");
    if (!f)
        return;
    fprintf(f, "%s\n# check %.17g %.17g\n%d %d %.17g\n", sig, check_h, check_cu, tr->rows, tr->nx,
            tr->dt_out);
    for (int k = 0; k < tr->rows; k++) {
        fprintf(f, "%.17g", tr->bcu[k]);
        for (int j = 0; j < tr->nx; j++)
            fprintf(f, " %.17g", tr->h[(size_t)k * tr->nx + j]);
        fputc('\n', f);
    }
    if (fclose(f) == 0)
        rename(tmp, path);
}

/* Computes the reference and the check level; their difference into check_h, check_cu. */
static int compute(const bench_scene *sc, const gel_config *fine, const gel_config *coarse,
                   bench_trace *ref, double *check_h, double *check_cu)
{
    bench_trace chk;
    double w_fine, w_coarse;
    printf("%s: computing the reference (%d+%d cells, nx %d, rtol %g) ...\n", sc->name,
           fine->grid.gel_cells, fine->grid.sup_cells, fine->dimension == 2 ? fine->grid.nx : 1,
           fine->solver.rtol);
    fflush(stdout);
    if (run_trace(sc, fine, ref, &w_fine) != 0)
        return -1;
    if (run_trace(sc, coarse, &chk, &w_coarse) != 0) {
        bench_trace_free(&chk);
        return -1;
    }
    bench_errors(&chk, ref, check_h, check_cu);
    bench_trace_free(&chk);
    printf("%s: reference took %.1f s, check level %.1f s\n", sc->name, w_fine, w_coarse);
    return 0;
}

int bench_reference(const bench_settings *set, const bench_scene *sc, const gel_config *base,
                    bench_trace *ref, FILE *ref_csv)
{
    gel_config fine = level(sc, base, 1), coarse = level(sc, base, 0);
    char dir[1024], path[1100], sig[256];
    snprintf(dir, sizeof dir, "%s/cache", set->out_dir);
    mkdir(dir, 0777);
    snprintf(path, sizeof path, "%s/ref_%s.txt", dir, sc->name);
    signature(sc, &fine, sig, sizeof sig);
    double ch = NAN, cc = NAN;
    int cached = !set->fresh && cache_load(path, sig, ref, &ch, &cc) == 0;
    if (!cached) {
        if (compute(sc, &fine, &coarse, ref, &ch, &cc) != 0) {
            fprintf(stderr, "gelview-bench: %s: the reference run failed\n", sc->name);
            return -1;
        }
        cache_save(path, sig, ref, ch, cc);
    }
    printf("%s: reference %d+%d cells, nx %d, rtol %g%s; check against %d+%d cells, nx %d, "
           "rtol %g: max|dh| %.2e, max|d bound Cu| %.2e\n", sc->name, fine.grid.gel_cells,
           fine.grid.sup_cells, fine.dimension == 2 ? fine.grid.nx : 1, fine.solver.rtol,
           cached ? " (cached)" : "", coarse.grid.gel_cells, coarse.grid.sup_cells,
           coarse.dimension == 2 ? coarse.grid.nx : 1, coarse.solver.rtol, ch, cc);
    fprintf(ref_csv, "%s,%g,%d,%d,%d,%g,%d,%d,%d,%g,%.3e,%.3e\n", sc->name, fine.run.t_end,
            fine.grid.gel_cells, fine.grid.sup_cells, fine.dimension == 2 ? fine.grid.nx : 1,
            fine.solver.rtol, coarse.grid.gel_cells, coarse.grid.sup_cells,
            coarse.dimension == 2 ? coarse.grid.nx : 1, coarse.solver.rtol, ch, cc);
    fflush(ref_csv);
    return 0;
}
