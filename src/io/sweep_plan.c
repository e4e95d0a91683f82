#include "sweep_plan.h"
#include "sweep_point.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "preset_sets.h"

/* VALUE_MAX holds any value the reader can pass: its lines have at most 198 characters
 * (preset.h), and a longer value is refused, never cut (too_long). */
enum { VALUE_MAX = PRESET_SET_VALUE_MAX };

/* What the reader collects before the base preset can be loaded. */
typedef struct {
    sweep_plan *pl;
    char preset_origin[PRESET_ORIGIN_MAX];
    preset_sets sets;
    sweep_shipped_fn shipped;
} reading;

void sweep_format_exact(double v, char *buf, size_t size)
{
    preset_format_exact(v, buf, size);
}

/* A grid value rounded to 12 digits, so that it reads as written ("6e-4", not
 * "0.0005999999999999997") and stays exact as the point's key. */
static double tidy(double v)
{
    char buf[32];
    snprintf(buf, sizeof buf, "%.12g", v);
    return strtod(buf, NULL);
}

/* ---- axis specifications ---- */

static io_status number(const char *text, double *v, const char *origin, const char *key,
                        io_error *err)
{
    char buf[VALUE_MAX];
    size_t n = strlen(text);
    while (n > 0 && isspace((unsigned char)text[n - 1]))
        n--;
    while (n > 0 && isspace((unsigned char)*text)) {
        text++;
        n--;
    }
    snprintf(buf, sizeof buf, "%.*s", (int)n, text);
    preset_error perr;
    if (preset_parse_number(buf, v, &perr) != IO_OK)
        return io_fail(err, IO_EINPUT, "%s: %s: %s", origin, key, perr.msg);
    return IO_OK;
}

/* "start:stop:count" or "start:stop:count log": count values, the ends exact. */
static io_status parse_range(sweep_axis *a, const char *spec, io_error *err)
{
    char buf[VALUE_MAX], *f[3], *save = NULL;
    snprintf(buf, sizeof buf, "%s", spec);
    char *logw = strstr(buf, "log");
    int is_log = logw != NULL;
    if (logw && logw[3 + strspn(logw + 3, " \t")] != '\0')
        return io_fail(err, IO_EINPUT, "%s: %s: text after 'log'", a->origin, a->d->key);
    if (logw)
        *logw = '\0';
    int nf = 0, colons = 0;
    for (const char *c = spec; *c; c++)
        colons += *c == ':';
    for (char *t = strtok_r(buf, ":", &save); t && nf < 3; t = strtok_r(NULL, ":", &save))
        f[nf++] = t;
    if (nf != 3 || colons != 2)  /* "1:2:3:4" is no range, nor "1::2:3" */
        return io_fail(err, IO_EINPUT, "%s: %s: expected start:stop:count [log], or a list "
                       "a, b, c", a->origin, a->d->key);
    double lo, hi, cnt;
    io_status st = number(f[0], &lo, a->origin, a->d->key, err);
    if (st == IO_OK && (st = number(f[1], &hi, a->origin, a->d->key, err)) == IO_OK)
        st = number(f[2], &cnt, a->origin, a->d->key, err);
    if (st != IO_OK)
        return st;
    if (cnt != floor(cnt) || cnt < 1 || (cnt == 1 && lo != hi))
        return io_fail(err, IO_EINPUT, "%s: %s: the count must be a whole number >= 2 (1 if "
                       "start = stop)", a->origin, a->d->key);
    if (cnt > SWEEP_MAX_POINTS)
        return io_fail(err, IO_EINPUT, "%s: %s: a count of %.0f is more than a sweep's %ld "
                       "points", a->origin, a->d->key, cnt, SWEEP_MAX_POINTS);
    if (is_log && (lo <= 0 || hi <= 0))
        return io_fail(err, IO_EINPUT, "%s: %s: a log axis needs start and stop > 0", a->origin,
                       a->d->key);
    a->n = (int)cnt;
    if (!(a->v = malloc((size_t)a->n * sizeof *a->v)))
        return io_fail(err, IO_EFAIL, "%s: out of memory", a->origin);
    for (int i = 0; i < a->n; i++) {
        double s = a->n > 1 ? (double)i / (a->n - 1) : 0;
        a->v[i] = tidy(is_log ? exp(log(lo) + s * (log(hi) - log(lo))) : lo + s * (hi - lo));
    }
    a->v[0] = lo;
    a->v[a->n - 1] = hi;
    for (int i = 1; i < a->n; i++)  /* monotonic: equal values are neighbours */
        if (a->v[i] == a->v[i - 1])
            return io_fail(err, IO_EINPUT, "%s: %s: the range gives the value %g twice (its "
                           "steps are below 12 digits, or start = stop)", a->origin, a->d->key,
                           a->v[i]);
    return IO_OK;
}

