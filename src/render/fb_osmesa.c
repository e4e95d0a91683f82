/* The OSMesa backend of fb.h: Mesa's software rasterizer (llvmpipe) drawing into our own
 * memory, so no display or GPU is needed. Mesa 25.1 removed OSMesa; an EGL surfaceless
 * backend (fb_egl.c) would implement the same four functions. */
#include "fb.h"

#include <GL/osmesa.h>
#include <math.h>
#include <stdlib.h>

struct gv_fb {
    OSMesaContext ctx;
    unsigned char *pixels;   /* (w*ss) x (h*ss) RGBA, bottom row first */
    int w, h, ss;
};

static OSMesaContext core_context(void)
{
    const int attribs[] = {
        OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
        OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
        OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0,
    };
    return OSMesaCreateContextAttribs(attribs, NULL);
}

gel_status gv_fb_create(int w, int h, int ss, gv_fb **out, gel_error *err)
{
    *out = NULL;
    if (w < 1 || h < 1 || ss < 1 || ss > 8 || (long)w * ss > 16384 || (long)h * ss > 16384)
        return gel_fail(err, GEL_EINVAL, NAN, "frame %dx%d with %d samples per axis is too "
                        "large or empty", w, h, ss);
    gv_fb *fb = calloc(1, sizeof *fb);
    if (!fb)
        return gel_fail(err, GEL_ENOMEM, NAN, "framebuffer: out of memory");
    *fb = (gv_fb){ .w = w, .h = h, .ss = ss };
    fb->pixels = malloc((size_t)w * ss * (size_t)h * ss * 4);
    fb->ctx = fb->pixels ? core_context() : NULL;
    if (!fb->ctx) {
        int nomem = !fb->pixels;
        gv_fb_destroy(&fb);
        return nomem ? gel_fail(err, GEL_ENOMEM, NAN, "framebuffer: out of memory")
                     : gel_fail(err, GEL_EINVAL, NAN, "OSMesa could not create an OpenGL 3.3 "
                                "core profile context");
    }
    *out = fb;
    return gv_fb_make_current(fb, err);
}

gel_status gv_fb_make_current(gv_fb *fb, gel_error *err)
{
    if (!OSMesaMakeCurrent(fb->ctx, fb->pixels, GL_UNSIGNED_BYTE, fb->w * fb->ss,
                           fb->h * fb->ss))
        return gel_fail(err, GEL_EINVAL, NAN, "OSMesaMakeCurrent failed");
    return GEL_OK;
}

void gv_fb_read(gv_fb *fb, unsigned char *rgb)
{
    glFinish();  /* OSMesa draws straight into fb->pixels; wait until it has */
    gv_fb_downsample(fb->pixels, fb->w, fb->h, fb->ss, rgb);
}

void gv_fb_destroy(gv_fb **pfb)
{
    gv_fb *fb = *pfb;
    if (!fb)
        return;
    if (fb->ctx) {
        OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);  /* let go of the buffer */
        OSMesaDestroyContext(fb->ctx);
    }
    free(fb->pixels);
    free(fb);
    *pfb = NULL;
}
