/* Parts of fb.h that do not depend on the backend: choosing it, the GL entry points, the
 * multisampled target and the limits, reading the frame back, the box filter. */
#include "fb_backend.h"

#include <math.h>
#include <pthread.h>
#include <stddef.h>
#include <stdlib.h>

#include "gel_config.h"
#include "gl.h"

struct gv_fb {
    const gv_fb_backend *be;
    gv_fb_ctx c;              /* c.pixels: the frame read back */
    const gv_gl_table *gl;
    int w, h, ss;
    GLuint fbo, rb;           /* the multisampled target, 0 when supersampling */
    GLuint target, target_rb; /* what the frame resolves into: 0 for the backend's own buffer */
};

/* Not thread-local: LeakSanitizer's tracer crashes on this module's TLS (dlopen'd) in
 * glibc 2.36. Threads drawing at once with different backends would need it. */
const gv_gl_table *gv_gl;

static pthread_mutex_t tables_lock = PTHREAD_MUTEX_INITIALIZER;
static gv_gl_table tables[GV_FB_BACKENDS];
static int tables_loaded[GV_FB_BACKENDS];

static const gv_fb_backend *backend_for(int backend, gel_error *err)
{
    switch (backend) {
#ifdef GV_HAVE_OSMESA
    case GEL_RBACKEND_AUTO:
    case GEL_RBACKEND_OSMESA: return &gv_fb_osmesa;
#else
    case GEL_RBACKEND_OSMESA:
        gel_fail(err, GEL_EINVAL, NAN, "render.backend = osmesa: this gelview was built "
                 "without OSMesa (libosmesa6-dev); render.backend = egl draws without it");
        return NULL;
#endif
#ifdef GV_HAVE_EGL
#ifndef GV_HAVE_OSMESA
    case GEL_RBACKEND_AUTO:
#endif
    case GEL_RBACKEND_EGL: return &gv_fb_egl;
#else
    case GEL_RBACKEND_EGL:
        gel_fail(err, GEL_EINVAL, NAN, "render.backend = egl: this gelview was built "
                 "without EGL (libegl-dev)");
        return NULL;
#endif
    default:
        gel_fail(err, GEL_EINVAL, NAN, "render.backend = %d is not auto, osmesa or egl",
                 backend);
        return NULL;
    }
}

