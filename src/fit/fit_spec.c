#include "fit_spec.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "preset_sets.h"
#include "shipped_presets.h"
#include "summary.h"

enum { VALUE_MAX = 200 };

/* What the reader collects before the base preset can be loaded. */
typedef struct {
    fit_spec *s;
    const char *head;                 /* "fit" or "optimize" */
    char preset_origin[PRESET_ORIGIN_MAX], data_origin[PRESET_ORIGIN_MAX];
    char preset_value[VALUE_MAX];
    preset_sets sets;
    char free_value[FIT_MAX_FREE][VALUE_MAX];
} reading;

/* text trimmed of blanks into buf */
static const char *trim(const char *text, char *buf, size_t size)
{
    while (isspace((unsigned char)*text))
        text++;
    size_t n = strlen(text);
    while (n > 0 && isspace((unsigned char)text[n - 1]))
        n--;
    snprintf(buf, size, "%.*s", (int)n, text);
    return buf;
}

static io_status number(const char *text, double *v, const char *origin, const char *what,
                        io_error *err)
{
    char buf[VALUE_MAX];
    preset_error perr;
    if (preset_parse_number(trim(text, buf, sizeof buf), v, &perr) != IO_OK)
        return io_fail(err, IO_EINPUT, "%s: %s: %s", origin, what, perr.msg);
    return IO_OK;
}

static int key_taken(const reading *r, const gel_param_desc *d)
{
    if (preset_sets_has(&r->sets, d))
        return 1;
    for (int i = 0; i < r->s->n_free; i++)
        if (r->s->free[i].d == d)
            return 1;
    return 0;
}

static io_status table_key(const reading *r, const char *name, const char *origin,
                           const gel_param_desc **d, io_error *err)
{
    if (preset_find_key(name, origin, d, err) != IO_OK)
        return IO_EINPUT;
    if (key_taken(r, *d))
        return io_fail(err, IO_EINPUT, "%s: %s is set twice", origin, name);
    return IO_OK;
}

static io_status on_set(reading *r, const char *name, const char *value, const char *origin,
                        io_error *err)
{
    const gel_param_desc *d;
    if (table_key(r, name, origin, &d, err) != IO_OK)
        return IO_EINPUT;
    preset_sets_add(&r->sets, d, value, origin);  /* key_taken refuses repeats */
    return IO_OK;
}

static io_status on_free(reading *r, const char *name, const char *value, const char *origin,
                         io_error *err)
{
    const gel_param_desc *d;
    fit_spec *s = r->s;
    if (table_key(r, name, origin, &d, err) != IO_OK)
        return IO_EINPUT;
    if (s->n_free == FIT_MAX_FREE)
        return io_fail(err, IO_EINPUT, "%s: more than %d free keys", origin, FIT_MAX_FREE);
    fit_free *f = &s->free[s->n_free];
    f->d = d;
    snprintf(f->origin, sizeof f->origin, "%s", origin);
    snprintf(r->free_value[s->n_free++], VALUE_MAX, "%s", value);
    return IO_OK;
}

/* "lo:hi" or "lo:hi:start"; the start defaults to the preset's value. */
static io_status parse_free(const preset *base, fit_free *f, const char *spec, io_error *err)
{
    char buf[VALUE_MAX], *part[4], *save = NULL;
    snprintf(buf, sizeof buf, "%s", spec);
    int n = 0;
    for (char *t = strtok_r(buf, ":", &save); t && n < 4; t = strtok_r(NULL, ":", &save))
        part[n++] = t;
    if (n < 2 || n > 3)
        return io_fail(err, IO_EINPUT, "%s: %s: expected lo:hi or lo:hi:start", f->origin,
                       f->d->key);
    const char *what[3] = { "lo", "hi", "start" };
    double v[3] = { 0, 0, gel_param_get(&base->cfg, f->d) };
    for (int i = 0; i < n; i++)
        if (number(part[i], &v[i], f->origin, what[i], err) != IO_OK)
            return IO_EINPUT;
    if (!(v[0] < v[1]))
        return io_fail(err, IO_EINPUT, "%s: %s: lo = %g must be below hi = %g", f->origin,
                       f->d->key, v[0], v[1]);
    if (!(v[2] >= v[0] && v[2] <= v[1]))
        return io_fail(err, IO_EINPUT, "%s: %s: the start %g is outside %g:%g%s", f->origin,
                       f->d->key, v[2], v[0], v[1], n == 2 ? " (the preset's value)" : "");
    f->lo = v[0];
    f->hi = v[1];
    f->start = v[2];
    return IO_OK;
}

