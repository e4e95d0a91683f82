#include "film_support.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

gel_config film_strong(int nx)
{
    gel_config c;
    gel_config_defaults(&c);
    c.dimension = 2;
    c.grid.nx = nx;
    c.front.Gamma = 8000;
    c.front.z0 = 1.04158;
    c.front.dip_depth = 0.03158;
    c.front.dip_width = 0.02;
    return c;
}

gel_config film_weak(int nx)
{
    gel_config c = film_strong(nx);
    c.front.phi_i = 6e-5;
    c.event.time = 8.4;
    c.event.phi_i = 3e-4;
    c.run.t_end = 24;
    return c;
}

gel2d *film_create_or_die(const gel_config *cfg)
{
    gel2d *s;
    gel_error err;
    if (gel2d_create(cfg, &s, &err) != GEL_OK) {
        fprintf(stderr, "gel2d_create: %s\n", err.msg);
        exit(1);
    }
    return s;
}

void film_advance_or_die(gel2d *s, double t)
{
    gel_error err;
    if (gel2d_advance(s, t, &err) != GEL_OK) {
        fprintf(stderr, "run failed at t = %g: %s\n", err.t, err.msg);
        exit(1);
    }
}

double film_spread(const gel2d *s, double *x_max)
{
    int nx = gel2d_config(s)->grid.nx;
    double *h = malloc(sizeof *h * (size_t)nx);
    if (!h)
        exit(1);
    gel2d_height_profile(s, h);
    int im = nx / 2;
    double lo = h[0];
    for (int j = nx / 2; j < nx; j++) /* right half; the left one mirrors it */
        if (h[j] > h[im])
            im = j;
    for (int j = 0; j < nx; j++)
        lo = fmin(lo, h[j]);
    double spread = h[im] - lo;
    for (int j = 0; j < nx; j++)
        spread = fmax(spread, h[j] - lo);
    if (x_max)
        *x_max = (double)im / nx;
    free(h);
    return spread;
}
