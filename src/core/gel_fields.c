#include "gel_fields.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static double *copy_of(const double *v, int n)
{
    double *c = malloc(sizeof(double) * (size_t)n);
    if (c)
        memcpy(c, v, sizeof(double) * (size_t)n);
    return c;
}

int gel_fields_species_rows(const gel_fields *f, int i)
{
    return f->chem->sp[i].mobile ? f->z.n : f->z.n_gel;
}

gel_status gel_fields_alloc(gel_fields *f, int nx, double Lambda, const gel_grid1d *z,
                            const gel_chemistry *chem, gel_error *err)
{
    memset(f, 0, sizeof *f);
    f->nx = nx;
    f->Lambda = Lambda;
    f->chem = chem;
    f->z = (gel_grid1d){ .n_gel = z->n_gel, .n_sup = z->n_sup, .n = z->n };
    f->z.face = copy_of(z->face, z->n + 1);
    f->z.center = copy_of(z->center, z->n);
    f->z.width = copy_of(z->width, z->n);
    size_t all = (size_t)z->n * (size_t)nx, gel = (size_t)z->n_gel * (size_t)nx;
    size_t nodes = (size_t)(z->n_gel + 1) * (size_t)nx;
    f->ux = calloc(nodes, sizeof(double));
    f->uz = calloc(nodes, sizeof(double));
    f->vx = calloc(all, sizeof(double));
    f->vz = calloc(all, sizeof(double));
    f->vx_top = calloc((size_t)nx, sizeof(double));
    f->vz_top = calloc((size_t)nx, sizeof(double));
    f->p = calloc(gel, sizeof(double));
    int ok = f->z.face && f->z.center && f->z.width && f->ux && f->uz && f->vx && f->vz &&
             f->vx_top && f->vz_top && f->p;
    for (int i = 0; i < chem->n; i++)
        ok = (f->sp[i] = calloc((size_t)gel_fields_species_rows(f, i) * (size_t)nx,
                                sizeof(double))) && ok;
    if (!ok) {
        gel_fields_free(f);
        return gel_fail(err, GEL_ENOMEM, NAN, "fields: out of memory");
    }
    return GEL_OK;
}

void gel_fields_free(gel_fields *f)
{
    double **all[] = { &f->ux, &f->uz, &f->vx, &f->vz, &f->vx_top, &f->vz_top, &f->p };
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++) {
        free(*all[i]);
        *all[i] = NULL;
    }
    for (int i = 0; i < GEL_SPECIES_MAX; i++) {
        free(f->sp[i]);
        f->sp[i] = NULL;
    }
    gel_grid1d_free(&f->z);
}

double gel_fields_current_z(const gel_fields *f, int iz, int ix)
{
    const gel_grid1d *z = &f->z;
    size_t nx = (size_t)f->nx;
    if (iz < z->n_gel) {
        double w = (z->center[iz] - z->face[iz]) / z->width[iz];
        return z->center[iz] + (1 - w) * f->uz[(size_t)iz * nx + (size_t)ix] +
               w * f->uz[(size_t)(iz + 1) * nx + (size_t)ix];
    }
    if (!f->finite)
        return z->center[iz];
    double u_top = f->uz[(size_t)z->n_gel * nx + (size_t)ix], alpha = z->face[z->n] - 1.0;
    return 1.0 + u_top + (z->center[iz] - 1.0) * (alpha - u_top) / alpha;
}
