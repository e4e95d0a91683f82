/* An off-screen framebuffer with a current OpenGL (core profile, >= 3.3) context, from one
 * of two backends (render.backend): OSMesa (fb_osmesa.c), Mesa's software rasterizer drawing
 * into our memory, or EGL on Mesa's surfaceless platform (fb_egl.c), which stays when OSMesa
 * is gone (Mesa 25.1 removed it). Both draw with llvmpipe where there is no GPU; the drawing
 * code sees only this interface and plain GL calls (gl.h).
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

/* A context and buffer for w x h output pixels with ss samples per pixel along each axis,
 * from the backend (gel_render_backend; auto: OSMesa where this build has it, else EGL). A
 * backend this build lacks, or that cannot make a core-profile context, fails naming it. */
gel_status gv_fb_create(int w, int h, int ss, int backend, gv_fb **out, gel_error *err);
/* Framebuffer pixels per output pixel along each axis: 1 if multisampled, else ss. */
int gv_fb_scale(const gv_fb *fb);
/* "osmesa" or "egl". */
const char *gv_fb_backend_name(const gv_fb *fb);
gel_status gv_fb_make_current(gv_fb *fb, gel_error *err);
/* Finishes drawing and writes w * h * 3 bytes of RGB, top row first. */
void gv_fb_read(gv_fb *fb, unsigned char *rgb);
void gv_fb_destroy(gv_fb **fb);

/* The box filter shared by the backends: src is (w*ss) x (h*ss) RGBA rows, bottom row first
 * (GL's order); dst gets w x h RGB rows, top row first. */
void gv_fb_downsample(const unsigned char *src, int w, int h, int ss, unsigned char *dst);

#endif
