#include "vtk.h"

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <zlib.h>

struct vtk_series {
    char *dir;
    long n, cap;     /* entries of the collection */
    double *times;
    long *number;    /* file number of each entry: gel_NNNNN.vtm */
    long next;       /* number of the next file */
    const char *provenance;  /* field data of every file (NULL: none) */
};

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

/* ---- compressed arrays: VTK XML's appended raw data, zlib, one block per array ---- */

/* The bytes of the <AppendedData> section of one file, in the order of its DataArrays. */
typedef struct {
    unsigned char *data;
    size_t len, cap;
    int failed;          /* out of memory or a zlib error: the file is not written */
} appended;

static unsigned char *appended_room(appended *ap, size_t more)
{
    if (ap->len + more > ap->cap) {
        size_t cap = 2 * ap->cap + more;
        unsigned char *d = realloc(ap->data, cap);
        if (!d)
            return NULL;
        ap->data = d;
        ap->cap = cap;
    }
    return ap->data + ap->len;
}

/* raw bytes, compressed as VTK's vtkZLibDataCompressor reads them: a UInt32 header
 * (blocks = 1, block size, last block size, compressed size), then the zlib stream.
 * Returns the array's offset in the appended data. */
static size_t appended_add(appended *ap, const void *v, size_t raw)
{
    size_t offset = ap->len;
    uLong bound = compressBound((uLong)raw);
    unsigned char *d = appended_room(ap, 4 * sizeof(uint32_t) + bound);
    uLongf packed = bound;
    if (ap->failed || raw > UINT32_MAX || !d ||
        compress2(d + 4 * sizeof(uint32_t), &packed, (const Bytef *)v, (uLong)raw,
                  Z_BEST_SPEED) != Z_OK) {
        ap->failed = 1;
        return offset;
    }
    uint32_t header[4] = { 1, (uint32_t)raw, (uint32_t)raw, (uint32_t)packed };
    memcpy(d, header, sizeof header);
    ap->len += sizeof header + packed;
    return offset;
}

/* The unit of an array as VTK keeps it: the information key vtkDataArray::UNITS_LABEL,
 * which VTK's XML readers restore (GetInformation()->Get(vtkDataArray::UNITS_LABEL())). */
static void units_label(FILE *f, const char *indent, const char *unit)
{
    fprintf(f, "%s  <InformationKey name=\"UNITS_LABEL\" location=\"vtkDataArray\">%s"
               "</InformationKey>\n%s</DataArray>\n", indent, unit, indent);
}

/* A DataArray element whose values go to the appended data, with its unit. */
static void data_array(FILE *f, appended *ap, const char *name, const char *unit, int ncomp,
                       const float *v, size_t count)
{
    size_t offset = appended_add(ap, v, count * (size_t)ncomp * sizeof(float));
    fprintf(f, "        <DataArray type=\"Float32\" Name=\"%s\"", name);
    if (ncomp > 1)
        fprintf(f, " NumberOfComponents=\"%d\"", ncomp);
    fprintf(f, " format=\"appended\" offset=\"%zu\">\n", offset);
    units_label(f, "        ", unit);
}

/* The field data: the time, and the run's record (provenance.h) as a String array (VTK's
 * strings end with a NUL). */
static void field_data(FILE *f, appended *ap, double t, const char *provenance)
{
    fprintf(f, "    <FieldData>\n"
               "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
               "format=\"ascii\">%.17g\n", t);
    units_label(f, "      ", "tau");
    if (provenance)
        fprintf(f, "      <DataArray type=\"String\" Name=\"provenance\" NumberOfTuples=\"1\" "
                   "format=\"appended\" offset=\"%zu\"/>\n",
                appended_add(ap, provenance, strlen(provenance) + 1));
    fprintf(f, "    </FieldData>\n");
}

static void file_start(FILE *f, appended *ap, const char *type, const char *extent, double t,
                       const char *provenance)
{
    fprintf(f, "<?xml version=\"1.0\"?>\n"
               "<VTKFile type=\"%s\" version=\"0.1\" byte_order=\"%s\" "
               "compressor=\"vtkZLibDataCompressor\">\n", type,
            little_endian() ? "LittleEndian" : "BigEndian");
    fprintf(f, "  <%s WholeExtent=\"%s\">\n", type, extent);
    field_data(f, ap, t, provenance);
    fprintf(f, "    <Piece Extent=\"%s\">\n", extent);
}

