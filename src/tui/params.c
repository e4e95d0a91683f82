#include "params.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void tui_params_list(tui_param_list *l)
{
    size_t count;
    const gel_param_desc *t = gel_param_table(&count);
    l->n = 0;
    for (size_t i = 0; i < count && l->n < TUI_PARAMS_MAX; i++)
        if (t[i].physical)
            l->d[l->n++] = &t[i];
}

const char *tui_param_name(const gel_param_desc *d)
{
    const char *dot = strchr(d->key, '.');
    return dot ? dot + 1 : d->key;
}

const char *tui_unit_short(const char *unit, int utf8)
{
    /* The table's units are written for preset comments; the panel's unit column is 6 wide. */
    static const struct { const char *unit, *utf8, *ascii; } map[] = {
        { "volume fraction", "φ", "phi" },
        { "1/(tau * volume fraction)", "1/τφ", "1/tau" },
        { "pbar", "p̄", "pbar" },
        { "tau", "τ", "tau" },
        { "-", "", "" },
    };
    for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
        if (strcmp(unit, map[i].unit) == 0)
            return utf8 ? map[i].utf8 : map[i].ascii;
    return unit;
}

int tui_param_2d_only(const gel_param_desc *d) { return strstr(d->help, "2D only") != NULL; }

void tui_format_value(double v, char *buf, size_t size)
{
    if (isnan(v))
        snprintf(buf, size, "unset");
    else
        snprintf(buf, size, "%.6g", v);
}

void tui_format_param(const gel_param_desc *d, double v, char *buf, size_t size)
{
    const char *name = gel_param_value_name(d, v);
    if (name)
        snprintf(buf, size, "%s", name);
    else
        tui_format_value(v, buf, size);
}

void tui_format_range(const gel_param_desc *d, char *buf, size_t size)
{
    char names[120];
    gel_param_names_list(d, names, sizeof names);
    if (names[0])
        snprintf(buf, size, "one of %s", names);
    else
        snprintf(buf, size, "%s%g, %g]", d->min_exclusive ? "(" : "[", d->min, d->max);
}

static double round_sig(double v, int digits)
{
    char buf[40];
    snprintf(buf, sizeof buf, "%.*g", digits, v);
    return strtod(buf, NULL);
}

static int in_range(const gel_param_desc *d, double v)
{
    return (d->min_exclusive ? v > d->min : v >= d->min) && v <= d->max;
}

int tui_param_nudge(const gel_param_desc *d, double v, int dir, double *out)
{
    double n;
    if (d->type == GEL_PARAM_INT)
        n = v + (dir > 0 ? 1 : -1);
    else if (v == 0)
        n = dir > 0 ? 1e-3 * (d->max - d->min) : v;
    else  /* 4 significant digits: values stay readable in the panel and in presets */
        n = round_sig((dir > 0) == (v > 0) ? v * 1.1 : v / 1.1, 4);
    if (n > d->max)
        n = d->max;
    if (!in_range(d, n))
        n = v;  /* below an excluded or included minimum: stay */
    if (n == v)
        return -1;
    *out = n;
    return 0;
}

int tui_param_try(const gel_config *cfg, const gel_param_desc *d, double v, gel_config *out,
                  char *msg, size_t size)
{
    gel_config c = *cfg;
    gel_error err;
    if (gel_param_set(&c, d, v, &err) != GEL_OK || gel_settings_check(&c, NULL, &err) != GEL_OK) {
        snprintf(msg, size, "%s", err.msg);
        return -1;
    }
    *out = c;
    return 0;
}

int tui_params_diff(const gel_config *a, const gel_config *b, int utf8, char *buf, size_t size)
{
    size_t count;
    const gel_param_desc *t = gel_param_table(&count);
    int n = 0;
    buf[0] = '\0';
    for (size_t i = 0; i < count; i++) {
        double va = gel_param_get(a, &t[i]), vb = gel_param_get(b, &t[i]);
        if (va == vb || (isnan(va) && isnan(vb)))
            continue;
        if (n++ == 0) {
            char num[32];
            tui_format_param(&t[i], vb, num, sizeof num);
            const char *unit = tui_unit_short(t[i].unit, utf8);
            snprintf(buf, size, "%s = %s%s%s", t[i].key, num, unit[0] ? " " : "", unit);
        }
    }
    if (n > 1) {
        size_t len = strlen(buf);
        snprintf(buf + len, size - len, " and %d more", n - 1);
    }
    return n;
}

void tui_params_take_live(gel_config *dst, const gel_config *src)
{
    size_t count;
    const gel_param_desc *t = gel_param_table(&count);
    for (size_t i = 0; i < count; i++)
        if (t[i].apply == GEL_APPLY_LIVE)  /* src's values passed the range checks before */
            gel_param_set(dst, &t[i], gel_param_get(src, &t[i]), NULL);
}
