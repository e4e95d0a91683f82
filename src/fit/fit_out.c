#include "fit_out.h"

#include <errno.h>
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "provenance.h"

static io_status cannot(io_error *err, const char *path)
{
    return io_fail(err, IO_EFAIL, "gelview: cannot write %s: %s", path, strerror(errno));
}

/* The text of path through a temporary name and a rename: whole or absent. */
typedef io_status (*writer)(FILE *f, const void *ctx);

static io_status write_file(const char *path, writer fn, const void *ctx, io_error *err)
{
    char tmp[PATH_MAX + 64];
    snprintf(tmp, sizeof tmp, "%.4000s.tmp%ld", path, (long)getpid());
    FILE *f = fopen(tmp, "w");
    if (!f)
        return cannot(err, path);
    io_status st = fn(f, ctx);
    if (fclose(f) != 0 || st != IO_OK || rename(tmp, path) != 0) {
        remove(tmp);
        return cannot(err, path);
    }
    return IO_OK;
}

/* ---- the fitted or best preset */

typedef struct {
    const preset *p;
    const char *title;
} preset_text;

static io_status put_preset(FILE *f, const void *ctx)
{
    const preset_text *t = ctx;
    return preset_write(f, &t->p->cfg, t->title) == 0 ? IO_OK : IO_EFAIL;
}

static io_status write_preset(const char *path, const fit_spec *s, const double *x,
                              const char *what, io_error *err)
{
    preset *p = malloc(sizeof *p);
    if (!p)
        return io_fail(err, IO_EFAIL, "gelview: out of memory");
    io_status st = fit_spec_preset(s, x, p, err);
    char title[PATH_MAX + 64];
    snprintf(title, sizeof title, "gelview preset: %s by %s", what, s->path);
    preset_text t = { p, title };
    if (st == IO_OK)
        st = write_file(path, put_preset, &t, err);
    free(p);
    return st;
}

/* ---- RESULT.json */

static json_t *provenance(const fit_out_names *o, const fit_spec *s, const double *x,
                          const char *const (*outs)[2], int n_outs)
{
    preset *p = malloc(sizeof *p);
    io_error err;
    char **argv = malloc(((size_t)o->argc + 1) * sizeof *argv);
    json_t *j = NULL;
    if (p && argv && fit_spec_preset(s, x, p, &err) == IO_OK) {
        argv[0] = "gelview";
        memcpy(argv + 1, o->argv, (size_t)o->argc * sizeof *argv);
        prov_info info = { .version = GELVIEW_VERSION, .argc = o->argc + 1, .argv = argv,
                           .preset_file = s->preset_path, .outputs = (const char *(*)[2])outs,
                           .n_outputs = n_outs };
        char *rec = provenance_record(&info, p, &err);
        j = rec ? json_loads(rec, 0, NULL) : NULL;
        free(rec);
    }
    free(p);
    free(argv);
    return j ? j : json_null();
}

static io_status put_json(FILE *f, const void *ctx)
{
    return json_dumpf((const json_t *)ctx, f, JSON_INDENT(2) | JSON_REAL_PRECISION(17)) == 0 &&
                   fputc('\n', f) != EOF ? IO_OK : IO_EFAIL;
}

/* A number, or null where it is not finite (jansson refuses NaN). */
static json_t *jnum(double v) { return isfinite(v) ? json_real(v) : json_null(); }

static json_t *parameters(const fit_spec *s, const fit_result *r)
{
    json_t *p = json_object();
    for (int k = 0; k < s->n_free; k++) {
        json_t *e = json_pack("{s:o, s:o, s:[o, o], s:s, s:b}", "value", jnum(r->x[k]),
                              "stderr", jnum(r->stderr_[k]), "ci95", jnum(r->ci95[k][0]),
                              jnum(r->ci95[k][1]), "unit", s->free[k].d->unit, "identifiable",
                              !r->unidentifiable[k]);
        if (r->unidentifiable[k])
            json_object_set_new(e, "why_not_identifiable", json_string(r->why[k]));
        json_object_set_new(p, s->free[k].d->key, e);
    }
    return p;
}

