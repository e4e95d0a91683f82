#include "vtk.h"

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>


struct vtk_series {
    char *dir;
    long n, cap;     /* entries of the collection */
    double *times;
    long *number;    /* file number of each entry: gel_NNNNN.vtr */
    long next;       /* number of the next file */
    const char *provenance;  /* field data of every file (NULL: none) */
};

/* The fields on the output grid: nxp x 1 x nz points, x fastest. */
typedef struct {
    int nxp, nz;
    const gel_chemistry *chem;
    double *x, *z;
    double *sp[GEL_SPECIES_MAX], *p, *ux, *uz;
    double *vel;     /* 3 per point; NULL for a column one point wide (it has no flow) */
} grid_data;

static const char PVD_NAME[] = "gel.pvd";

/* ---- small helpers ---- */

static char *path_in(const char *dir, const char *name)
{
    size_t n = strlen(dir) + strlen(name) + 2;
    char *p = malloc(n);
    if (p)
        snprintf(p, n, "%s/%s", dir, name);
    return p;
}

static int little_endian(void)
{
    const uint16_t one = 1;
    unsigned char first;
    memcpy(&first, &one, 1);
    return first == 1;
}

/* Closes f and renames tmp to path; on any error removes tmp. */
static io_status finish_file(FILE *f, const char *tmp, const char *path, io_error *err)
{
    int bad = ferror(f);
    if (fclose(f) != 0 || bad) {
        int e = errno;
        remove(tmp);
        return io_fail(err, IO_EFAIL, "cannot write %s: %s", tmp, strerror(e));
    }
    if (rename(tmp, path) != 0) {
        int e = errno;
        remove(tmp);
        return io_fail(err, IO_EFAIL, "cannot rename %s to %s: %s", tmp, path,
                        strerror(e));
    }
    return IO_OK;
}

/* ---- base64 ---- */

typedef struct {
    FILE *f;
    unsigned char in[3];
    int n;
} b64;

static const char B64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

static void b64_flush3(b64 *e)
{
    unsigned char *s = e->in;
    char out[4];
    out[0] = B64[s[0] >> 2];
    out[1] = B64[((s[0] & 3) << 4) | (e->n > 1 ? s[1] >> 4 : 0)];
    out[2] = e->n > 1 ? B64[((s[1] & 15) << 2) | (e->n > 2 ? s[2] >> 6 : 0)] : '=';
    out[3] = e->n > 2 ? B64[s[2] & 63] : '=';
    fwrite(out, 1, 4, e->f);
    e->n = 0;
}

static void b64_put(b64 *e, const void *data, size_t len)
{
    const unsigned char *d = data;
    for (size_t i = 0; i < len; i++) {
        e->in[e->n++] = d[i];
        if (e->n == 3)
            b64_flush3(e);
    }
}

static void b64_end(b64 *e)
{
    if (e->n > 0) {
        for (int i = e->n; i < 3; i++)
            e->in[i] = 0;
        b64_flush3(e);
    }
}

/* One DataArray of count tuples of ncomp Float64 values, inline binary: a UInt32 byte count,
 * then the values, encoded together as one base64 stream (VTK's own layout). */
static void write_array(FILE *f, const char *indent, const char *name, int ncomp,
                        const double *v, size_t count)
{
    size_t values = count * (size_t)ncomp;
    uint32_t bytes = (uint32_t)(values * sizeof(double));
    fprintf(f, "%s<DataArray type=\"Float64\" Name=\"%s\"", indent, name);
    if (ncomp > 1)
        fprintf(f, " NumberOfComponents=\"%d\"", ncomp);
    fprintf(f, " format=\"binary\">\n%s  ", indent);
    b64 e = { .f = f };
    b64_put(&e, &bytes, sizeof bytes);
    b64_put(&e, v, values * sizeof(double));
    b64_end(&e);
    fprintf(f, "\n%s</DataArray>\n", indent);
}

/* ---- the fields on the output grid ---- */

