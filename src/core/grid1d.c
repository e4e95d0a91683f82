#include "grid1d.h"

#include <math.h>
#include <stdlib.h>

/* Sum of first * q^k for k < n. */
static double geometric_sum(double first, double q, int n)
{
    if (fabs(q - 1.0) < 1e-12)
        return first * n;
    return first * (pow(q, n) - 1.0) / (q - 1.0);
}

double gel_geometric_ratio(double first, int n, double length)
{
    /* The sum grows monotonically with q: bisect on [lo, hi]. */
    double lo = 1e-6, hi = 1.0;
    while (geometric_sum(first, hi, n) < length)
        hi *= 2.0;
    for (int it = 0; it < 200; it++) {
        double mid = 0.5 * (lo + hi);
        if (geometric_sum(first, mid, n) < length)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

static void fill_geometric(double *face, int n, double start, double first, double q, double end)
{
    double w = first, z = start;
    face[0] = start;
    for (int i = 1; i < n; i++) {
        z += w;
        face[i] = z;
        w *= q;
    }
    face[n] = end; /* exact end, free of round-off */
}

gel_status gel_grid1d_build(const gel_grid_opts *o, double alpha, gel_grid1d *g, gel_error *err)
{
    int ng = o->gel_cells, ns = o->sup_cells, n = ng + ns;
    if (ng < 2 || ns < 2 || !(o->sup_first > 0) || !(alpha > 0) || !(o->gel_ratio > 0))
        return gel_fail(err, GEL_EINVAL, NAN, "grid: need >= 2 cells per domain and positive sizes");
    *g = (gel_grid1d){ .n_gel = ng, .n_sup = ns, .n = n };
    g->face = malloc(sizeof(double) * (size_t)(n + 1));
    g->center = malloc(sizeof(double) * (size_t)n);
    g->width = malloc(sizeof(double) * (size_t)n);
    if (!g->face || !g->center || !g->width) {
        gel_grid1d_free(g);
        return gel_fail(err, GEL_ENOMEM, NAN, "grid: out of memory");
    }
    /* Gel: bottom/top size ratio gel_ratio, i.e. cells shrink by q toward the interface. */
    double q_gel = pow(1.0 / o->gel_ratio, 1.0 / (ng - 1));
    double first_gel = 1.0 / geometric_sum(1.0, q_gel, ng);
    fill_geometric(g->face, ng, 0.0, first_gel, q_gel, 1.0);
    double q_sup = gel_geometric_ratio(o->sup_first, ns, alpha);
    fill_geometric(g->face + ng, ns, 1.0, o->sup_first, q_sup, 1.0 + alpha);
    for (int i = 0; i < n; i++) {
        g->width[i] = g->face[i + 1] - g->face[i];
        g->center[i] = 0.5 * (g->face[i] + g->face[i + 1]);
    }
    return GEL_OK;
}

void gel_grid1d_free(gel_grid1d *g)
{
    free(g->face);
    free(g->center);
    free(g->width);
    g->face = g->center = g->width = NULL;
}