static json_t *correlation(const fit_spec *s, const fit_result *r)
{
    json_t *keys = json_array(), *m = json_array();
    for (int a = 0; a < s->n_free; a++) {
        json_t *row = json_array();
        json_array_append_new(keys, json_string(s->free[a].d->key));
        for (int b = 0; b < s->n_free; b++)
            json_array_append_new(row, jnum(r->corr[a][b]));
        json_array_append_new(m, row);
    }
    return json_pack("{s:o, s:o}", "keys", keys, "matrix", m);
}

/* ---- the residuals and the chart */

typedef struct {
    const fit_data *d;
    const fit_result *r;
    const char *csv, *png;
} fit_table;

static const char *const SERIES[FIT_SERIES] = { "h", "bound_cu" };

static io_status put_residuals(FILE *f, const void *ctx)
{
    const fit_table *t = ctx;
    fputs("t", f);
    for (int s = 0; s < FIT_SERIES; s++)
        if (t->d->have[s])
            fprintf(f, ",%s,%s_fit,%s_residual,sigma_%s", SERIES[s], SERIES[s], SERIES[s],
                    SERIES[s]);
    fputc('\n', f);
    for (long i = 0; i < t->d->n; i++) {
        fprintf(f, "%.10g", t->d->t[i]);
        for (int s = 0; s < FIT_SERIES; s++)
            if (t->d->have[s])
                fprintf(f, ",%.10g,%.10g,%.6g,%.6g", t->d->y[s][i], t->r->model[s][i],
                        t->r->residual[s][i], t->d->sigma[s][i]);
        fputc('\n', f);
    }
    return ferror(f) ? IO_EFAIL : IO_OK;
}

static const char *base_name(const char *path)
{
    const char *s = strrchr(path, '/');
    return s ? s + 1 : path;
}

/* Data and fit over t above, the residuals below, per series. */
static io_status put_chart(FILE *f, const void *ctx)
{
    const fit_table *t = ctx;
    int rows = t->d->have[FIT_H] + t->d->have[FIT_BOUND_CU];
    fprintf(f, "# gnuplot %s: the data, the fit and the residuals of %s\n"
            "set terminal pngcairo noenhanced size 900,%d\nset output '%s'\nset datafile separator ','\n"
            "set key autotitle columnhead\nset multiplot layout %d,1\n", base_name(t->png),
            base_name(t->csv), 300 * rows * 2, base_name(t->png), 2 * rows);
    int col = 2;
    for (int s = 0; s < FIT_SERIES; s++) {
        if (!t->d->have[s])
            continue;
        fprintf(f, "set xlabel 't / tau'\nset ylabel '%s'\nplot '%s' using 1:%d with points pt 7 "
                "ps 0.4 title 'data', '' using 1:%d with lines lw 2 title 'fit'\n", SERIES[s],
                base_name(t->csv), col, col + 1);
        fprintf(f, "set ylabel '%s residual'\nplot '%s' using 1:%d with impulses title "
                "'data - fit', 0 with lines notitle\n", SERIES[s], base_name(t->csv), col + 2);
        col += 4;
    }
    fputs("unset multiplot\n", f);
    return ferror(f) ? IO_EFAIL : IO_OK;
}