static void file_end(FILE *f, const char *type, const appended *ap)
{
    fprintf(f, "    </Piece>\n  </%s>\n  <AppendedData encoding=\"raw\">\n   _", type);
    fwrite(ap->data, 1, ap->len, f);
    fprintf(f, "\n  </AppendedData>\n</VTKFile>\n");
}

/* ---- the two pieces' values ---- */

/* A piece: nxp = nx + 1 columns (the last repeats x = 0 at x = Lambda, closing the periodic
 * seam) times nz rows, x fastest; the arrays in the order they are written. */
typedef struct {
    int nxp, nz;
    float *sp[GEL_SPECIES_MAX], *p, *u, *vel, *points;
} piece;

static void piece_free(piece *pc)
{
    float **all[] = { &pc->p, &pc->u, &pc->vel, &pc->points };
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++) {
        free(*all[i]);
        *all[i] = NULL;
    }
    for (int i = 0; i < GEL_SPECIES_MAX; i++) {
        free(pc->sp[i]);
        pc->sp[i] = NULL;
    }
}

static float *floats(size_t n, int *ok)
{
    float *v = malloc(sizeof(float) * (n ? n : 1));
    *ok = *ok && v;
    return v;
}

/* Value (iz, ix) of a field stored row-major with nx columns. */
static double at(const gel_fields *f, const double *v, int iz, int ix)
{
    return v[(size_t)iz * (size_t)f->nx + (size_t)ix];
}

/* Mobile species k at the interface z = 1: linear between the cell centres either side. */
static double interface_value(const gel_fields *f, int k, int ix)
{
    int g = f->z.n_gel;
    double z0 = f->z.center[g - 1], z1 = f->z.center[g], w = (1.0 - z0) / (z1 - z0);
    return (1 - w) * at(f, f->sp[k], g - 1, ix) + w * at(f, f->sp[k], g, ix);
}

/* The gel's rows: r = 0 the substrate z = 0, r = 1 .. n_gel the cell centres, n_gel + 1 the
 * surface z = 1. Species and p at the boundary rows are the adjacent cell's, except a mobile
 * species at the surface (its interface value); u is exact at both (its faces). */
static int gel_cell(const gel_fields *f, int r)
{
    return r == 0 ? 0 : r > f->z.n_gel ? f->z.n_gel - 1 : r - 1;
}

static void gel_displacement(const gel_fields *f, int r, int ix, double *ux, double *uz)
{
    const gel_grid1d *z = &f->z;
    if (r == 0 || r > z->n_gel) {
        int face = r == 0 ? 0 : z->n_gel;
        *ux = at(f, f->ux, face, ix);
        *uz = at(f, f->uz, face, ix);
        return;
    }
    int c = r - 1;
    double w = (z->center[c] - z->face[c]) / z->width[c];
    *ux = (1 - w) * at(f, f->ux, c, ix) + w * at(f, f->ux, c + 1, ix);
    *uz = (1 - w) * at(f, f->uz, c, ix) + w * at(f, f->uz, c + 1, ix);
}

/* The lab-frame velocity at gel row r: the interface's at the top, none through the
 * impermeable substrate at the bottom. */
static void gel_velocity(const gel_fields *f, int r, int ix, double *vx, double *vz)
{
    int top = r > f->z.n_gel;
    *vx = top ? f->vx_top[ix] : at(f, f->vx, gel_cell(f, r), ix);
    *vz = top ? f->vz_top[ix] : r == 0 ? 0.0 : at(f, f->vz, r - 1, ix);
}

static double gel_row_z(const gel_fields *f, int r)
{
    return r == 0 ? 0.0 : r > f->z.n_gel ? 1.0 : f->z.center[r - 1];
}

static void gel_point(const gel_fields *f, piece *pc, int r, int i, size_t q)
{
    int ix = i % f->nx, top = r > f->z.n_gel;
    for (int k = 0; k < f->chem->n; k++)
        pc->sp[k][q] = (float)(top && f->chem->sp[k].mobile
                                   ? interface_value(f, k, ix)
                                   : at(f, f->sp[k], gel_cell(f, r), ix));
    pc->p[q] = (float)at(f, f->p, gel_cell(f, r), ix);
    double ux, uz, vx, vz, x = i * f->Lambda / f->nx;
    gel_displacement(f, r, ix, &ux, &uz);
    float u[3] = { (float)ux, 0, (float)uz };
    float pt[3] = { (float)(x + ux), 0, (float)(gel_row_z(f, r) + uz) };
    memcpy(pc->u + 3 * q, u, sizeof u);
    memcpy(pc->points + 3 * q, pt, sizeof pt);
    if (pc->vel) {
        gel_velocity(f, r, ix, &vx, &vz);
        float v[3] = { (float)vx, 0, (float)vz };
        memcpy(pc->vel + 3 * q, v, sizeof v);
    }
}