static void grid_free(grid_data *g)
{
    double **all[] = { &g->x, &g->z, &g->p, &g->ux, &g->uz, &g->vel };
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++) {
        free(*all[i]);
        *all[i] = NULL;
    }
    for (int i = 0; i < GEL_SPECIES_MAX; i++) {
        free(g->sp[i]);
        g->sp[i] = NULL;
    }
}

static io_status grid_alloc(grid_data *g, const gel_fields *f, io_error *err)
{
    /* A column one point wide is written at both edges, x = 0 and Lambda, so that ParaView
     * shows it as a strip. */
    int nxp = f->nx > 1 ? f->nx : 2;
    size_t np = (size_t)nxp * (size_t)f->z.n;
    *g = (grid_data){ .nxp = nxp, .nz = f->z.n, .chem = f->chem };
    g->x = malloc(sizeof(double) * (size_t)nxp);
    g->z = malloc(sizeof(double) * (size_t)f->z.n);
    double **fields[] = { &g->p, &g->ux, &g->uz };
    int ok = g->x && g->z;
    for (size_t i = 0; i < sizeof fields / sizeof fields[0]; i++)
        ok = (*fields[i] = malloc(sizeof(double) * np)) && ok;
    for (int i = 0; i < f->chem->n; i++)
        ok = (g->sp[i] = malloc(sizeof(double) * np)) && ok;
    if (f->nx > 1)
        ok = (g->vel = calloc(3 * np, sizeof(double))) && ok;
    if (!ok) {
        grid_free(g);
        return io_fail(err, IO_EFAIL, "vtk: out of memory");
    }
    return IO_OK;
}

/* Linear interpolation of face values uf[0..n_gel] (stride nx, column ix) to gel cell iz. */
static double face_to_centre(const gel_grid1d *z, const double *uf, int nx, int ix, int iz)
{
    double f0 = z->face[iz], f1 = z->face[iz + 1];
    double w = (z->center[iz] - f0) / (f1 - f0);
    return (1 - w) * uf[(size_t)iz * (size_t)nx + (size_t)ix] +
           w * uf[(size_t)(iz + 1) * (size_t)nx + (size_t)ix];
}

/* Output point q = (row k, x-point i) from the snapshot's column ix; NaN where the field
 * does not live (bound species, p and u above the gel). */
static void fill_point(const gel_fields *f, grid_data *g, int k, int ix, size_t q)
{
    size_t src = (size_t)k * (size_t)f->nx + (size_t)ix;
    int gel = k < f->z.n_gel;
    for (int i = 0; i < f->chem->n; i++)
        g->sp[i][q] = f->chem->sp[i].mobile || gel ? f->sp[i][src] : NAN;
    g->p[q] = gel ? f->p[src] : NAN;
    g->ux[q] = gel ? face_to_centre(&f->z, f->ux, f->nx, ix, k) : NAN;
    g->uz[q] = gel ? face_to_centre(&f->z, f->uz, f->nx, ix, k) : NAN;
    if (g->vel) {
        g->vel[3 * q] = f->vx[src];
        g->vel[3 * q + 1] = 0;
        g->vel[3 * q + 2] = f->vz[src];
    }
}

/* The snapshot of s on the output grid g (same point order: x fastest). */
static io_status gather(const gel_sim *s, grid_data *g, io_error *err)
{
    gel_fields f;
    gel_error gerr;
    if (gel_sim_fields(s, &f, &gerr) != GEL_OK)
        return io_from_gel(err, IO_EFAIL, &gerr);
    io_status st = grid_alloc(g, &f, err);
    if (st == IO_OK) {
        for (int i = 0; i < g->nxp; i++)
            g->x[i] = i * f.Lambda / (f.nx > 1 ? f.nx : 1);
        for (int k = 0; k < g->nz; k++) {
            g->z[k] = f.z.center[k];
            for (int i = 0; i < g->nxp; i++)
                fill_point(&f, g, k, i % f.nx, (size_t)k * (size_t)g->nxp + (size_t)i);
        }
    }
    gel_fields_free(&f);
    return st;
}

/* ---- files ---- */