/* "max PATH", "min PATH" or "PATH <= BOUND", "PATH >= BOUND" (the path checked later). */
static io_status parse_target(fit_target *t, const char *text, int objective, const char *origin,
                              io_error *err)
{
    char buf[VALUE_MAX];
    trim(text, buf, sizeof buf);
    snprintf(t->origin, sizeof t->origin, "%s", origin);
    if (objective) {
        int max = strncmp(buf, "max ", 4) == 0, min = strncmp(buf, "min ", 4) == 0;
        if (!max && !min)
            return io_fail(err, IO_EINPUT, "%s: objective: expected 'max PATH' or 'min PATH' "
                           "(a --summary quantity, e.g. max strain.rate_max_per_s)", origin);
        t->sense = max ? 1 : -1;
        trim(buf + 4, t->path, sizeof t->path);
        return IO_OK;
    }
    char *op = strstr(buf, "<=");
    if (!op)
        op = strstr(buf, ">=");
    if (!op)
        return io_fail(err, IO_EINPUT, "%s: expected 'PATH <= VALUE' or 'PATH >= VALUE'", origin);
    t->sense = op[0] == '>' ? 1 : -1;
    *op = '\0';
    trim(buf, t->path, sizeof t->path);
    return number(op + 2, &t->bound, origin, t->path, err);
}

/* A constraint line: the ini reader splits "strain.peak <= 0.06" at its '=' into the name
 * "strain.peak <" and the value "0.06"; put it together again. */
static io_status on_constraint(reading *r, const char *name, const char *value,
                               const char *origin, io_error *err)
{
    fit_spec *s = r->s;
    if (s->n_constraints == FIT_MAX_CONSTRAINTS)
        return io_fail(err, IO_EINPUT, "%s: more than %d constraints", origin,
                       FIT_MAX_CONSTRAINTS);
    char line[2 * VALUE_MAX];
    snprintf(line, sizeof line, "%s=%s", name, value);
    return parse_target(&s->constraint[s->n_constraints++], line, 0, origin, err);
}

static io_status once(char *slot, const char *origin, const char *name, const char *value,
                      io_error *err)
{
    if (slot[0])
        return io_fail(err, IO_EINPUT, "%s: %s is set twice", origin, name);
    if (value[0] == '\0')
        return io_fail(err, IO_EINPUT, "%s: %s: missing value", origin, name);
    snprintf(slot, PRESET_ORIGIN_MAX, "%s", origin);
    return IO_OK;
}

static io_status budget(fit_spec *s, const char *name, const char *value, const char *origin,
                        io_error *err)
{
    double v;
    if (number(value, &v, origin, name, err) != IO_OK)
        return IO_EINPUT;
    if (!(v > 0) || (name[0] == 'e' && (v != floor(v) || v > 1e9)))
        return io_fail(err, IO_EINPUT, "%s: %s must be %s", origin, name,
                       name[0] == 'e' ? "a whole number >= 1" : "> 0");
    if (name[0] == 'e')
        s->max_evaluations = (long)v;
    else
        s->max_seconds = v;
    return IO_OK;
}

static io_status on_head(reading *r, const char *name, const char *value, const char *origin,
                         io_error *err)
{
    fit_spec *s = r->s;
    if (strcmp(name, "preset") == 0) {
        snprintf(r->preset_value, sizeof r->preset_value, "%s", value);
        return once(r->preset_origin, origin, name, value, err);
    }
    if (!s->optimize && strcmp(name, "data") == 0) {
        preset_path_beside(s->path, value, s->data_path, sizeof s->data_path);
        return once(r->data_origin, origin, name, value, err);
    }
    if (s->optimize && strcmp(name, "objective") == 0) {
        if (s->objective.sense)
            return io_fail(err, IO_EINPUT, "%s: objective is set twice", origin);
        return parse_target(&s->objective, value, 1, origin, err);
    }
    if (s->optimize && (strcmp(name, "evaluations") == 0 || strcmp(name, "time") == 0))
        return budget(s, name, value, origin, err);
    return io_fail(err, IO_EINPUT, "%s: unknown key '%s' in [%s] (known: %s)", origin, name,
                   r->head, s->optimize ? "preset, objective, evaluations, time"
                                        : "preset, data");
}

static io_status on_pair(void *user, const char *section, const char *name, const char *value,
                         const char *origin, int line, preset_error *err)
{
    (void)line;
    reading *r = user;
    if (strcmp(section, r->head) == 0)
        return on_head(r, name, value, origin, err);
    if (strcmp(section, "set") == 0)
        return on_set(r, name, value, origin, err);
    if (strcmp(section, "free") == 0)
        return on_free(r, name, value, origin, err);
    if (r->s->optimize && strcmp(section, "constraints") == 0)
        return on_constraint(r, name, value, origin, err);
    return io_fail(err, IO_EINPUT, "%s: unknown section [%s] (this file has [%s], [set], "
                   "[free]%s)", origin, section[0] ? section : "(none)", r->head,
                   r->s->optimize ? " and [constraints]" : "");
}