static io_status parse_list(sweep_axis *a, const char *spec, io_error *err)
{
    int n = 1;
    for (const char *s = spec; *s; s++)
        n += *s == ',';
    if (!(a->v = malloc((size_t)n * sizeof *a->v)))
        return io_fail(err, IO_EFAIL, "%s: out of memory", a->origin);
    a->n = n;
    char buf[VALUE_MAX], *save = NULL, *t = buf;
    snprintf(buf, sizeof buf, "%s", spec);
    for (int i = 0; i < n; i++, t = NULL) {
        char *item = strtok_r(t, ",", &save);
        if (number(item ? item : "", &a->v[i], a->origin, a->d->key, err) != IO_OK)
            return IO_EINPUT;
        for (int j = 0; j < i; j++)
            if (a->v[j] == a->v[i])
                return io_fail(err, IO_EINPUT, "%s: %s: the value %g is listed twice",
                               a->origin, a->d->key, a->v[i]);
    }
    return IO_OK;
}

/* ---- the file's sections ---- */

static int key_taken(const reading *r, const gel_param_desc *d)
{
    if (preset_sets_has(&r->sets, d))
        return 1;
    for (int i = 0; i < r->pl->n_axes; i++)
        if (r->pl->axis[i].d == d)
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

static io_status too_long(const char *value, const char *origin, io_error *err)
{
    if (strlen(value) < VALUE_MAX)
        return IO_OK;
    return io_fail(err, IO_EINPUT, "%s: the value is longer than %d characters", origin,
                   VALUE_MAX - 1);
}

static io_status on_axis(reading *r, const char *name, const char *value, const char *origin,
                         io_error *err)
{
    const gel_param_desc *d;
    if (too_long(value, origin, err) != IO_OK)
        return IO_EINPUT;
    sweep_plan *pl = r->pl;
    if (table_key(r, name, origin, &d, err) != IO_OK)
        return IO_EINPUT;
    if (pl->n_axes == SWEEP_MAX_AXES)
        return io_fail(err, IO_EINPUT, "%s: more than %d axes", origin, SWEEP_MAX_AXES);
    sweep_axis *a = &pl->axis[pl->n_axes++];
    a->d = d;
    snprintf(a->origin, sizeof a->origin, "%s", origin);
    return strchr(value, ':') ? parse_range(a, value, err) : parse_list(a, value, err);
}

static io_status on_set(reading *r, const char *name, const char *value, const char *origin,
                        io_error *err)
{
    const gel_param_desc *d;
    if (too_long(value, origin, err) != IO_OK || table_key(r, name, origin, &d, err) != IO_OK)
        return IO_EINPUT;
    preset_sets_add(&r->sets, d, value, origin);  /* key_taken refuses repeats */
    return IO_OK;
}

/* "h_peak, t_peak, ...": the quantity columns to write (the others are left out, and do not
 * choose the model the points run). */
static io_status on_quantities(sweep_plan *pl, const char *value, const char *origin,
                               io_error *err)
{
    char buf[VALUE_MAX], known[400];
    snprintf(buf, sizeof buf, "%s", value);
    if (pl->quantities)
        return io_fail(err, IO_EINPUT, "%s: quantities is set twice", origin);
    for (char *save = NULL, *q = strtok_r(buf, ", \t", &save); q; q = strtok_r(NULL, ", \t", &save)) {
        unsigned long bit = sweep_quantity_bit(q, known, sizeof known);
        if (!bit)
            return io_fail(err, IO_EINPUT, "%s: quantities: unknown quantity '%s' (known: %s)",
                           origin, q, known);
        pl->quantities |= bit;
    }
    if (!pl->quantities)
        return io_fail(err, IO_EINPUT, "%s: quantities: missing value", origin);
    return IO_OK;
}

/* The base preset, relative to the sweep file's folder unless absolute. */
static io_status on_sweep(reading *r, const char *name, const char *value, const char *origin,
                          io_error *err)
{
    sweep_plan *pl = r->pl;
    if (strcmp(name, "quantities") == 0)
        return on_quantities(pl, value, origin, err);
    if (strcmp(name, "preset") != 0)
        return io_fail(err, IO_EINPUT, "%s: unknown key '%s' in [sweep] (known: preset, "
                       "quantities)", origin, name);
    if (r->preset_origin[0])
        return io_fail(err, IO_EINPUT, "%s: preset is set twice", origin);
    if (value[0] == '\0')
        return io_fail(err, IO_EINPUT, "%s: preset: missing value", origin);
    preset_path_beside(pl->path, value, pl->preset_path, sizeof pl->preset_path);
    snprintf(r->preset_origin, sizeof r->preset_origin, "%s", origin);
    if (r->shipped && !strchr(value, '/') && access(pl->preset_path, F_OK) != 0)
        r->shipped(value, pl->preset_path, sizeof pl->preset_path);  /* as on the command line */
    return IO_OK;
}

static io_status on_pair(void *user, const char *section, const char *name, const char *value,
                         const char *origin, int line, preset_error *err)
{
    (void)line;
    reading *r = user;
    if (strcmp(section, "sweep") == 0)
        return on_sweep(r, name, value, origin, err);
    if (strcmp(section, "set") == 0)
        return on_set(r, name, value, origin, err);
    if (strcmp(section, "axes") == 0)
        return on_axis(r, name, value, origin, err);
    return io_fail(err, IO_EINPUT, "%s: unknown section [%s] (a sweep file has [sweep], [set] "
                   "and [axes])", origin, section[0] ? section : "(none)");
}

/* ---- checks once the base preset is known ---- */

/* The base preset's error as the sweep's: one that names a line of the base keeps its own
 * FILE:LINE and key, with the sweep line that named the base; one about the file as a whole
 * ("FILE:0: cannot open") is the sweep line's. */
static io_status base_error(const io_error *berr, io_status st, const char *origin,
                            io_error *err)
{
    const char *colon = strchr(berr->msg, ':');
    int whole = colon && strncmp(colon, ":0: ", 4) == 0;
    if (whole)  /* "BASE:0: why" as "ORIGIN: base preset BASE: why" */
        return io_fail(err, st, "%s: base preset %.*s%.*s", origin, (int)(colon - berr->msg),
                       berr->msg, IO_MSG_MAX / 2, colon + 2);
    return io_fail(err, st, "%.*s (the base preset of %s)", IO_MSG_MAX / 2, berr->msg,
                   origin);
}

static io_status load_base(sweep_plan *pl, const reading *r, io_error *err)
{
    if (!r->preset_origin[0])
        return io_fail(err, IO_EINPUT, "%s:0: no 'preset = FILE' in [sweep]", pl->path);
    if (pl->n_axes == 0)
        return io_fail(err, IO_EINPUT, "%s:0: no axis in [axes]", pl->path);
    io_error berr;
    io_status st = preset_init(&pl->base, err);
    if (st == IO_OK && (st = preset_load(&pl->base, pl->preset_path, &berr)) != IO_OK)
        return base_error(&berr, st, r->preset_origin, err);
    return st == IO_OK ? preset_sets_apply(&r->sets, &pl->base, err) : st;
}

io_status sweep_point_preset(const sweep_plan *pl, const double *v, preset *out, io_error *err)
{
    *out = pl->base;
    for (int k = 0; k < pl->n_axes; k++) {
        char num[40];
        sweep_format_exact(v[k], num, sizeof num);
        if (preset_set(out, pl->axis[k].d->key, num, pl->axis[k].origin, err) != IO_OK)
            return IO_EINPUT;
    }
    return preset_check(out, err);
}

/* Every value in range, then every point's cross-key checks, before anything runs. */
static io_status check_points(sweep_plan *pl, io_error *err)
{
    preset *p = malloc(sizeof *p);
    double v[SWEEP_MAX_AXES];
    io_status st = p ? IO_OK : io_fail(err, IO_EFAIL, "%s: out of memory", pl->path);
    for (int k = 0; st == IO_OK && k < pl->n_axes; k++)
        for (int i = 0; st == IO_OK && i < pl->axis[k].n; i++) {
            *p = pl->base;
            char num[40];
            sweep_format_exact(pl->axis[k].v[i], num, sizeof num);
            st = preset_set(p, pl->axis[k].d->key, num, pl->axis[k].origin, err);
        }
    for (long i = 0; st == IO_OK && i < pl->n_points; i++) {
        sweep_point_values(pl, i, v);
        st = sweep_point_preset(pl, v, p, err);
    }
    free(p);
    return st;
}

/* config_id: FNV-1a over the base configuration as preset_write gives it (every key, so a
 * changed default or [set] value changes it; comments and spelling do not). */
static io_status identify_config(sweep_plan *pl, io_error *err)
{
    char *text = NULL;
    size_t size = 0;
    FILE *m = open_memstream(&text, &size);
    int bad = !m || preset_write(m, &pl->base.cfg, "sweep base") != 0;
    if (m && fclose(m) != 0)
        bad = 1;
    unsigned long long h = 1469598103934665603ULL;
    for (size_t i = 0; !bad && i < size; i++)
        h = (h ^ (unsigned char)text[i]) * 1099511628211ULL;
    free(text);
    if (bad)
        return io_fail(err, IO_EFAIL, "%s: out of memory", pl->path);
    snprintf(pl->config_id, sizeof pl->config_id, "%016llx", h);
    return IO_OK;
}

io_status sweep_plan_load(sweep_plan *pl, const char *path, io_error *err)
{
    return sweep_plan_load_shipped(pl, path, NULL, err);
}

io_status sweep_plan_load_shipped(sweep_plan *pl, const char *path, sweep_shipped_fn shipped,
                                  io_error *err)
{
    memset(pl, 0, sizeof *pl);
    snprintf(pl->path, sizeof pl->path, "%s", path);
    FILE *f = fopen(path, "r");
    if (!f)
        return io_fail(err, IO_EINPUT, "%s:0: cannot open: %s", path, strerror(errno));
    reading *r = calloc(1, sizeof *r);
    io_status st = r ? IO_OK : io_fail(err, IO_EFAIL, "%s: out of memory", path);
    if (st == IO_OK) {
        r->pl = pl;
        r->shipped = shipped;
        st = preset_read_ini(f, path, on_pair, r, err);
    }
    fclose(f);
    if (st == IO_OK)
        st = load_base(pl, r, err);
    if (st == IO_OK)
        st = identify_config(pl, err);
    free(r);
    double points = 1;  /* in double: four axes of 65536 would overflow a long */
    for (int k = 0; k < pl->n_axes; k++)
        points *= pl->axis[k].n;
    pl->n_points = points <= SWEEP_MAX_POINTS ? (long)points : 0;
    if (st == IO_OK && points > SWEEP_MAX_POINTS)
        return io_fail(err, IO_EINPUT, "%s:0: %.6g points, more than %ld", path, points,
                       SWEEP_MAX_POINTS);
    return st == IO_OK ? check_points(pl, err) : st;
}

void sweep_plan_free(sweep_plan *pl)
{
    for (int k = 0; k < pl->n_axes; k++) {
        free(pl->axis[k].v);
        pl->axis[k].v = NULL;
    }
    pl->n_axes = 0;
}

void sweep_point_values(const sweep_plan *pl, long i, double *v)
{
    for (int k = pl->n_axes - 1; k >= 0; k--) {
        v[k] = pl->axis[k].v[i % pl->axis[k].n];
        i /= pl->axis[k].n;
    }
}

long sweep_point_index(const sweep_plan *pl, const double *v)
{
    long i = 0;
    for (int k = 0; k < pl->n_axes; k++) {
        int j = 0;
        while (j < pl->axis[k].n && pl->axis[k].v[j] != v[k])
            j++;
        if (j == pl->axis[k].n)
            return -1;
        i = i * pl->axis[k].n + j;
    }
    return i;
}
