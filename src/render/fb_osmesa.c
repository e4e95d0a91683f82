/* The OSMesa backend of fb.h: Mesa's software rasterizer (llvmpipe) drawing into our own
 * memory, so no display or GPU is needed. Mesa 25.1 removed OSMesa; an EGL surfaceless
 * backend (fb_egl.c) would implement the same functions.
 *
 * Multisampled: the frame is drawn into a framebuffer object with a multisampled
 * renderbuffer (ss * ss samples), which glBlitFramebuffer resolves into OSMesa's own w x h
 * buffer. On llvmpipe this costs about as much CPU as drawing at 2x2 the size, but the
 * fragment shaders run once per pixel and the resolve runs on llvmpipe's threads instead
 * of a box filter on ours. Where the GL offers fewer samples than ss * ss (llvmpipe has 4:
 * ss = 3 or 4), OSMesa's buffer itself is (w * ss) x (h * ss) and is box-filtered. */
#include "fb.h"
#include "gl.h"

#include <GL/osmesa.h>
#include <math.h>
#include <stdlib.h>

struct gv_fb {
    OSMesaContext ctx;
    unsigned char *pixels;   /* OSMesa's buffer, bw x bh RGBA, bottom row first */
    int w, h, ss, bw, bh;
    GLuint fbo, rb;          /* the multisampled target, 0 when supersampling */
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

static gel_status bind(gv_fb *fb, gel_error *err)
{
    if (!OSMesaMakeCurrent(fb->ctx, fb->pixels, GL_UNSIGNED_BYTE, fb->bw, fb->bh))
        return gel_fail(err, GEL_EINVAL, NAN, "OSMesaMakeCurrent failed");
    return GEL_OK;
}

/* The multisampled framebuffer object with ss * ss samples (can_multisample says the GL
 * allows it); 0 if the GL still refuses it (then nothing is left behind). */
static int multisample(gv_fb *fb)
{
    GLint n = fb->ss * fb->ss;
    glGenFramebuffers(1, &fb->fbo);
    glGenRenderbuffers(1, &fb->rb);
    glBindRenderbuffer(GL_RENDERBUFFER, fb->rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, n, GL_RGBA8, fb->w, fb->h);
    glBindFramebuffer(GL_FRAMEBUFFER, fb->fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, fb->rb);
    GLint got = 0;
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &got);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE && got >= n &&
        glGetError() == GL_NO_ERROR)
        return 1;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fb->fbo);
    glDeleteRenderbuffers(1, &fb->rb);
    fb->fbo = fb->rb = 0;
    while (glGetError() != GL_NO_ERROR)
        continue;
    return 0;
}

/* Makes the context current on a buffer of bw x bh pixels. */
static gel_status open_buffer(gv_fb *fb, int bw, int bh, gel_error *err)
{
    free(fb->pixels);
    fb->bw = bw;
    fb->bh = bh;
    fb->pixels = malloc((size_t)bw * (size_t)bh * 4);
    if (!fb->pixels)
        return gel_fail(err, GEL_ENOMEM, NAN, "framebuffer: out of memory");
    return bind(fb, err);
}

/* The largest buffer side this context draws into: what OSMesa accepts as a buffer and
 * GL_MAX_VIEWPORT_DIMS; *name gets the one that binds. */
static int max_side(const char **name)
{
    GLint vp[2] = { 0, 0 };
    int mw = 0, mh = 0;
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, vp);
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &mw);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &mh);
    int m = vp[0] < vp[1] ? vp[0] : vp[1];
    *name = "GL_MAX_VIEWPORT_DIMS";
    if (mw < m || mh < m) {
        m = mw < mh ? mw : mh;
        *name = "OSMESA_MAX_WIDTH/HEIGHT";
    }
    return m;
}

/* Whether a frame of w x h with ss * ss samples can be multisampled here: enough samples,
 * and a renderbuffer that large (GL_MAX_SAMPLES, GL_MAX_RENDERBUFFER_SIZE). */
