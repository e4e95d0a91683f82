#include "summary.h"

#include <ctype.h>
#include <errno.h>
#include <jansson.h>
#include <math.h>
#include <string.h>

/* ---- the JSON tree: every number with its unit under "units" (by its path), and every
 * quantity the run did not reach left out, its path under "not_reached" with the reason */

typedef struct {
    json_t *units, *absent;
    const char *why;       /* the reason a NaN was not reached */
    char path[256];        /* of the object being filled, "" at the top */
    char array[256];       /* of the array entered last */
} tree;

/* path + "." + key (or "[]" for an array's items) into buf. */
static void join(const tree *t, const char *key, char *buf, size_t size)
{
    snprintf(buf, size, "%.120s%s%.60s", t->path, t->path[0] && key[0] != '[' ? "." : "", key);
}

/* The path without the items' indices ("acid_steps[1].t" -> "acid_steps[].t"): a unit is
 * the same for every item. */
static void generic(const char *path, char *buf, size_t size)
{
    size_t n = 0;
    for (const char *c = path; *c && n + 1 < size; c++)
        if (!(isdigit((unsigned char)*c) && c > path && (c[-1] == '[' || isdigit((unsigned char)c[-1]))))
            buf[n++] = *c;
    buf[n] = '\0';
}

static void set_unit(tree *t, const char *path, const char *unit)
{
    char key[200];
    generic(path, key, sizeof key);
    json_object_set_new(t->units, key, json_string(unit));
}

static void num(tree *t, json_t *obj, const char *key, double v, const char *unit)
{
    char path[200];
    join(t, key, path, sizeof path);
    if (!isfinite(v)) {
        json_object_set_new(t->absent, path, json_string(t->why));
        return;
    }
    json_object_set_new(obj, key, json_real(v));
    set_unit(t, path, unit);
}

static void count(tree *t, json_t *obj, const char *key, long v)
{
    char path[200];
    join(t, key, path, sizeof path);
    json_object_set_new(obj, key, json_integer(v));
    set_unit(t, path, "1");
}

/* Into the object or array at key: the path grows until leave(). */
static json_t *enter(tree *t, json_t *parent, const char *key, json_t *child)
{
    char path[200];
    join(t, key, path, sizeof path);
    snprintf(t->array, sizeof t->array, "%.190s", path);
    snprintf(t->path, sizeof t->path, "%.190s", path);
    json_object_set_new(parent, key, child);
    return child;
}

static void leave(tree *t, const char *path) { snprintf(t->path, sizeof t->path, "%.120s", path); }

/* The next item of the array `a` entered last: its path is the array's with its index. */
static json_t *item(tree *t, json_t *a)
{
    json_t *o = json_object();
    snprintf(t->path, sizeof t->path, "%.190s[%zu]", t->array, json_array_size(a));
    json_array_append_new(a, o);
    return o;
}

static void write_column(tree *t, json_t *root, const derived_result *r)
{
    num(t, root, "h0", r->h0, "H");
    num(t, root, "h_end", r->h_end, "H");
    num(t, root, "h_peak", r->h_peak, "H");
    num(t, root, "t_peak", r->t_peak, "tau");
    json_t *steps = enter(t, root, "acid_steps", json_array());
    for (int s = 0; s < r->n_segments; s++) {
        json_t *o = item(t, steps);
        num(t, o, "t_start", r->seg[s].t_start, "tau");
        num(t, o, "h_start", r->seg[s].h_start, "H");
        num(t, o, "h_peak", r->seg[s].h_peak, "H");
        num(t, o, "t_peak", r->seg[s].t_peak, "tau");
        num(t, o, "swelling", r->seg[s].swelling, "H");
    }
    leave(t, "");
    json_t *b = enter(t, root, "bound_cu", json_object());
    num(t, b, "initial", r->b0, "volume fraction x H");
    num(t, b, "at_peak", r->b_at_peak, "volume fraction x H");
    json_t *rel = enter(t, b, "release", json_array());
    for (int i = 0; i < DERIVED_RELEASE; i++) {
        json_t *o = item(t, rel);
        num(t, o, "fraction_released", r->release_fraction[i], "1");
        num(t, o, "t", r->t_release[i], "tau");
    }
    leave(t, "");
}

static void write_fits(tree *t, json_t *root, const derived_result *r)
{
    static const char *const names[DERIVED_FITS] = { "tau_r1", "tau_r2" };
    json_t *fits = enter(t, root, "decay_fits", json_array());
    for (int q = 0; q < DERIVED_FITS; q++) {
        const derived_fit *f = &r->fit[q];
        json_t *o = item(t, fits);
        json_object_set_new(o, "name", json_string(names[q]));
        num(t, o, "t_from", f->t_from, "tau");
        num(t, o, "t_to", f->t_to, "tau");
        num(t, o, "tau", f->tau, "tau");
        num(t, o, "tau_local_min", f->tau_local_min, "tau");
        num(t, o, "tau_local_max", f->tau_local_max, "tau");
        count(t, o, "samples", f->samples);
    }
    leave(t, "");
}