/* The preset beside the file, else a shipped preset of that name. */
static io_status find_preset(fit_spec *s, const reading *r, io_error *err)
{
    preset_path_beside(s->path, r->preset_value, s->preset_path, sizeof s->preset_path);
    if (access(s->preset_path, F_OK) == 0 || strchr(r->preset_value, '/'))
        return IO_OK;
    if (shipped_preset_path(r->preset_value, s->preset_path, err) != IO_OK)
        return io_fail(err, IO_EINPUT, "%s: preset '%s': no such file beside %s and no shipped "
                       "preset of that name", r->preset_origin, r->preset_value, s->path);
    return IO_OK;
}

static io_status check_path(const fit_spec *s, const fit_target *t, io_error *err)
{
    if (summary_has_path(s->base.cfg.dimension, t->path))
        return IO_OK;
    return io_fail(err, IO_EINPUT, "%s: '%s' is no number of --summary for this preset (a path "
                   "such as strain.rate_max_per_s, hysteresis.power_mW_per_kg, "
                   "acid_steps[0].swelling)", t->origin, t->path);
}

static io_status load_base(fit_spec *s, reading *r, io_error *err)
{
    if (!r->preset_origin[0])
        return io_fail(err, IO_EINPUT, "%s:0: no 'preset = ...' in [%s]", s->path, r->head);
    if (!s->optimize && !r->data_origin[0])
        return io_fail(err, IO_EINPUT, "%s:0: no 'data = FILE' in [fit]", s->path);
    if (s->optimize && !s->objective.sense)
        return io_fail(err, IO_EINPUT, "%s:0: no 'objective = max|min PATH' in [optimize]",
                       s->path);
    if (s->n_free == 0)
        return io_fail(err, IO_EINPUT, "%s:0: no free key in [free]", s->path);
    io_status st = find_preset(s, r, err);
    if (st == IO_OK && (st = preset_init(&s->base, err)) == IO_OK &&
        (st = preset_load(&s->base, s->preset_path, err)) != IO_OK)
        return io_fail(err, st, "%s: preset: %.600s", r->preset_origin, err->msg);
    if (st == IO_OK)
        st = preset_sets_apply(&r->sets, &s->base, err);
    for (int i = 0; st == IO_OK && i < s->n_free; i++)
        st = parse_free(&s->base, &s->free[i], r->free_value[i], err);
    if (st == IO_OK && s->optimize)
        st = check_path(s, &s->objective, err);
    for (int i = 0; st == IO_OK && i < s->n_constraints; i++)
        st = check_path(s, &s->constraint[i], err);
    return st;
}

io_status fit_spec_preset(const fit_spec *s, const double *x, preset *out, io_error *err)
{
    *out = s->base;
    for (int k = 0; k < s->n_free; k++) {
        char num[40];
        preset_format_exact(x[k], num, sizeof num);
        if (preset_set(out, s->free[k].d->key, num, s->free[k].origin, err) != IO_OK)
            return IO_EINPUT;
    }
    return preset_check(out, err);
}

/* Both corners and the start must make a valid preset (ranges, cross-key checks). */
static io_status check_corners(const fit_spec *s, io_error *err)
{
    preset *p = malloc(sizeof *p);
    double x[FIT_MAX_FREE];
    io_status st = p ? IO_OK : io_fail(err, IO_EFAIL, "%s: out of memory", s->path);
    for (int c = 0; st == IO_OK && c < 3; c++) {
        for (int k = 0; k < s->n_free; k++)
            x[k] = c == 0 ? s->free[k].lo : c == 1 ? s->free[k].hi : s->free[k].start;
        st = fit_spec_preset(s, x, p, err);
    }
    free(p);
    return st;
}

io_status fit_spec_load(fit_spec *s, const char *path, int optimize, io_error *err)
{
    memset(s, 0, sizeof *s);
    s->optimize = optimize;
    snprintf(s->path, sizeof s->path, "%s", path);
    FILE *f = fopen(path, "r");
    if (!f)
        return io_fail(err, IO_EINPUT, "%s:0: cannot open: %s", path, strerror(errno));
    reading *r = calloc(1, sizeof *r);
    io_status st = r ? IO_OK : io_fail(err, IO_EFAIL, "%s: out of memory", path);
    if (st == IO_OK) {
        r->s = s;
        r->head = optimize ? "optimize" : "fit";
        st = preset_read_ini(f, path, on_pair, r, err);
    }
    fclose(f);
    if (st == IO_OK)
        st = load_base(s, r, err);
    free(r);
    return st == IO_OK ? check_corners(s, err) : st;
}