/* A String DataArray of one string, binary like the others: VTK stores it NUL-terminated. */
static void write_text(FILE *f, const char *indent, const char *name, const char *text)
{
    uint32_t bytes = (uint32_t)strlen(text) + 1;
    fprintf(f, "%s<DataArray type=\"String\" Name=\"%s\" NumberOfTuples=\"1\" "
               "format=\"binary\">\n%s  ", indent, name, indent);
    b64 e = { .f = f };
    b64_put(&e, &bytes, sizeof bytes);
    b64_put(&e, text, bytes);
    b64_end(&e);
    fprintf(f, "\n%s</DataArray>\n", indent);
}

static void write_vtr(FILE *f, const grid_data *g, double t, const char *provenance)
{
    size_t np = (size_t)g->nxp * (size_t)g->nz;
    const double y0 = 0;
    fprintf(f, "<?xml version=\"1.0\"?>\n"
               "<VTKFile type=\"RectilinearGrid\" version=\"0.1\" byte_order=\"%s\">\n",
            little_endian() ? "LittleEndian" : "BigEndian");
    fprintf(f, "  <RectilinearGrid WholeExtent=\"0 %d 0 0 0 %d\">\n", g->nxp - 1, g->nz - 1);
    fprintf(f, "    <FieldData>\n"
               "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
               "format=\"ascii\">%.17g</DataArray>\n", t);
    if (provenance)
        write_text(f, "      ", "provenance", provenance);
    fprintf(f, "    </FieldData>\n");
    fprintf(f, "    <Piece Extent=\"0 %d 0 0 0 %d\">\n", g->nxp - 1, g->nz - 1);
    fprintf(f, "      <PointData Scalars=\"%s\"%s>\n", g->chem->sp[0].name,
            g->vel ? " Vectors=\"velocity\"" : "");
    const char *in = "        ";
    for (int i = 0; i < g->chem->n; i++)
        write_array(f, in, g->chem->sp[i].name, 1, g->sp[i], np);
    write_array(f, in, "p", 1, g->p, np);
    write_array(f, in, "u_x", 1, g->ux, np);
    write_array(f, in, "u_z", 1, g->uz, np);
    if (g->vel)
        write_array(f, in, "velocity", 3, g->vel, np);
    fprintf(f, "      </PointData>\n      <CellData>\n      </CellData>\n"
               "      <Coordinates>\n");
    write_array(f, in, "x", 1, g->x, (size_t)g->nxp);
    write_array(f, in, "y", 1, &y0, 1);
    write_array(f, in, "z", 1, g->z, (size_t)g->nz);
    fprintf(f, "      </Coordinates>\n    </Piece>\n  </RectilinearGrid>\n</VTKFile>\n");
}

static io_status write_pvd(const vtk_series *v, io_error *err)
{
    char *path = path_in(v->dir, PVD_NAME), *tmp = path_in(v->dir, ".gel.pvd.tmp");
    io_status st = IO_OK;
    FILE *f = path && tmp ? fopen(tmp, "w") : NULL;
    if (!path || !tmp)
        st = io_fail(err, IO_EFAIL, "vtk: out of memory");
    else if (!f)
        st = io_fail(err, IO_EFAIL, "cannot create %s: %s", tmp, strerror(errno));
    else {
        fprintf(f, "<?xml version=\"1.0\"?>\n"
                   "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"%s\">\n"
                   "  <Collection>\n", little_endian() ? "LittleEndian" : "BigEndian");
        for (long i = 0; i < v->n; i++)
            fprintf(f, "    <DataSet timestep=\"%.17g\" group=\"\" part=\"0\" "
                       "file=\"gel_%05ld.vtr\"/>\n", v->times[i], v->number[i]);
        fprintf(f, "  </Collection>\n</VTKFile>\n");
        st = finish_file(f, tmp, path, err);
    }
    free(path);
    free(tmp);
    return st;
}

