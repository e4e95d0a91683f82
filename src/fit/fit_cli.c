#include "fit_cli.h"

#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fit_out.h"
#include "gel_clock.h"

typedef struct {
    int optimize, threads, quiet;
    const char *file, *output;
} fit_cli;

static void print_help(FILE *f, const char *cmd)
{
    fprintf(f, "Usage: gelview %s [-o RESULT.json] [--threads N] [--quiet] %s\n\n", cmd,
            strcmp(cmd, "fit") == 0 ? "FITFILE" : "OPTFILE");
    fputs(strcmp(cmd, "fit") == 0
          ? "Fits the [free] preset keys to a measured curve (weighted least squares by\n"
            "Levenberg-Marquardt, bounds honoured) and writes RESULT.json (values, standard\n"
            "errors, 95 % intervals, correlations, identifiability), RESULT.preset (the\n"
            "fitted preset), RESULT.residuals.csv and RESULT.gp (gnuplot: data, fit,\n"
            "residuals). docs/fit.md has the file format.\n"
          : "Maximizes or minimizes a --summary quantity over the [free] preset keys under\n"
            "[constraints] (NLopt: DIRECT-L, then COBYLA) and writes RESULT.json (the best\n"
            "point, objective, constraints, evaluations), RESULT.preset (the best preset) and\n"
            "RESULT.history.csv (every evaluation). docs/fit.md has the file format.\n", f);
    fputs("\nOptions:\n"
          "  -o, --output FILE  RESULT.json (default: the file's name with .json, here)\n"
          "  -j, --threads N    runs at once for a fit's Jacobian (default: every core)\n"
          "  -q, --quiet        no progress on stderr\n"
          "  -h, --help         print this help and exit\n", f);
}

static int parse(int argc, char **argv, fit_cli *c)
{
    static const struct option LONG_OPTIONS[] = {
        { "output", required_argument, NULL, 'o' }, { "threads", required_argument, NULL, 'j' },
        { "quiet", no_argument, NULL, 'q' },        { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 },
    };
    int ch;
    optind = 1;
    while ((ch = getopt_long(argc, argv, "o:j:qh", LONG_OPTIONS, NULL)) != -1) {
        char *end;
        switch (ch) {
        case 'o': c->output = optarg; break;
        case 'q': c->quiet = 1; break;
        case 'h': print_help(stdout, argv[0]); return 0;
        case 'j':
            c->threads = (int)strtol(optarg, &end, 10);
            if (*end || c->threads < 1 || c->threads > 64) {
                fprintf(stderr, "gelview: %s: --threads %s: expected 1 to 64\n", argv[0], optarg);
                return 2;
            }
            break;
        default: return 2;
        }
    }
    if (optind != argc - 1) {
        fprintf(stderr, "gelview: %s: expected one %s (see gelview %s --help)\n", argv[0],
                c->optimize ? "OPTFILE" : "FITFILE", argv[0]);
        return 2;
    }
    c->file = argv[optind];
    return -1;
}

/* RESULT without .json: -o's, else the file's name here. */
static void stem_of(const fit_cli *c, char *stem, size_t size)
{
    const char *name = c->output;
    if (!name) {
        const char *slash = strrchr(c->file, '/');
        name = slash ? slash + 1 : c->file;
    }
    snprintf(stem, size, "%s", name);
    char *dot = strrchr(stem, '.'), *slash = strrchr(stem, '/');
    if (dot && (!slash || dot > slash) && dot != stem)
        *dot = '\0';
}

static int status_of(io_status st, const io_error *err)
{
    if (st == IO_OK)
        return 0;
    fprintf(stderr, "%s\n", err->msg);
    return st == IO_EINPUT ? 2 : 1;
}

/* Every data time within the run. */
static io_status check_times(const fit_spec *s, const fit_data *d, io_error *err)
{
    double t_end = s->base.cfg.run.t_end;
    for (long i = 0; i < d->n; i++)
        if (d->t[i] > t_end)
            return io_fail(err, IO_EINPUT, "%s:%ld: t = %g is after run.t_end = %g (set it in "
                           "[set])", s->data_path, d->line[i], d->t[i], t_end);
    return IO_OK;
}