/* The supernatant's rows: r = 0 the gel's deformed surface, r = 1 .. n_sup the cell
 * centres, n_sup + 1 the lid z = 1 + alpha. The surface's displacement fades linearly to
 * none at the lid, so that the rows stay in order and meet the gel's top row exactly; for
 * the finite column that is its cells' own stretch between h and the lid. */
static void sup_position(const gel_fields *f, int r, int ix, double x, float pt[3])
{
    const gel_grid1d *z = &f->z;
    double lid = z->face[z->n], zr = r == 0 ? 1.0 : r > z->n_sup ? lid
                                                      : z->center[z->n_gel + r - 1];
    double w = (lid - zr) / (lid - 1.0);
    pt[0] = (float)(x + w * at(f, f->ux, z->n_gel, ix));
    pt[1] = 0;
    pt[2] = (float)(zr + w * at(f, f->uz, z->n_gel, ix));
}

/* Values: at the surface the interface's, at the lid the top cell's species and no flow
 * (no slip, nothing through it). */
static void sup_point(const gel_fields *f, piece *pc, int r, int i, size_t q)
{
    int ix = i % f->nx, lid = r > f->z.n_sup;
    int cell = lid ? f->z.n - 1 : f->z.n_gel + r - 1;
    for (int k = 0; k < f->chem->n_mobile; k++)
        pc->sp[k][q] = (float)(r == 0 ? interface_value(f, k, ix) : at(f, f->sp[k], cell, ix));
    if (pc->vel) {
        float v[3] = { (float)(r == 0 ? f->vx_top[ix] : lid ? 0 : at(f, f->vx, cell, ix)), 0,
                       (float)(r == 0 ? f->vz_top[ix] : lid ? 0 : at(f, f->vz, cell, ix)) };
        memcpy(pc->vel + 3 * q, v, sizeof v);
    }
    sup_position(f, r, ix, i * f->Lambda / f->nx, pc->points + 3 * q);
}

/* The 1D column (nx = 1) has no flow: no velocity is written for it. */
static io_status piece_alloc(piece *pc, const gel_fields *f, int gel, io_error *err)
{
    int ok = 1, nsp = gel ? f->chem->n : f->chem->n_mobile;
    *pc = (piece){ .nxp = f->nx + 1, .nz = (gel ? f->z.n_gel : f->z.n_sup) + 2 };
    size_t np = (size_t)pc->nxp * (size_t)pc->nz;
    for (int k = 0; k < nsp; k++)
        pc->sp[k] = floats(np, &ok);
    if (f->nx > 1)
        pc->vel = floats(3 * np, &ok);
    pc->points = floats(3 * np, &ok);
    if (gel) {
        pc->p = floats(np, &ok);
        pc->u = floats(3 * np, &ok);
    }
    if (!ok) {
        piece_free(pc);
        return io_fail(err, IO_EFAIL, "vtk: out of memory");
    }
    return IO_OK;
}

static io_status gather(const gel_fields *f, piece *pc, int gel, io_error *err)
{
    io_status st = piece_alloc(pc, f, gel, err);
    if (st != IO_OK)
        return st;
    for (int r = 0; r < pc->nz; r++)
        for (int i = 0; i < pc->nxp; i++) {
            size_t q = (size_t)r * (size_t)pc->nxp + (size_t)i;
            (gel ? gel_point : sup_point)(f, pc, r, i, q);
        }
    return IO_OK;
}

/* ---- files ---- */

static void write_point_data(FILE *f, appended *ap, const gel_fields *fl, const piece *pc,
                             int gel)
{
    size_t np = (size_t)pc->nxp * (size_t)pc->nz;
    fprintf(f, "      <PointData Scalars=\"%s\"%s>\n", fl->chem->sp[0].name,
            pc->vel ? " Vectors=\"velocity\"" : "");
    for (int k = 0; k < (gel ? fl->chem->n : fl->chem->n_mobile); k++)
        data_array(f, ap, fl->chem->sp[k].name, fl->chem->sp[k].unit, 1, pc->sp[k], np);
    if (gel) {
        data_array(f, ap, "p", "pbar", 1, pc->p, np);
        data_array(f, ap, "u", "H", 3, pc->u, np);
    }
    if (pc->vel)
        data_array(f, ap, "velocity", "U0 = H/tau", 3, pc->vel, np);
    fprintf(f, "      </PointData>\n");
}

