/* Indexed vertex batches built on the CPU, in output-pixel coordinates (x right, y down),
 * gridded fields, and the shapes the frames are made of. No GL here: thick lines become
 * triangles because the core profile has no wide lines, and doing it ourselves gives
 * per-vertex widths. */
#ifndef GV_GEOM_H
#define GV_GEOM_H

#include <stddef.h>

/* Floats per vertex of each kind of batch. */
enum { GV_SOLID_STRIDE = 6,   /* x, y, r, g, b, a */
       GV_FIELD_STRIDE = 3,   /* x, y, colour-map coordinate (GV_MISSING: no data) */
       GV_TEXT_STRIDE = 8,    /* x, y, u, v, r, g, b, a */
       GV_GRID_STRIDE = 4 };  /* x, y, u, v (coordinates into a gv_grid's values) */

/* Indexed triangles: vertices of `stride` floats, and three vertex indices per triangle
 * (shared vertices are stored once: a mesh of quads or a thick polyline costs about 2
 * vertices per point instead of 6). An allocation failure sets failed and drops the rest. */
typedef struct {
    float *v;
    size_t n, cap;   /* floats */
    unsigned *idx;
    size_t ni, capi; /* indices */
    int stride;
    int failed;
} gv_batch;

typedef struct { float r, g, b, a; } gv_rgba;

void gv_batch_init(gv_batch *b, int stride);
void gv_batch_clear(gv_batch *b);
void gv_batch_free(gv_batch *b);
size_t gv_batch_vertices(const gv_batch *b);
/* Appends one vertex of b->stride floats; returns its index. */
unsigned gv_batch_vertex(gv_batch *b, const float *v);
/* Appends the triangle of vertices i0, i1, i2. */
void gv_batch_tri(gv_batch *b, unsigned i0, unsigned i1, unsigned i2);
/* Appends the two triangles of quad i0 i1 i2 i3 (in order around). */
void gv_batch_quad(gv_batch *b, unsigned i0, unsigned i1, unsigned i2, unsigned i3);

void gv_solid_tri(gv_batch *b, float x0, float y0, float x1, float y1, float x2, float y2,
                  gv_rgba c);
void gv_solid_rect(gv_batch *b, float x0, float y0, float x1, float y1, gv_rgba c);
/* A polyline of n points with a width per point (NULL: all `width`), mitred joins
 * (limited, so sharp turns do not spike). */
void gv_polyline(gv_batch *b, const float *x, const float *y, const float *w, int n,
                 float width, gv_rgba c);
void gv_line(gv_batch *b, float x0, float y0, float x1, float y1, float width, gv_rgba c);
/* A filled arrowhead with its tip at (x, y), pointing along (dx, dy), length len. */
void gv_arrowhead(gv_batch *b, float x, float y, float dx, float dy, float len, gv_rgba c);

/* A field sampled from a grid of colour-map coordinates (w x h values, row 0 first, shown
 * as a float texture with bilinear interpolation between them) by textured quads: few
 * large triangles where a mesh would need two per cell. */
typedef struct {
    float *s;
    int w, h;
    size_t cap;
    gv_batch quads;   /* GV_GRID_STRIDE */
} gv_grid;

void gv_grid_init(gv_grid *g);
void gv_grid_free(gv_grid *g);
/* Empties the quads and gives the grid w x h values (uninitialized); NULL if out of memory
 * (then quads.failed is set). */
float *gv_grid_reset(gv_grid *g, int w, int h);
/* The texture coordinates of value (col, row): the texel's centre. */
float gv_grid_u(const gv_grid *g, double col);
float gv_grid_v(const gv_grid *g, double row);

/* A field quad: corners in order (x0,y0) (x1,y1) (x2,y2) (x3,y3) around, with values. */
void gv_field_quad(gv_batch *b, const float *xy, const float *s);

#endif