io_status fit_write_fit(const fit_out_names *o, const fit_spec *s, const fit_data *d,
                        const fit_result *r, io_error *err)
{
    char json[PATH_MAX + 16], pre[PATH_MAX + 16], csv[PATH_MAX + 32], gp[PATH_MAX + 16],
         png[PATH_MAX + 16];
    snprintf(json, sizeof json, "%s.json", o->stem);
    snprintf(pre, sizeof pre, "%s.preset", o->stem);
    snprintf(csv, sizeof csv, "%s.residuals.csv", o->stem);
    snprintf(gp, sizeof gp, "%s.gp", o->stem);
    snprintf(png, sizeof png, "%s.png", o->stem);
    const char *const outs[][2] = { { "result", json }, { "preset", pre }, { "residuals", csv },
                                    { "chart", gp } };
    fit_table t = { d, r, csv, png };
    json_t *root = json_pack("{s:s, s:s, s:s, s:o, s:o, s:I, s:I, s:I, s:o, s:b, s:s, s:s, s:s, "
                             "s:s}", "format", "gelview fit 1", "fit_file", s->path, "data",
                             s->data_path, "parameters", parameters(s, r), "chi2", jnum(r->chi2),
                             "dof", (json_int_t)r->dof, "evaluations",
                             (json_int_t)r->evaluations, "jacobians", (json_int_t)r->jacobians,
                             "correlation", correlation(s, r), "converged", r->converged,
                             "message", r->message, "fitted_preset", pre, "residuals", csv,
                             "chart", gp);
    json_object_set_new(root, "provenance", provenance(o, s, r->x, outs, 4));
    io_status st = write_preset(pre, s, r->x, "fitted", err);
    if (st == IO_OK)
        st = write_file(csv, put_residuals, &t, err);
    if (st == IO_OK)
        st = write_file(gp, put_chart, &t, err);
    if (st == IO_OK)
        st = write_file(json, put_json, root, err);
    json_decref(root);
    return st;
}

static json_t *best(const fit_spec *s, const opt_result *r)
{
    json_t *b = json_object();
    for (int k = 0; k < s->n_free && r->found; k++)
        json_object_set_new(b, s->free[k].d->key, json_real(r->x[k]));
    return b;
}

static json_t *constraints(const fit_spec *s, const opt_result *r)
{
    json_t *a = json_array();
    for (int k = 0; k < s->n_constraints; k++) {
        const fit_target *c = &s->constraint[k];
        json_t *e = json_pack("{s:s, s:s, s:f, s:b}", "path", c->path, "op",
                              c->sense > 0 ? ">=" : "<=", "bound", c->bound, "holds",
                              r->holds[k]);
        if (r->found)
            json_object_set_new(e, "value", jnum(r->constraint[k]));
        json_array_append_new(a, e);
    }
    return a;
}

io_status fit_write_optimum(const fit_out_names *o, const fit_spec *s, const opt_result *r,
                            io_error *err)
{
    char json[PATH_MAX + 16], pre[PATH_MAX + 16], hist[PATH_MAX + 32];
    snprintf(json, sizeof json, "%s.json", o->stem);
    snprintf(pre, sizeof pre, "%s.preset", o->stem);
    snprintf(hist, sizeof hist, "%s.history.csv", o->stem);
    const char *const outs[][2] = { { "result", json }, { "preset", pre }, { "history", hist } };
    json_t *root = json_pack("{s:s, s:s, s:o, s:s, s:s, s:o, s:I, s:I, s:f, s:s, s:s, s:b}",
                             "format", "gelview optimize 1", "optimize_file", s->path, "best",
                             best(s, r), "objective_path", s->objective.path, "sense",
                             s->objective.sense > 0 ? "max" : "min", "constraints",
                             constraints(s, r), "evaluations", (json_int_t)r->evaluations,
                             "failed_evaluations", (json_int_t)r->failed, "seconds", r->seconds,
                             "stopped", r->stopped, "history", hist, "found", r->found);
    json_object_set_new(root, "objective", r->found ? jnum(r->objective) : json_null());
    io_status st = IO_OK;
    if (r->found) {
        json_object_set_new(root, "best_preset", json_string(pre));
        json_object_set_new(root, "provenance", provenance(o, s, r->x, outs, 3));
        st = write_preset(pre, s, r->x, "the best point", err);
    }
    if (st == IO_OK)
        st = write_file(json, put_json, root, err);
    json_decref(root);
    return st;
}