static int can_multisample(const gv_fb *fb, int side)
{
    GLint samples = 0, rb = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &samples);
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &rb);
    int big = fb->w > fb->h ? fb->w : fb->h;
    return fb->ss > 1 && samples >= fb->ss * fb->ss && big <= rb && big <= side;
}

/* The context, current first on 1 x 1 pixels to read the GL's limits, then on the buffer
 * the frame needs; a frame beyond the limits is refused, naming the limit. */
static gel_status open_buffers(gv_fb *fb, gel_error *err)
{
    gel_status st = open_buffer(fb, 1, 1, err);
    if (st != GEL_OK)
        return st;
    const char *limit;
    int side = max_side(&limit);
    if (can_multisample(fb, side)) {
        if ((st = open_buffer(fb, fb->w, fb->h, err)) != GEL_OK || multisample(fb))
            return st;
    }
    long bw = (long)fb->w * fb->ss, bh = (long)fb->h * fb->ss;
    if (bw > side || bh > side)
        return gel_fail(err, GEL_EINVAL, NAN, "frame %dx%d with %d samples per axis needs "
                        "%ldx%ld pixels, beyond this OpenGL's %s of %d", fb->w, fb->h,
                        fb->ss, bw, bh, limit, side);
    return open_buffer(fb, (int)bw, (int)bh, err);
}

gel_status gv_fb_create(int w, int h, int ss, gv_fb **out, gel_error *err)
{
    *out = NULL;
    if (w < 1 || h < 1 || ss < 1 || ss > 8)
        return gel_fail(err, GEL_EINVAL, NAN, "frame %dx%d with %d samples per axis is empty "
                        "or has too many samples", w, h, ss);
    gv_fb *fb = calloc(1, sizeof *fb);
    if (!fb)
        return gel_fail(err, GEL_ENOMEM, NAN, "framebuffer: out of memory");
    *fb = (gv_fb){ .w = w, .h = h, .ss = ss };
    fb->ctx = core_context();
    if (!fb->ctx) {
        gv_fb_destroy(&fb);
        return gel_fail(err, GEL_EINVAL, NAN, "OSMesa could not create an OpenGL 3.3 core "
                        "profile context");
    }
    gel_status st = open_buffers(fb, err);
    if (st != GEL_OK) {
        gv_fb_destroy(&fb);
        return st;
    }
    *out = fb;
    return GEL_OK;
}

int gv_fb_scale(const gv_fb *fb)
{
    return fb->fbo ? 1 : fb->ss;
}

gel_status gv_fb_make_current(gv_fb *fb, gel_error *err)
{
    if (bind(fb, err))
        return err->code;
    if (fb->fbo)
        glBindFramebuffer(GL_FRAMEBUFFER, fb->fbo);
    return GEL_OK;
}

void gv_fb_read(gv_fb *fb, unsigned char *rgb)
{
    if (fb->fbo) {
        glDisable(GL_SCISSOR_TEST);  /* it would clip the resolve */
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fb->fbo);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
        glBlitFramebuffer(0, 0, fb->w, fb->h, 0, 0, fb->w, fb->h, GL_COLOR_BUFFER_BIT,
                          GL_NEAREST);
    }
    /* OSMesa's buffer holds the frame once the GL is done (and OSMesa copies it there only
     * while its own framebuffer is bound) */
    glFinish();
    if (fb->fbo)
        glBindFramebuffer(GL_FRAMEBUFFER, fb->fbo);
    gv_fb_downsample(fb->pixels, fb->w, fb->h, fb->bw / fb->w, rgb);
}

void gv_fb_destroy(gv_fb **pfb)
{
    gv_fb *fb = *pfb;
    if (!fb)
        return;
    if (fb->ctx) {
        if (fb->fbo && bind(fb, NULL) == GEL_OK) {
            glDeleteFramebuffers(1, &fb->fbo);
            glDeleteRenderbuffers(1, &fb->rb);
        }
        OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);  /* let go of the buffer */
        OSMesaDestroyContext(fb->ctx);
    }
    free(fb->pixels);
    free(fb);
    *pfb = NULL;
}
