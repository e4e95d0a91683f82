#include "profiles.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "csv.h"

static const profile_column table[] = {
    { 1, "t", "tau", "the output time" },
    { 1, "z", "H", "the cell centre's height in the column's coordinates (the gel 0 < z < 1 "
                   "undeformed, the supernatant above)" },
    { 3, "z_current", "H", "finite strain only: the cell centre's current height (z is then "
                           "the reference coordinate Z; the gel at Z + u_z, the supernatant "
                           "stretched between h and the lid)" },
    { 1, "b", "volume fraction", "bound copper (gel cells only)" },
    { 1, "beta", "volume fraction", "bound acid, COOH (gel cells only)" },
    { 1, "c", "volume fraction", "free copper" },
    { 1, "a", "volume fraction", "free acid" },
    { 1, "u_z", "H", "the gel's displacement, interpolated linearly from its faces (gel cells "
                     "only)" },
    { 1, "p", "pbar", "pore pressure (gel cells only)" },
    { 2, "t", "tau", "the output time" },
    { 2, "x", "H", "the point x_i = i Lambda / nx, i = 0 .. nx-1" },
    { 2, "h", "H", "the gel's height 1 + u_z at z = 1 (the CSV's h is its average over the "
                   "centre band)" },
    { 2, "bound_cu", "volume fraction x H", "integral of b over the gel, 0 < z < 1" },
    { 2, "bound_acid", "volume fraction x H", "integral of beta over the gel, 0 < z < 1" },
    { 2, "vx_interface", "U0 = H/tau", "lab-frame fluid velocity at the interface z = 1 (V = "
                                       "q there): x component, along the surface" },
    { 2, "vz_interface", "U0 = H/tau", "the same, z component: > 0 out of the gel" },
};

/* How each column's value is found, in the order of the table. */
typedef enum { V_T, V_X, V_Z, V_ZC, V_H, V_INTEGRAL, V_SPECIES, V_UZ, V_P, V_VX_TOP, V_VZ_TOP } value_kind;
static const struct {
    value_kind kind;
    const char *species;   /* V_INTEGRAL, V_SPECIES: the species' name (species.h) */
} how[] = {
    { V_T, NULL }, { V_Z, NULL }, { V_ZC, NULL }, { V_SPECIES, "b" }, { V_SPECIES, "beta" }, { V_SPECIES, "c" },
    { V_SPECIES, "a" }, { V_UZ, NULL }, { V_P, NULL },
    { V_T, NULL }, { V_X, NULL }, { V_H, NULL }, { V_INTEGRAL, "b" }, { V_INTEGRAL, "beta" },
    { V_VX_TOP, NULL }, { V_VZ_TOP, NULL },
};
_Static_assert(sizeof how / sizeof how[0] == sizeof table / sizeof table[0],
               "every profile column says how its value is found");

struct profiles {
    FILE *f;
    char *path;
    int dimension;
    char *buf;             /* one output's lines */
    size_t len, cap;
};

const profile_column *profiles_table(size_t *count)
{
    *count = sizeof table / sizeof table[0];
    return table;
}

/* ---- one output's text ---- */