static io_status add_entry(vtk_series *v, double t, long number, io_error *err)
{
    if (v->n == v->cap) {
        long cap = v->cap ? 2 * v->cap : 64;
        double *times = realloc(v->times, sizeof(double) * (size_t)cap);
        if (times)
            v->times = times;
        long *number_new = times ? realloc(v->number, sizeof(long) * (size_t)cap) : NULL;
        if (!number_new)
            return io_fail(err, IO_EFAIL, "vtk: out of memory");
        v->number = number_new;
        v->cap = cap;
    }
    v->times[v->n] = t;
    v->number[v->n++] = number;
    if (number >= v->next)
        v->next = number + 1;
    return IO_OK;
}

/* The entries of an existing DIR/gel.pvd (as written by write_pvd) up to time t_max. */
static io_status keep_entries(vtk_series *v, double t_max, io_error *err)
{
    char *path = path_in(v->dir, PVD_NAME);
    if (!path)
        return io_fail(err, IO_EFAIL, "vtk: out of memory");
    FILE *f = fopen(path, "r");
    free(path);
    if (!f)
        return IO_OK;  /* no series yet: start one */
    char line[512];
    io_status st = IO_OK;
    while (st == IO_OK && fgets(line, sizeof line, f)) {
        const char *ts = strstr(line, "<DataSet timestep=\""), *fs = strstr(line, "file=\"gel_");
        if (!ts || !fs)
            continue;
        char *end;
        double t = strtod(ts + strlen("<DataSet timestep=\""), &end);
        long number = strtol(fs + strlen("file=\"gel_"), NULL, 10);
        if (*end == '"' && isfinite(t) && t <= t_max && number >= 0)
            st = add_entry(v, t, number, err);
    }
    fclose(f);
    return st;
}

/* ---- the series ---- */

io_status vtk_series_open(const char *dir, double keep_until, vtk_series **out, io_error *err)
{
    *out = NULL;
    struct stat sb;
    if (mkdir(dir, 0777) != 0 && errno != EEXIST)
        return io_fail(err, IO_EINPUT, "cannot create directory %s: %s", dir,
                        strerror(errno));
    if (stat(dir, &sb) != 0 || !S_ISDIR(sb.st_mode))
        return io_fail(err, IO_EINPUT, "%s is not a directory", dir);
    vtk_series *v = calloc(1, sizeof *v);
    if (!v || !(v->dir = malloc(strlen(dir) + 1))) {
        free(v);
        return io_fail(err, IO_EFAIL, "vtk: out of memory");
    }
    strcpy(v->dir, dir);
    if (keep_until >= 0) {
        io_status st = keep_entries(v, keep_until, err);
        if (st != IO_OK) {
            vtk_series_free(&v);
            return st;
        }
    }
    *out = v;
    return IO_OK;
}

void vtk_series_set_provenance(vtk_series *v, const char *text)
{
    v->provenance = text;
}

void vtk_series_free(vtk_series **pv)
{
    vtk_series *v = *pv;
    if (!v)
        return;
    free(v->dir);
    free(v->times);
    free(v->number);
    free(v);
    *pv = NULL;
}

io_status vtk_series_write(vtk_series *v, const gel_sim *s, io_error *err)
{
    grid_data g = { 0 };
    io_status st = gather(s, &g, err);
    if (st != IO_OK)
        return st;
    char name[40], tmpname[48];
    snprintf(name, sizeof name, "gel_%05ld.vtr", v->next);
    snprintf(tmpname, sizeof tmpname, ".%s.tmp", name);
    char *path = path_in(v->dir, name), *tmp = path_in(v->dir, tmpname);
    FILE *f = path && tmp ? fopen(tmp, "w") : NULL;
    double t = gel_sim_time(s);
    if (!path || !tmp)
        st = io_fail(err, IO_EFAIL, "vtk: out of memory");
    else if (!f)
        st = io_fail(err, IO_EFAIL, "cannot create %s: %s", tmp, strerror(errno));
    else {
        write_vtr(f, &g, t, v->provenance);
        st = finish_file(f, tmp, path, err);
    }
    if (st == IO_OK)
        st = add_entry(v, t, v->next, err);
    if (st == IO_OK)
        st = write_pvd(v, err);
    free(path);
    free(tmp);
    grid_free(&g);
    return st;
}
