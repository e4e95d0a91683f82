/* The OSMesa backend of fb.h: Mesa's software rasterizer (llvmpipe) drawing into our own
 * memory, so no display or GPU is needed. Mesa 25.1 removed OSMesa; fb_egl.c draws the
 * same frames without it.
 *
 * Multisampled: the frame is drawn into a framebuffer object with a multisampled
 * renderbuffer (ss * ss samples), which glBlitFramebuffer resolves into OSMesa's own w x h
 * buffer. On llvmpipe this costs about as much CPU as drawing at 2x2 the size, but the
 * fragment shaders run once per pixel and the resolve runs on llvmpipe's threads instead
 * of a box filter on ours. Where the GL offers fewer samples than ss * ss (llvmpipe has 4:
 * ss = 3 or 4), OSMesa's buffer itself is (w * ss) x (h * ss) and is box-filtered. */
#include "fb_backend.h"

#include <GL/osmesa.h>
#include <math.h>
#include <stddef.h>

static gel_status osmesa_open(gv_fb_ctx *c, gel_error *err)
{
    const int attribs[] = {
        OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
        OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
        OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0,
    };
    if (!(c->ctx = OSMesaCreateContextAttribs(attribs, NULL)))
        return gel_fail(err, GEL_EINVAL, NAN, "OSMesa could not create an OpenGL 3.3 core "
                        "profile context");
    return GEL_OK;
}

static gv_gl_proc osmesa_getproc(const char *name)
{
    return (gv_gl_proc)OSMesaGetProcAddress(name);
}

static gel_status osmesa_bind(gv_fb_ctx *c, gel_error *err)
{
    if (!OSMesaMakeCurrent(c->ctx, c->pixels, GL_UNSIGNED_BYTE, c->bw, c->bh))
        return gel_fail(err, GEL_EINVAL, NAN, "OSMesaMakeCurrent failed");
    return GEL_OK;
}

static int osmesa_max_side(const char **name)
{
    int mw = 0, mh = 0;
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &mw);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &mh);
    *name = "OSMESA_MAX_WIDTH/HEIGHT";
    return mw < mh ? mw : mh;
}

static void osmesa_destroy(gv_fb_ctx *c)
{
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);  /* let go of the buffer */
    OSMesaDestroyContext(c->ctx);
    c->ctx = NULL;
}

const gv_fb_backend gv_fb_osmesa = {
    .name = "osmesa", .slot = 0, .own_buffer = 1, .open = osmesa_open, .getproc = osmesa_getproc,
    .bind = osmesa_bind, .max_side = osmesa_max_side, .destroy = osmesa_destroy,
};
