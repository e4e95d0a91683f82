/* The renderer: an off-screen GL context (fb.h), the shaders and fonts, and the two kinds
 * of frame (film.h: the 2D film of Movies S1/S2; column_view.h: the 1D column), drawn into
 * RGB bytes. One renderer per thread; it keeps no state between frames except buffers. */
#ifndef GV_RENDERER_H
#define GV_RENDERER_H

#include "column_view.h"
#include "film.h"
#include "findfile.h"

typedef struct gv_renderer gv_renderer;

typedef struct {
    int width, height;     /* output pixels */
    int supersample;       /* samples per pixel along each axis (anti-aliasing, fb.h) */
    int backend;           /* gel_render_backend (fb.h) */
    const gv_search *shaders, *fonts;   /* NULL: the defaults of findfile.h */
} gv_setup;

gel_status gv_renderer_create(const gv_setup *s, gv_renderer **out, gel_error *err);
void gv_renderer_free(gv_renderer **r);

/* Frames into rgb (width * height * 3 bytes, top row first). */
gel_status gv_render_film(gv_renderer *r, const gel_fields *f, const gv_film_style *st,
                          unsigned char *rgb, gel_error *err);
gel_status gv_render_column(gv_renderer *r, const gv_column *col, unsigned char *rgb,
                            gel_error *err);

/* How the frames are anti-aliased: "multisampled" or "supersampled" (fb.h). */
const char *gv_renderer_antialiasing(const gv_renderer *r);
/* The backend drawing them: "osmesa" or "egl". */
const char *gv_renderer_backend(const gv_renderer *r);

/* Where things are in a frame of this renderer (for tests and overlays). */
void gv_renderer_film_layout(const gv_renderer *r, const gv_film_style *st, gv_film_layout *l);
void gv_renderer_column_layout(const gv_renderer *r, const gv_scale *b_scale,
                               gv_column_layout *l);

#endif
