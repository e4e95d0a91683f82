/* An off-screen framebuffer with a current OpenGL (core profile, >= 3.3) context.
 * One backend per file (fb_osmesa.c today; an EGL surfaceless one can sit beside it):
 * the drawing code sees only this interface and plain GL calls.
 *
 * Anti-aliased with ss x ss samples per output pixel: multisampled (a w x h target with
 * ss * ss samples, resolved by the GL) where the GL has that many samples, else
 * supersampled ((w * ss) x (h * ss) pixels, each ss x ss block box-filtered into one output
 * pixel by gv_fb_read). gv_fb_scale says which: the drawing code sets its viewport, scissor
 * boxes and font sizes in framebuffer pixels, gv_fb_scale per output pixel. */
#ifndef GV_FB_H
#define GV_FB_H

#include "gel_error.h"

typedef struct gv_fb gv_fb;

/* A context and buffer for w x h output pixels with ss samples per pixel along each axis. */
gel_status gv_fb_create(int w, int h, int ss, gv_fb **out, gel_error *err);
/* Framebuffer pixels per output pixel along each axis: 1 if multisampled, else ss. */
int gv_fb_scale(const gv_fb *fb);
gel_status gv_fb_make_current(gv_fb *fb, gel_error *err);
/* Finishes drawing and writes w * h * 3 bytes of RGB, top row first. */
void gv_fb_read(gv_fb *fb, unsigned char *rgb);
void gv_fb_destroy(gv_fb **fb);

/* The box filter shared by the backends: src is (w*ss) x (h*ss) RGBA rows, bottom row first
 * (GL's order); dst gets w x h RGB rows, top row first. */
void gv_fb_downsample(const unsigned char *src, int w, int h, int ss, unsigned char *dst);

#endif
