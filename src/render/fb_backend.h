/* What a backend of fb.h provides (fb_osmesa.c, fb_egl.c): a context, made current. The GL
 * work common to both (the GL's entry points, the multisampled target, the limits, reading
 * the frame back) is fb_common.c's; the backends include no GL header of ours, since
 * osmesa.h brings GL/gl.h's own declarations. */
#ifndef GV_FB_BACKEND_H
#define GV_FB_BACKEND_H

#include "fb.h"

typedef struct {
    void *ctx;                /* the backend's context */
    unsigned char *pixels;    /* bw x bh RGBA, bottom row first */
    int bw, bh;
} gv_fb_ctx;

typedef void (*gv_gl_proc)(void);

enum { GV_FB_BACKENDS = 2 };

typedef struct {
    const char *name;
    int slot;                 /* 0 .. GV_FB_BACKENDS - 1: its table of GL entry points */
    /* 1: the context draws into c->pixels itself (OSMesa); 0: it has no buffer of its own
     * (EGL without a surface), and the frame is drawn into framebuffer objects. */
    int own_buffer;
    gel_status (*open)(gv_fb_ctx *c, gel_error *err);   /* sets c->ctx */
    gv_gl_proc (*getproc)(const char *name);
    /* Makes the context current, on c->pixels (bw x bh) if own_buffer. */
    gel_status (*bind)(gv_fb_ctx *c, gel_error *err);
    /* The backend's own limit on a buffer side, and its name (the context is current). */
    int (*max_side)(const char **name);
    void (*destroy)(gv_fb_ctx *c);
} gv_fb_backend;

#ifdef GV_HAVE_OSMESA
extern const gv_fb_backend gv_fb_osmesa;
#endif
#ifdef GV_HAVE_EGL
extern const gv_fb_backend gv_fb_egl;
#endif

#endif
