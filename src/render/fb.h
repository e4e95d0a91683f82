/* An off-screen framebuffer with a current OpenGL (core profile, >= 3.3) context.
 * One backend per file (fb_osmesa.c today; an EGL surfaceless one can sit beside it):
 * the drawing code sees only this interface and plain GL calls.
 *
 * The buffer is supersampled: it has (w * ss) x (h * ss) pixels, and fb_read() box-filters
 * each ss x ss block into one output pixel, which anti-aliases lines, text and edges. */
#ifndef GV_FB_H
#define GV_FB_H

#include "gel_error.h"

typedef struct gv_fb gv_fb;

/* A context and buffer for w x h output pixels with ss samples per pixel along each axis. */
gel_status gv_fb_create(int w, int h, int ss, gv_fb **out, gel_error *err);
gel_status gv_fb_make_current(gv_fb *fb, gel_error *err);
/* Finishes drawing and writes w * h * 3 bytes of RGB, top row first. */
void gv_fb_read(gv_fb *fb, unsigned char *rgb);
void gv_fb_destroy(gv_fb **fb);

/* The box filter shared by the backends: src is (w*ss) x (h*ss) RGBA rows, bottom row first
 * (GL's order); dst gets w x h RGB rows, top row first. */
void gv_fb_downsample(const unsigned char *src, int w, int h, int ss, unsigned char *dst);

#endif
