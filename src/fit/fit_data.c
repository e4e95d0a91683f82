#include "fit_data.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "preset.h"

enum { C_T, C_H, C_SH, C_B, C_SB, N_COLS, LINE_MAX_ = 1024 };
static const char *const COL[N_COLS] = { "t", "h", "sigma_h", "bound_cu", "sigma_bound_cu" };

static char *trim(char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    size_t n = strlen(s);
    while (n > 0 && strchr(" \t\r\n", s[n - 1]))
        s[--n] = '\0';
    return s;
}

/* The header: which column is which (map[i]: the field of column i). */
static io_status header(char *line, int *map, int *ncol, int *has, const char *origin,
                        io_error *err)
{
    *ncol = 0;
    for (char *save = NULL, *f = strtok_r(line, ",", &save); f; f = strtok_r(NULL, ",", &save)) {
        f = trim(f);
        int c = 0;
        while (c < N_COLS && strcmp(f, COL[c]) != 0)
            c++;
        if (c == N_COLS)
            return io_fail(err, IO_EINPUT, "%s: unknown column '%s' (known: t, h, sigma_h, "
                           "bound_cu, sigma_bound_cu)", origin, f);
        if (has[c])
            return io_fail(err, IO_EINPUT, "%s: column %s twice", origin, f);
        if (*ncol == N_COLS)
            return io_fail(err, IO_EINPUT, "%s: too many columns", origin);
        has[c] = 1;
        map[(*ncol)++] = c;
    }
    if (!has[C_T] || (!has[C_H] && !has[C_B]))
        return io_fail(err, IO_EINPUT, "%s: the header needs t and h or bound_cu", origin);
    if ((has[C_SH] && !has[C_H]) || (has[C_SB] && !has[C_B]))
        return io_fail(err, IO_EINPUT, "%s: a sigma column without its value column", origin);
    if (has[C_B] && !has[C_SB])
        return io_fail(err, IO_EINPUT, "%s: bound_cu needs its sigma_bound_cu column", origin);
    return IO_OK;
}

static io_status grow(fit_data *d, long *cap, const char *path, io_error *err)
{
    if (d->n < *cap)
        return IO_OK;
    *cap = *cap ? 2 * *cap : 256;
    double **arr[] = { &d->t, &d->y[0], &d->y[1], &d->sigma[0], &d->sigma[1] };
    for (size_t i = 0; i < sizeof arr / sizeof arr[0]; i++) {
        double *p = realloc(*arr[i], (size_t)*cap * sizeof(double));
        if (!p)
            return io_fail(err, IO_EFAIL, "%s: out of memory", path);
        *arr[i] = p;
    }
    long *l = realloc(d->line, (size_t)*cap * sizeof *l);
    if (!l)
        return io_fail(err, IO_EFAIL, "%s: out of memory", path);
    d->line = l;
    return IO_OK;
}

static io_status row(fit_data *d, char *line, const int *map, int ncol, const char *origin,
                     io_error *err)
{
    double v[N_COLS] = { 0, 0, 1, 0, 1 };
    int k = 0;
    char *save = NULL;
    for (char *f = strtok_r(line, ",", &save); f; f = strtok_r(NULL, ",", &save), k++) {
        preset_error perr;
        if (k == ncol)
            return io_fail(err, IO_EINPUT, "%s: more than %d cells", origin, ncol);
        if (preset_parse_number(trim(f), &v[map[k]], &perr) != IO_OK)
            return io_fail(err, IO_EINPUT, "%s: %s: %s", origin, COL[map[k]], perr.msg);
    }
    if (k != ncol)
        return io_fail(err, IO_EINPUT, "%s: %d cells, the header has %d", origin, k, ncol);
    if (d->n > 0 && !(v[C_T] > d->t[d->n - 1]))
        return io_fail(err, IO_EINPUT, "%s: t = %g does not increase (the line before has %g)",
                       origin, v[C_T], d->t[d->n - 1]);
    if (v[C_T] < 0)
        return io_fail(err, IO_EINPUT, "%s: t = %g is before the run starts", origin, v[C_T]);
    if (!(v[C_SH] > 0) || !(v[C_SB] > 0))
        return io_fail(err, IO_EINPUT, "%s: a sigma must be > 0", origin);
    d->t[d->n] = v[C_T];
    d->y[FIT_H][d->n] = v[C_H];
    d->sigma[FIT_H][d->n] = v[C_SH];
    d->y[FIT_BOUND_CU][d->n] = v[C_B];
    d->sigma[FIT_BOUND_CU][d->n] = v[C_SB];
    d->n++;
    return IO_OK;
}

io_status fit_data_load(fit_data *d, const char *path, io_error *err)
{
    memset(d, 0, sizeof *d);
    FILE *f = fopen(path, "r");
    if (!f)
        return io_fail(err, IO_EINPUT, "%s:0: cannot open: %s", path, strerror(errno));
    char line[LINE_MAX_], origin[PRESET_ORIGIN_MAX];
    int map[N_COLS], ncol = 0, has[N_COLS] = { 0 }, have_header = 0;
    long cap = 0, lineno = 0;
    io_status st = IO_OK;
    while (st == IO_OK && fgets(line, sizeof line, f)) {
        lineno++;
        snprintf(origin, sizeof origin, "%.200s:%ld", path, lineno);
        if (!strchr(line, '\n') && !feof(f))
            st = io_fail(err, IO_EINPUT, "%s: line longer than %d characters", origin,
                         LINE_MAX_ - 2);
        char *s = trim(line);
        if (st != IO_OK || s[0] == '#' || s[0] == '\0')
            continue;
        if (!have_header) {
            st = header(s, map, &ncol, has, origin, err);
            have_header = 1;
        } else if ((st = grow(d, &cap, path, err)) == IO_OK) {
            d->line[d->n] = lineno;
            st = row(d, s, map, ncol, origin, err);
        }
    }
    fclose(f);
    if (st == IO_OK && d->n == 0)
        st = io_fail(err, IO_EINPUT, "%s:0: no data rows", path);
    d->have[FIT_H] = has[C_H];
    d->weighted[FIT_H] = has[C_SH];
    d->have[FIT_BOUND_CU] = has[C_B];
    d->weighted[FIT_BOUND_CU] = has[C_SB];
    return st;
}

void fit_data_free(fit_data *d)
{
    free(d->t);
    free(d->line);
    for (int s = 0; s < FIT_SERIES; s++) {
        free(d->y[s]);
        free(d->sigma[s]);
    }
    memset(d, 0, sizeof *d);
}

long fit_data_residuals(const fit_data *d)
{
    return d->n * (d->have[FIT_H] + d->have[FIT_BOUND_CU]);
}