static int append(profiles *p, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static int append(profiles *p, const char *fmt, ...)
{
    for (;;) {
        va_list ap;
        va_start(ap, fmt);
        int k = vsnprintf(p->buf + p->len, p->cap - p->len, fmt, ap);
        va_end(ap);
        if (k < 0)
            return -1;
        if ((size_t)k < p->cap - p->len) {
            p->len += (size_t)k;
            return 0;
        }
        size_t cap = 2 * p->cap + (size_t)k;
        char *more = realloc(p->buf, cap);
        if (!more)
            return -1;
        p->buf = more;
        p->cap = cap;
    }
}

/* Species name's value at gel-or-column cell iz, column ix; 0 if it has none there. */
static int species_at(const gel_fields *f, const char *name, int iz, int ix, double *v)
{
    int k = gel_chemistry_find(f->chem, name);
    if (k < 0 || iz >= gel_fields_species_rows(f, k))
        return 0;
    *v = f->sp[k][(size_t)iz * (size_t)f->nx + (size_t)ix];
    return 1;
}

static double integral_over_gel(const gel_fields *f, const char *name, int ix)
{
    double sum = 0, v;
    for (int iz = 0; iz < f->z.n_gel; iz++)
        if (species_at(f, name, iz, ix, &v))
            sum += f->z.width[iz] * v;
    return sum;
}

/* Column c's value at point i (2D: x point i; 1D: cell i); 0 if it has none there. */
static int value(const gel_fields *f, size_t c, int i, double *v)
{
    const gel_grid1d *z = &f->z;
    int nx = f->nx, gel = i < z->n_gel;
    switch (how[c].kind) {
    case V_T: *v = f->t; return 1;
    case V_X: *v = i * f->Lambda / nx; return 1;
    case V_Z: *v = z->center[i]; return 1;
    case V_ZC: *v = gel_fields_current_z(f, i, 0); return 1;
    case V_H: *v = 1.0 + f->uz[(size_t)z->n_gel * (size_t)nx + (size_t)i]; return 1;
    case V_INTEGRAL: *v = integral_over_gel(f, how[c].species, i); return 1;
    case V_SPECIES: return species_at(f, how[c].species, i, 0, v);
    case V_UZ: {
        double w = gel ? (z->center[i] - z->face[i]) / z->width[i] : 0;
        *v = gel ? (1 - w) * f->uz[i] + w * f->uz[i + 1] : 0;
        return gel;
    }
    case V_P: *v = gel ? f->p[i] : 0; return gel;
    case V_VX_TOP: *v = f->vx_top[i]; return 1;
    case V_VZ_TOP: *v = f->vz_top[i]; return 1;
    }
    return 0;
}

/* Layout 3, the finite-strain column, is the column's with its extra rows. */
static int shown(const profiles *p, size_t c)
{
    return table[c].dimension == p->dimension || (p->dimension == 3 && table[c].dimension == 1);
}

int profiles_layout(const gel_config *cfg)
{
    return cfg->dimension == 1 && cfg->model.mechanics == GEL_MECH_FINITE ? 3 : cfg->dimension;
}

static int format_output(profiles *p, const gel_fields *f)
{
    int points = p->dimension == 2 ? f->nx : f->z.n;
    size_t n = sizeof table / sizeof table[0];
    p->len = 0;
    for (int i = 0; i < points; i++) {
        const char *sep = "";
        for (size_t c = 0; c < n; c++) {
            double v;
            if (!shown(p, c))
                continue;
            if (append(p, "%s", sep) || (value(f, c, i, &v) && append(p, "%.12g", v)))
                return -1;
            sep = ",";
        }
        if (append(p, "\n"))
            return -1;
    }
    return 0;
}

static int format_header(profiles *p)
{
    const char *sep = "";
    p->len = 0;
    for (size_t c = 0; c < sizeof table / sizeof table[0]; c++) {
        if (!shown(p, c))
            continue;
        if (append(p, "%s%s", sep, table[c].name))
            return -1;
        sep = ",";
    }
    return append(p, "\n");
}

/* ---- the file ---- */

/* A resumed run's file: checks the header and cuts it back after the last line with
 * t <= keep_until. Returns IO_OK with p->f open for appending. */
static io_status continue_file(profiles *p, double keep_until, io_error *err)
{
    FILE *f = fopen(p->path, "r");
    if (!f)
        return io_fail(err, IO_EFAIL, "cannot open %s: %s", p->path, strerror(errno));
    char *line = NULL;
    size_t size = 0;
    ssize_t got = getline(&line, &size, f);
    int same = got >= 0 && (size_t)got == p->len && memcmp(line, p->buf, p->len) == 0;
    off_t keep = (off_t)(got > 0 ? got : 0);
    while (same && (got = getline(&line, &size, f)) > 0 && line[got - 1] == '\n' &&
           strtod(line, NULL) <= keep_until)
        keep += (off_t)got;
    free(line);
    fclose(f);
    if (!same)
        return io_fail(err, IO_EINPUT, "%s is not a profiles file of this run (its header "
                       "differs): name a new file (or remove it)", p->path);
    if (truncate(p->path, keep) != 0 || !(p->f = fopen(p->path, "a")))
        return io_fail(err, IO_EFAIL, "cannot cut back %s: %s", p->path, strerror(errno));
    return IO_OK;
}

static io_status open_file(profiles *p, double keep_until, io_error *err)
{
    if (format_header(p))
        return io_fail(err, IO_EFAIL, "profiles: out of memory");
    if (keep_until >= 0 && access(p->path, F_OK) == 0)
        return continue_file(p, keep_until, err);
    if (!(p->f = fopen(p->path, "w")))
        return io_fail(err, IO_EFAIL, "cannot create %s: %s", p->path, strerror(errno));
    return csv_write_whole(p->f, p->path, p->buf, p->len, err);
}

io_status profiles_open(const char *path, int dimension, double keep_until, profiles **out,
                        io_error *err)
{
    *out = NULL;
    profiles *p = calloc(1, sizeof *p);
    if (!p || !(p->path = strdup(path)) || !(p->buf = malloc(p->cap = 4096))) {
        if (p)
            free(p->path);
        free(p);
        return io_fail(err, IO_EFAIL, "profiles: out of memory");
    }
    p->dimension = dimension;
    io_status st = open_file(p, keep_until, err);
    if (st != IO_OK) {
        io_error ignored;
        profiles_close(&p, &ignored);
        return st;
    }
    *out = p;
    return IO_OK;
}

io_status profiles_write(profiles *p, const gel_fields *f, io_error *err)
{
    if (format_output(p, f))
        return io_fail(err, IO_EFAIL, "profiles: out of memory");
    return csv_write_whole(p->f, p->path, p->buf, p->len, err);
}

io_status profiles_comment(profiles *p, const char *text, io_error *err)
{
    return csv_write_comment(p->f, p->path, text, err);
}

io_status profiles_close(profiles **pp, io_error *err)
{
    profiles *p = *pp;
    if (!p)
        return IO_OK;
    io_status st = IO_OK;
    if (p->f && fclose(p->f) != 0)
        st = io_fail(err, IO_EFAIL, "cannot write %s: %s", p->path, strerror(errno));
    free(p->path);
    free(p->buf);
    free(p);
    *pp = NULL;
    return st;
}
