/* Vertex batches built on the CPU, in output-pixel coordinates (x right, y down), and the
 * shapes the frames are made of. No GL here: thick lines become triangles because the core
 * profile has no wide lines, and doing it ourselves gives per-vertex widths. */
#ifndef GV_GEOM_H
#define GV_GEOM_H

#include <stddef.h>

/* Floats per vertex of each kind of batch. */
enum { GV_SOLID_STRIDE = 6,   /* x, y, r, g, b, a */
       GV_FIELD_STRIDE = 3,   /* x, y, colour-map coordinate (GV_MISSING: no data) */
       GV_TEXT_STRIDE = 8 };  /* x, y, u, v, r, g, b, a */

/* Triangles, three vertices each. An allocation failure sets failed and drops the rest. */
typedef struct {
    float *v;
    size_t n, cap;   /* floats */
    int stride;
    int failed;
} gv_batch;

typedef struct { float r, g, b, a; } gv_rgba;

void gv_batch_init(gv_batch *b, int stride);
void gv_batch_clear(gv_batch *b);
void gv_batch_free(gv_batch *b);
size_t gv_batch_vertices(const gv_batch *b);
/* Appends one vertex of b->stride floats. */
void gv_batch_vertex(gv_batch *b, const float *v);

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

/* A field quad: corners in order (x0,y0) (x1,y1) (x2,y2) (x3,y3) around, with values. */
void gv_field_quad(gv_batch *b, const float *xy, const float *s);

#endif