/* The table of GL entry points from the backend's loader; NULL for the missing one. */
static const char *fill_table(const gv_fb_backend *be, gv_gl_table *t)
{
#define GV_GL_LOAD(type, fn)                          \
    if (!(t->fn = (type)be->getproc("gl" #fn))) \
        return "gl" #fn;
    GV_GL_FUNCS(GV_GL_LOAD)
#undef GV_GL_LOAD
    return NULL;
}

/* The backend's table, loaded by its first framebuffer (its context exists). */
static gel_status load_gl(gv_fb *fb, gel_error *err)
{
    int k = fb->be->slot;
    const char *missing = NULL;
    pthread_mutex_lock(&tables_lock);
    if (!tables_loaded[k] && !(missing = fill_table(fb->be, &tables[k])))
        tables_loaded[k] = 1;
    pthread_mutex_unlock(&tables_lock);
    if (missing)
        return gel_fail(err, GEL_EINVAL, NAN, "%s has no OpenGL function %s", fb->be->name,
                        missing);
    gv_gl = fb->gl = &tables[k];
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
    glBindFramebuffer(GL_FRAMEBUFFER, fb->target);
    glDeleteFramebuffers(1, &fb->fbo);
    glDeleteRenderbuffers(1, &fb->rb);
    fb->fbo = fb->rb = 0;
    while (glGetError() != GL_NO_ERROR)
        continue;
    return 0;
}

/* For a backend without a buffer of its own: fb->target, a framebuffer object of bw x bh,
 * bound. */
static gel_status make_target(gv_fb *fb, gel_error *err)
{
    if (fb->target) {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glDeleteFramebuffers(1, &fb->target);
        glDeleteRenderbuffers(1, &fb->target_rb);
    }
    glGenFramebuffers(1, &fb->target);
    glGenRenderbuffers(1, &fb->target_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, fb->target_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, fb->c.bw, fb->c.bh);
    glBindFramebuffer(GL_FRAMEBUFFER, fb->target);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              fb->target_rb);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE ||
        glGetError() != GL_NO_ERROR)
        return gel_fail(err, GEL_EINVAL, NAN, "%s: no framebuffer object of %dx%d pixels",
                        fb->be->name, fb->c.bw, fb->c.bh);
    return GEL_OK;
}

/* The context current on a buffer of bw x bh pixels. */
static gel_status open_buffer(gv_fb *fb, int bw, int bh, gel_error *err)
{
    free(fb->c.pixels);
    fb->c.bw = bw;
    fb->c.bh = bh;
    fb->c.pixels = malloc((size_t)bw * (size_t)bh * 4);
    if (!fb->c.pixels)
        return gel_fail(err, GEL_ENOMEM, NAN, "framebuffer: out of memory");
    gel_status st = fb->be->bind(&fb->c, err);
    return st == GEL_OK && !fb->be->own_buffer ? make_target(fb, err) : st;
}

/* The largest buffer side this context draws into: GL_MAX_VIEWPORT_DIMS, the backend's own
 * limit, and for framebuffer objects GL_MAX_RENDERBUFFER_SIZE; *name gets the one that
 * binds. */
static int max_side(const gv_fb *fb, const char **name)
{
    GLint vp[2] = { 0, 0 }, rb = 0;
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, vp);
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &rb);
    const char *own;
    int m = vp[0] < vp[1] ? vp[0] : vp[1], b = fb->be->max_side(&own);
    *name = "GL_MAX_VIEWPORT_DIMS";
    if (b < m) {
        m = b;
        *name = own;
    }
    if (!fb->be->own_buffer && rb < m) {
        m = rb;
        *name = "GL_MAX_RENDERBUFFER_SIZE";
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
    int side = max_side(fb, &limit);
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

gel_status gv_fb_create(int w, int h, int ss, int backend, gv_fb **out, gel_error *err)
{
    *out = NULL;
    if (w < 1 || h < 1 || ss < 1 || ss > 8)
        return gel_fail(err, GEL_EINVAL, NAN, "frame %dx%d with %d samples per axis is empty "
                        "or has too many samples", w, h, ss);
    const gv_fb_backend *be = backend_for(backend, err);
    if (!be)
        return err->code;
    gv_fb *fb = calloc(1, sizeof *fb);
    if (!fb)
        return gel_fail(err, GEL_ENOMEM, NAN, "framebuffer: out of memory");
    *fb = (gv_fb){ .be = be, .w = w, .h = h, .ss = ss };
    gel_status st = be->open(&fb->c, err);
    if (st == GEL_OK)
        st = load_gl(fb, err);
    if (st == GEL_OK)
        st = open_buffers(fb, err);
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

const char *gv_fb_backend_name(const gv_fb *fb)
{
    return fb->be->name;
}

gel_status gv_fb_make_current(gv_fb *fb, gel_error *err)
{
    if (fb->be->bind(&fb->c, err))
        return err->code;
    gv_gl = fb->gl;
    glBindFramebuffer(GL_FRAMEBUFFER, fb->fbo ? fb->fbo : fb->target);
    return GEL_OK;
}

void gv_fb_read(gv_fb *fb, unsigned char *rgb)
{
    if (fb->fbo) {
        glDisable(GL_SCISSOR_TEST);  /* it would clip the resolve */
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fb->fbo);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fb->target);
        glBlitFramebuffer(0, 0, fb->w, fb->h, 0, 0, fb->w, fb->h, GL_COLOR_BUFFER_BIT,
                          GL_NEAREST);
    }
    if (fb->target) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fb->target);
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
        glReadPixels(0, 0, fb->c.bw, fb->c.bh, GL_RGBA, GL_UNSIGNED_BYTE, fb->c.pixels);
    } else {
        /* OSMesa's buffer holds the frame once the GL is done (and OSMesa copies it there
         * only while its own framebuffer is bound) */
        glFinish();
    }
    glBindFramebuffer(GL_FRAMEBUFFER, fb->fbo ? fb->fbo : fb->target);
    gv_fb_downsample(fb->c.pixels, fb->w, fb->h, fb->c.bw / fb->w, rgb);
}

void gv_fb_destroy(gv_fb **pfb)
{
    gv_fb *fb = *pfb;
    if (!fb)
        return;
    if (fb->c.ctx && (fb->fbo || fb->target) && fb->be->bind(&fb->c, NULL) == GEL_OK) {
        gv_gl = fb->gl;
        GLuint fbos[2] = { fb->fbo, fb->target }, rbs[2] = { fb->rb, fb->target_rb };
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glDeleteFramebuffers(2, fbos);
        glDeleteRenderbuffers(2, rbs);
    }
    if (fb->c.ctx)
        fb->be->destroy(&fb->c);
    free(fb->c.pixels);
    free(fb);
    *pfb = NULL;
}

void gv_fb_downsample(const unsigned char *src, int w, int h, int ss, unsigned char *dst)
{
    size_t stride = (size_t)w * (size_t)ss * 4;
    int n = ss * ss;
    if (ss == 1) {  /* a copy: RGBA to RGB, rows flipped */
        for (int y = 0; y < h; y++) {
            const unsigned char *p = src + (size_t)(h - 1 - y) * stride;
            unsigned char *out = dst + (size_t)y * (size_t)w * 3;
            for (int x = 0; x < w; x++, p += 4, out += 3) {
                out[0] = p[0];
                out[1] = p[1];
                out[2] = p[2];
            }
        }
        return;
    }
    for (int y = 0; y < h; y++) {
        /* output row y (from the top) is made of source rows counted from the bottom */
        const unsigned char *block = src + (size_t)(h - 1 - y) * (size_t)ss * stride;
        unsigned char *out = dst + (size_t)y * (size_t)w * 3;
        for (int x = 0; x < w; x++) {
            unsigned sum[3] = { 0, 0, 0 };
            for (int j = 0; j < ss; j++) {
                const unsigned char *p = block + (size_t)j * stride + (size_t)x * ss * 4;
                for (int i = 0; i < ss; i++, p += 4) {
                    sum[0] += p[0];
                    sum[1] += p[1];
                    sum[2] += p[2];
                }
            }
            for (int c = 0; c < 3; c++)
                out[3 * x + c] = (unsigned char)((sum[c] + (unsigned)n / 2) / (unsigned)n);
        }
    }
}
