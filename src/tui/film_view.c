#include "film_view.h"

#include <stdlib.h>
#include <string.h>

static const char *const profile_names[TUI_PROFILES] = { "b", "beta", "c", "a" };

const char *tui_film_profile_name(int k, int utf8)
{
    return utf8 && k == 1 ? "β" : profile_names[k];
}

void tui_film_free(tui_film *f)
{
    double **all[] = { &f->h, &f->cu, &f->flow, &f->b, &f->zc, &f->prof[0], &f->prof[1],
                       &f->prof[2], &f->prof[3] };
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
        free(*all[i]);
    *f = (tui_film){ 0 };
}

/* Arrays for nx points and nz gel cells, kept when the sizes are the same. */
static int film_alloc(tui_film *f, int nx, int nz)
{
    if (f->h && f->nx == nx && f->nz == nz)
        return 0;
    tui_film_free(f);
    f->nx = nx;
    f->nz = nz;
    size_t x = (size_t)nx, z = (size_t)nz;
    f->h = malloc(x * sizeof(double));
    f->cu = malloc(x * sizeof(double));
    f->flow = malloc(x * sizeof(double));
    f->b = malloc(x * z * sizeof(double));
    f->zc = malloc(z * sizeof(double));
    int ok = f->h && f->cu && f->flow && f->b && f->zc;
    for (int k = 0; k < TUI_PROFILES; k++)
        ok = (f->prof[k] = malloc(z * sizeof(double))) && ok;
    if (!ok)
        tui_film_free(f);
    return ok ? 0 : -1;
}

static void fill(tui_film *f, const gel_fields *g, const int sp[TUI_PROFILES])
{
    int nx = g->nx, nz = g->z.n_gel;
    const double *b = g->sp[sp[0]];
    for (int ix = 0; ix < nx; ix++) {
        double cu = 0;
        for (int iz = 0; iz < nz; iz++)
            cu += g->z.width[iz] * b[(size_t)iz * nx + ix];
        f->h[ix] = 1.0 + g->uz[(size_t)nz * nx + ix];
        f->cu[ix] = cu;
        f->flow[ix] = g->vz_top[ix];
    }
    memcpy(f->b, b, sizeof(double) * (size_t)nx * nz);
    memcpy(f->zc, g->z.center, sizeof(double) * (size_t)nz);
    for (int k = 0; k < TUI_PROFILES; k++)
        for (int iz = 0; iz < nz; iz++)
            f->prof[k][iz] = g->sp[sp[k]][(size_t)iz * nx + nx / 2];
}

gel_status tui_film_take(tui_film *f, const gel_sim *s, gel_error *err)
{
    gel_fields g;
    gel_status st = gel_sim_fields(s, &g, err);
    if (st != GEL_OK)
        return st;
    int sp[TUI_PROFILES];
    for (int k = 0; k < TUI_PROFILES; k++)
        if ((sp[k] = gel_chemistry_find(g.chem, profile_names[k])) < 0)
            st = gel_fail(err, GEL_EINVAL, g.t, "the model has no species %s", profile_names[k]);
    if (st == GEL_OK && film_alloc(f, g.nx, g.z.n_gel))
        st = gel_fail(err, GEL_ENOMEM, g.t, "out of memory for the panel's view of the fields");
    if (st == GEL_OK) {
        fill(f, &g, sp);
        f->t = g.t;
        f->Lambda = g.Lambda;
        f->phi_star = gel_sim_config(s)->model.phi_star;
    }
    gel_fields_free(&g);
    return st;
}

int tui_film_copy(tui_film *dst, const tui_film *src)
{
    if (!src->h) {
        tui_film_free(dst);
        return 0;
    }
    if (film_alloc(dst, src->nx, src->nz))
        return -1;
    size_t x = (size_t)src->nx, z = (size_t)src->nz;
    memcpy(dst->h, src->h, x * sizeof(double));
    memcpy(dst->cu, src->cu, x * sizeof(double));
    memcpy(dst->flow, src->flow, x * sizeof(double));
    memcpy(dst->b, src->b, x * z * sizeof(double));
    memcpy(dst->zc, src->zc, z * sizeof(double));
    for (int k = 0; k < TUI_PROFILES; k++)
        memcpy(dst->prof[k], src->prof[k], z * sizeof(double));
    dst->Lambda = src->Lambda;
    dst->t = src->t;
    dst->phi_star = src->phi_star;
    return 0;
}