static void write_work(tree *t, json_t *root, const derived_result *r)
{
    json_t *h = enter(t, root, "hysteresis", json_object());
    num(t, h, "dw", r->dw, "H pbar");
    num(t, h, "dw_without_offset", r->dw_without_offset, "H pbar");
    num(t, h, "dw_coarse", r->dw_coarse, "H pbar");
    num(t, h, "dw_coarse_min", r->dw_coarse_min, "H pbar");
    num(t, h, "dw_coarse_max", r->dw_coarse_max, "H pbar");
    num(t, h, "coarse_dt", DERIVED_COARSE_DT, "tau");
    num(t, h, "dW_uJ", r->dW_uJ, "uJ");
    num(t, h, "power_mW_per_kg", r->power_mW_per_kg, "mW/kg");
    leave(t, "");
    json_t *s = enter(t, root, "strain", json_object());
    num(t, s, "peak", r->strain_peak, "1");
    num(t, s, "rate_mean_per_s", r->strain_rate_mean, "1/s");
    num(t, s, "rate_max_per_s", r->strain_rate_max, "1/s");
    leave(t, "");
}

static void write_film(tree *t, json_t *root, const derived_result *r)
{
    static const double at[3] = DERIVED_FRONT_TIMES;
    json_t *f = enter(t, root, "film", json_object());
    num(t, f, "t_max_leaves_centre", r->t_leave_centre, "tau");
    num(t, f, "t_flow_reversal", r->t_flow_reversal, "tau");
    num(t, f, "qz_up_max", r->qz_up_max, "U0");
    count(t, f, "flow_first_sign", r->flow_first_sign);
    count(t, f, "flow_sign_changes", r->n_flow_signs);
    json_t *signs = json_array();
    for (int i = 0; i < r->n_flow_signs && i < DERIVED_SIGNS; i++)
        json_array_append_new(signs, json_real(r->t_flow_sign[i]));
    json_object_set_new(f, "t_flow_sign_change", signs);
    set_unit(t, "film.t_flow_sign_change[]", "tau");
    num(t, f, "qz_max_abs", r->qz_max_abs, "U0");
    num(t, f, "front_window_from", r->front_window[0], "tau");
    num(t, f, "front_window_to", r->front_window[1], "tau");
    num(t, f, "front_speed_left", r->front_speed_left, "H/tau");
    num(t, f, "front_speed_right", r->front_speed_right, "H/tau");
    json_t *fr = enter(t, f, "front_right", json_array());
    for (int i = 0; i < 3; i++) {
        json_t *o = item(t, fr);
        num(t, o, "t", at[i], "tau");
        num(t, o, "x_over_Lambda", r->front_x_right_at[i], "Lambda");
    }
    leave(t, "film");
    num(t, f, "range_max", r->range_max, "H");
    num(t, f, "t_range_max", r->t_range_max, "tau");
    leave(t, "");
}

/* The summary's tree without the provenance. */
static json_t *summary_root(const summary_info *info, const derived_result *r)
{
    char why[80];
    snprintf(why, sizeof why, "not reached by t_end = %.9g", r->t_end);
    tree t = { .units = json_object(), .absent = json_object(), .why = why };
    json_t *root = json_pack("{s:s, s:s, s:s}", "format", "gelview summary 2", "preset",
                             info->preset, "model", info->model);
    count(&t, root, "dimension", r->dimension);
    num(&t, root, "t_end", r->t_end, "tau");
    num(&t, root, "sample_dt", DERIVED_DT, "tau");
    write_column(&t, root, r);
    write_fits(&t, root, r);
    write_work(&t, root, r);
    if (r->dimension == 2)
        write_film(&t, root, r);
    json_object_set_new(root, "units", t.units);
    json_object_set_new(root, "not_reached", t.absent);
    return root;
}

io_status summary_write_json(FILE *f, const char *name, const summary_info *info,
                             const derived_result *r, io_error *err)
{
    json_t *root = summary_root(info, r);
    json_t *prov = info->provenance ? json_loads(info->provenance, 0, NULL) : NULL;
    if (prov)
        json_object_set_new(root, "provenance", prov);
    /* 17 digits: every number reads back to the same double */
    int bad = json_dumpf(root, f, JSON_INDENT(2) | JSON_REAL_PRECISION(17)) != 0;
    json_decref(root);
    if (bad || fputc('\n', f) == EOF || fflush(f) != 0 || ferror(f))
        return io_fail(err, IO_EFAIL, "cannot write %s: %s", name, strerror(errno));
    return IO_OK;
}