static void report_fit(const fit_spec *s, const fit_result *r, double wall)
{
    fprintf(stderr, "fit: %s after %ld runs (%ld Jacobians), %.2f s: chi2 = %.6g, dof = %ld\n",
            r->converged ? "converged" : "not converged", r->evaluations, r->jacobians, wall,
            r->chi2, r->dof);
    for (int k = 0; k < s->n_free; k++) {
        fprintf(stderr, "fit: %s = %.8g +- %.3g (95 %%: %.8g .. %.8g)\n", s->free[k].d->key,
                r->x[k], r->stderr_[k], r->ci95[k][0], r->ci95[k][1]);
        if (r->unidentifiable[k])
            fprintf(stderr, "fit: warning: the data cannot pin %s: %s\n", s->free[k].d->key,
                    r->why[k]);
    }
}

static int run_fit(const fit_cli *c, const fit_out_names *names, fit_spec *s)
{
    io_error err;
    fit_data d;
    fit_result r;
    io_status st = fit_data_load(&d, s->data_path, &err);
    if (st == IO_OK)
        st = check_times(s, &d, &err);
    if (st != IO_OK) {
        fit_data_free(&d);
        return status_of(st, &err);
    }
    fit_opts o = { .threads = c->threads, .progress = c->quiet ? NULL : stderr };
    double t0 = gel_clock();
    st = fit_least_squares(s, &d, &o, &r, &err);
    if (st == IO_OK && !c->quiet)
        report_fit(s, &r, gel_clock() - t0);
    if (st == IO_OK)
        st = fit_write_fit(names, s, &d, &r, &err);
    fit_result_free(&r);
    fit_data_free(&d);
    return status_of(st, &err);
}

static void report_opt(const fit_spec *s, const opt_result *r)
{
    if (!r->found) {
        fprintf(stderr, "optimize: no feasible point in %ld runs (%ld failed): %s\n",
                r->evaluations, r->failed, r->stopped);
        return;
    }
    fprintf(stderr, "optimize: %s %s = %.8g after %ld runs (%ld failed), %.1f s; %s\n",
            s->objective.sense > 0 ? "max" : "min", s->objective.path, r->objective,
            r->evaluations, r->failed, r->seconds, r->stopped);
    for (int k = 0; k < s->n_free; k++)
        fprintf(stderr, "optimize: %s = %.8g\n", s->free[k].d->key, r->x[k]);
    for (int k = 0; k < s->n_constraints; k++)
        fprintf(stderr, "optimize: %s = %.6g (%s %g: %s)\n", s->constraint[k].path,
                r->constraint[k], s->constraint[k].sense > 0 ? ">=" : "<=",
                s->constraint[k].bound, r->holds[k] ? "holds" : "violated");
}

static void history_header(FILE *h, const fit_spec *s)
{
    fputs("evaluation,stage", h);
    for (int k = 0; k < s->n_free; k++)
        fprintf(h, ",%s", s->free[k].d->key);
    fprintf(h, ",%s", s->objective.path);
    for (int k = 0; k < s->n_constraints; k++)
        fprintf(h, ",%s", s->constraint[k].path);
    fputs(",status,reason\n", h);
}

static int run_optimize(const fit_cli *c, const fit_out_names *names, const fit_spec *s)
{
    io_error err;
    opt_result r = { 0 };
    char hist[PATH_MAX + 32];
    snprintf(hist, sizeof hist, "%s.history.csv", names->stem);
    if (!(r.history = fopen(hist, "w"))) {
        fprintf(stderr, "gelview: cannot write %s\n", hist);
        return 1;
    }
    history_header(r.history, s);
    opt_opts o = { .progress = c->quiet ? NULL : stderr };
    io_status st = fit_optimize(s, &o, &r, &err);
    if (fclose(r.history) != 0 && st == IO_OK)
        st = io_fail(&err, IO_EFAIL, "gelview: cannot write %s", hist);
    if (st == IO_OK && !c->quiet)
        report_opt(s, &r);
    if (st == IO_OK)
        st = fit_write_optimum(names, s, &r, &err);
    return st == IO_OK && !r.found ? 1 : status_of(st, &err);
}

int fit_cli_main(int argc, char **argv)
{
    fit_cli c = { .optimize = strcmp(argv[0], "optimize") == 0 };
    int rc = parse(argc, argv, &c);
    if (rc >= 0)
        return rc;
    fit_spec *s = malloc(sizeof *s);
    io_error err;
    if (!s) {
        fputs("gelview: out of memory\n", stderr);
        return 1;
    }
    io_status st = fit_spec_load(s, c.file, c.optimize, &err);
    if (st != IO_OK) {
        free(s);
        return status_of(st, &err);
    }
    fit_out_names names = { .argc = argc, .argv = argv };
    stem_of(&c, names.stem, sizeof names.stem);
    rc = c.optimize ? run_optimize(&c, &names, s) : run_fit(&c, &names, s);
    free(s);
    return rc;
}
