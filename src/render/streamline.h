/* Evenly spaced streamlines of a 2D vector field (Jobard and Lefer, "Creating evenly-spaced
 * streamlines of arbitrary density", 1997, simplified): seeds on a regular grid, each line
 * traced both ways with RK4 on the unit direction field until it leaves the domain, the
 * flow is too slow, or it comes closer than sep_test * spacing to another line (or to an
 * earlier part of itself, which closes circular orbits). Plain C, no GL: the renderer
 * pushes the velocity into screen coordinates and hands it in as a callback. */
#ifndef GV_STREAMLINE_H
#define GV_STREAMLINE_H

/* The field at (x, y): returns 0 and sets (u, v) inside, nonzero outside the domain. */
typedef int (*gv_field_fn)(void *ctx, double x, double y, double *u, double *v);

typedef struct {
    double x0, y0, x1, y1;  /* the domain */
    double spacing;         /* distance between neighbouring lines */
    double sep_test;        /* a line stops this fraction of spacing from another (0.5) */
    double step;            /* integration step (arc length) */
    double min_speed;       /* a line stops where |(u, v)| is below this */
    int max_points;         /* per direction */
} gv_sl_opts;

/* Points in flow order (the flow runs from point 0 to point n-1), with the speed there. */
typedef struct {
    int n;
    double *x, *y, *speed;
} gv_streamline;

typedef struct {
    gv_streamline *line;
    int n, cap;
} gv_sl_set;

/* Defaults for a domain: spacing 1/20 of its height, step spacing/8. */
void gv_sl_defaults(gv_sl_opts *o, double x0, double y0, double x1, double y1);
/* Traces the lines into out (emptied first). Returns 0, or -1 if memory ran out. */
int gv_streamlines(const gv_sl_opts *o, gv_field_fn f, void *ctx, gv_sl_set *out);
void gv_sl_set_free(gv_sl_set *s);

#endif