/* The node at path: "a.b", "a[2].b". NULL if there is none. */
static json_t *walk(json_t *node, const char *path)
{
    char buf[200];
    snprintf(buf, sizeof buf, "%s", path);
    for (char *save = NULL, *part = strtok_r(buf, ".", &save); part && node;
         part = strtok_r(NULL, ".", &save)) {
        char *br = strchr(part, '[');
        if (br)
            *br = '\0';
        node = json_object_get(node, part);
        while (br && node) {
            char *end;
            long i = strtol(br + 1, &end, 10);
            if (end == br + 1 || *end != ']' || i < 0)
                return NULL;
            node = json_array_get(node, (size_t)i);
            br = end[1] == '[' ? end + 1 : NULL;
            if (!br && end[1] != '\0')
                return NULL;
        }
    }
    return node;
}

int summary_lookup(const derived_result *r, const char *path, double *v)
{
    const summary_info info = { "", "", NULL };
    json_t *root = summary_root(&info, r);
    json_t *n = walk(root, path);
    int found = json_is_number(n) ? 1 : json_object_get(json_object_get(root, "not_reached"), path) ? 0 : -1;
    if (found == 1)
        *v = json_number_value(n);
    json_decref(root);
    return found;
}

int summary_has_path(int dimension, const char *path)
{
    derived_result r;
    memset(&r, 0, sizeof r);  /* every number 0: present */
    r.dimension = dimension;
    r.n_segments = DERIVED_SEGMENTS;
    double v;
    return strncmp(path, "units", 5) != 0 && strncmp(path, "not_reached", 11) != 0 &&
           summary_lookup(&r, path, &v) == 1;
}

/* A time, or "never" for one that did not come (NaN). */
static const char *when(double t, char *buf, size_t size)
{
    if (isnan(t))
        return "never";
    snprintf(buf, size, "%.4g", t);
    return buf;
}

/* A value in %.3g, or "not reached" (NaN: its window or event is beyond the run). */
static const char *value(double v, char *buf, size_t size)
{
    if (!isfinite(v))
        return "not reached";
    snprintf(buf, size, "%.3g", v);
    return buf;
}

void summary_print(FILE *f, const char *prefix, const derived_result *r)
{
    char t50[32], t90[32];
    fprintf(f, "%sh(0) = %.6f   peak h = %.6f at t = %.4g   bound copper 50 %% / 90 %% released "
            "at t = %s / %s\n", prefix, r->h0, r->h_peak, r->t_peak,
            when(r->t_release[0], t50, sizeof t50), when(r->t_release[1], t90, sizeof t90));
    /* the decay after one burst, once its first window is reached */
    if (r->n_segments == 1 && r->fit[0].samples > 1)
    {
        char a[32], b[32];
        fprintf(f, "%stau_r1 = %s (fit over t = %g-%g)   tau_r2 = %s (t = %g-%g)\n", prefix,
                value(r->fit[0].tau, a, sizeof a), r->fit[0].t_from, r->fit[0].t_to,
                value(r->fit[1].tau, b, sizeof b), r->fit[1].t_from, r->fit[1].t_to);
    }
    char mean[32];
    fprintf(f, "%sstrain rate mean %s, max %.3g 1/s   hysteresis work dw = %.4g (%.3g uJ, %.3g "
            "mW/kg with the SI's sample)\n", prefix, value(r->strain_rate_mean, mean, sizeof mean),
            r->strain_rate_max, r->dw, r->dW_uJ, r->power_mW_per_kg);
    for (int s = 0; r->n_segments > 1 && s < r->n_segments; s++)
        fprintf(f, "%sacid step %d (t >= %g): swelling %.3g %% H\n", prefix, s + 1,
                r->seg[s].t_start, 100 * r->seg[s].swelling);
    if (r->dimension != 2)
        return;
    char tl[32], tr[32];
    fprintf(f, "%sfilm: maximum leaves the centre at t = %s; interface flow at x = L/2 turns down "
            "at t = %s (%d sign changes)\n", prefix, when(r->t_leave_centre, tl, sizeof tl),
            when(r->t_flow_reversal, tr, sizeof tr), r->n_flow_signs);
    char v[32];
    fprintf(f, "%sfilm: fronts %s H/tau (t %g-%g); lateral range max %.3g at t = %.4g\n", prefix,
            value(r->front_speed_right, v, sizeof v), r->front_window[0], r->front_window[1],
            r->range_max, r->t_range_max);
}