/* Both pieces as StructuredGrids in deformed coordinates. */
static void write_piece(FILE *f, appended *ap, const gel_fields *fl, const piece *pc, int gel,
                        const char *provenance)
{
    const char *type = "StructuredGrid";
    char extent[64];
    snprintf(extent, sizeof extent, "0 %d 0 0 0 %d", pc->nxp - 1, pc->nz - 1);
    file_start(f, ap, type, extent, fl->t, provenance);
    write_point_data(f, ap, fl, pc, gel);
    fprintf(f, "      <Points>\n");
    data_array(f, ap, "Points", "H", 3, pc->points, (size_t)pc->nxp * (size_t)pc->nz);
    fprintf(f, "      </Points>\n");
    file_end(f, type, ap);
}

/* DIR/name and its temporary DIR/.name.tmp, opened for writing. */
typedef struct {
    char *path, *tmp;
    FILE *f;
} out_file;

static io_status out_open(out_file *o, const char *dir, const char *name, io_error *err)
{
    char tmpname[96];
    snprintf(tmpname, sizeof tmpname, ".%s.tmp", name);
    *o = (out_file){ path_in(dir, name), path_in(dir, tmpname), NULL };
    if (!o->path || !o->tmp)
        return io_fail(err, IO_EFAIL, "vtk: out of memory");
    if (!(o->f = fopen(o->tmp, "w")))
        return io_fail(err, IO_EFAIL, "cannot create %s: %s", o->tmp, strerror(errno));
    return IO_OK;
}

/* Renames the finished file into place (ok), or removes it. */
static io_status out_close(out_file *o, int ok, io_status st, io_error *err)
{
    if (o->f && ok)
        st = finish_file(o->f, o->tmp, o->path, err);
    else if (o->f) {
        fclose(o->f);
        remove(o->tmp);
    }
    free(o->path);
    free(o->tmp);
    return st;
}

static io_status write_piece_file(const vtk_series *v, const char *name, const gel_fields *fl,
                                  int gel, io_error *err)
{
    piece pc;
    out_file o = { 0 };
    io_status st = gather(fl, &pc, gel, err);
    if (st != IO_OK)
        return st;
    appended ap = { 0 };
    if ((st = out_open(&o, v->dir, name, err)) == IO_OK)
        write_piece(o.f, &ap, fl, &pc, gel, v->provenance);
    if (st == IO_OK && ap.failed)
        st = io_fail(err, IO_EFAIL, "vtk: out of memory compressing %s", name);
    st = out_close(&o, st == IO_OK, st, err);
    free(ap.data);
    piece_free(&pc);
    return st;
}

static const char *const PIECE_NAME[2] = { "supernatant", "gel" };

/* Output number n: gel_NNNNN_gel.vts, gel_NNNNN_supernatant.vts, then gel_NNNNN.vtm. */
static io_status write_output(const vtk_series *v, long n, const gel_fields *fl, io_error *err)
{
    const char *dir = v->dir;
    char name[2][64], vtm[32];
    for (int gel = 1; gel >= 0; gel--) {
        snprintf(name[gel], sizeof name[gel], "gel_%05ld_%s.vts", n, PIECE_NAME[gel]);
        io_status st = write_piece_file(v, name[gel], fl, gel, err);
        if (st != IO_OK)
            return st;
    }
    snprintf(vtm, sizeof vtm, "gel_%05ld.vtm", n);
    out_file o;
    io_status st = out_open(&o, dir, vtm, err);
    if (st == IO_OK) {
        fprintf(o.f, "<?xml version=\"1.0\"?>\n"
                     "<VTKFile type=\"vtkMultiBlockDataSet\" version=\"1.0\" byte_order=\"%s\">\n"
                     "  <vtkMultiBlockDataSet>\n",
                little_endian() ? "LittleEndian" : "BigEndian");
        for (int k = 0; k < 2; k++)
            fprintf(o.f, "    <DataSet index=\"%d\" name=\"%s\" file=\"%s\"/>\n", k,
                    PIECE_NAME[1 - k], name[1 - k]);
        fprintf(o.f, "  </vtkMultiBlockDataSet>\n</VTKFile>\n");
    }
    return out_close(&o, st == IO_OK, st, err);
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
                       "file=\"gel_%05ld.vtm\"/>\n", v->times[i], v->number[i]);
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

io_status vtk_series_write(vtk_series *v, const gel_fields *f, io_error *err)
{
    io_status st = write_output(v, v->next, f, err);
    if (st == IO_OK)
        st = add_entry(v, f->t, v->next, err);
    if (st == IO_OK)
        st = write_pvd(v, err);
    return st;
}
