/* The EGL backend of fb.h: Mesa's surfaceless platform (EGL_MESA_platform_surfaceless),
 * which needs no display, window or GPU (llvmpipe draws without one). The context has no
 * surface at all (EGL_KHR_surfaceless_context): the frame is drawn into framebuffer objects
 * and read back with glReadPixels, the multisampled target resolved into a plain one first.
 *
 * libEGL is opened (dlopen) by the first EGL framebuffer, not linked, so that a run on
 * OSMesa neither loads it (with GLVND's dispatch) nor needs it installed.
 *
 * The surfaceless display is one per process, shared by every context on it: it is
 * initialized by the first framebuffer and kept to the end, never terminated, since
 * eglTerminate would end other threads' contexts on it, and it unloads Mesa's driver, which
 * then leaves a few allocations behind that LeakSanitizer can no longer attribute. */
#include "fb_backend.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>
#include <limits.h>
#include <math.h>
#include <pthread.h>
#include <string.h>

/* X(type, name): the EGL function egl<name>. */
#define EGL_FUNCS(X) \
    X(PFNEGLBINDAPIPROC, BindAPI) \
    X(PFNEGLCHOOSECONFIGPROC, ChooseConfig) \
    X(PFNEGLCREATECONTEXTPROC, CreateContext) \
    X(PFNEGLDESTROYCONTEXTPROC, DestroyContext) \
    X(PFNEGLGETERRORPROC, GetError) \
    X(PFNEGLGETPLATFORMDISPLAYPROC, GetPlatformDisplay) \
    X(PFNEGLGETPROCADDRESSPROC, GetProcAddress) \
    X(PFNEGLINITIALIZEPROC, Initialize) \
    X(PFNEGLMAKECURRENTPROC, MakeCurrent) \
    X(PFNEGLQUERYSTRINGPROC, QueryString) \
    X(PFNEGLRELEASETHREADPROC, ReleaseThread)

static struct {
#define EGL_MEMBER(type, name) type name;
    EGL_FUNCS(EGL_MEMBER)
#undef EGL_MEMBER
} egl;

#define eglBindAPI egl.BindAPI
#define eglChooseConfig egl.ChooseConfig
#define eglCreateContext egl.CreateContext
#define eglDestroyContext egl.DestroyContext
#define eglGetError egl.GetError
#define eglGetPlatformDisplay egl.GetPlatformDisplay
#define eglGetProcAddress egl.GetProcAddress
#define eglInitialize egl.Initialize
#define eglMakeCurrent egl.MakeCurrent
#define eglQueryString egl.QueryString
#define eglReleaseThread egl.ReleaseThread

static pthread_mutex_t display_lock = PTHREAD_MUTEX_INITIALIZER;
static EGLDisplay display = EGL_NO_DISPLAY;
static void *libegl;

/* libEGL's functions (display_lock held). */
static gel_status load_egl(gel_error *err)
{
    if (libegl)
        return GEL_OK;
    void *h = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
    if (!h)
        return gel_fail(err, GEL_EINVAL, NAN, "render.backend = egl: %s (apt-get install "
                        "libegl1 libegl-mesa0)", dlerror());
#define EGL_LOAD(type, name)                                                       \
    if (!(*(void **)&egl.name = dlsym(h, "egl" #name))) {                        \
        dlclose(h);                                                                \
        return gel_fail(err, GEL_EINVAL, NAN, "libEGL.so.1 has no egl" #name);   \
    }
    EGL_FUNCS(EGL_LOAD)
#undef EGL_LOAD
    libegl = h;
    return GEL_OK;
}

static int has_extension(EGLDisplay d, const char *name)
{
    const char *all = eglQueryString(d, EGL_EXTENSIONS);
    size_t n = strlen(name);
    for (const char *p = all; p && (p = strstr(p, name)); p += n)
        if ((p == all || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
            return 1;
    return 0;
}

/* The surfaceless display, initialized. */
static gel_status display_open(gel_error *err)
{
    pthread_mutex_lock(&display_lock);
    gel_status st = load_egl(err);
    if (st == GEL_OK && display == EGL_NO_DISPLAY) {
        if (!has_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless"))
            st = gel_fail(err, GEL_EINVAL, NAN, "EGL has no surfaceless platform "
                          "(EGL_MESA_platform_surfaceless: Mesa's libegl-mesa0)");
        else if ((display = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA,
                                                  EGL_DEFAULT_DISPLAY, NULL)) == EGL_NO_DISPLAY ||
                 !eglInitialize(display, NULL, NULL)) {
            st = gel_fail(err, GEL_EINVAL, NAN, "EGL could not initialize the surfaceless "
                          "display (error 0x%x)", (unsigned)eglGetError());
            display = EGL_NO_DISPLAY;
        }
    }
    pthread_mutex_unlock(&display_lock);
    return st;
}

/* No config where EGL allows it (EGL_KHR_no_config_context), else one for pbuffers, which
 * the surfaceless platform has (the context never gets one). */
static EGLConfig config(gel_error *err)
{
    if (has_extension(display, "EGL_KHR_no_config_context"))
        return EGL_NO_CONFIG_KHR;
    const EGLint want[] = { EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                            EGL_OPENGL_BIT, EGL_NONE };
    EGLConfig c = NULL;
    EGLint n = 0;
    if (!eglChooseConfig(display, want, &c, 1, &n) || n < 1) {
        gel_fail(err, GEL_EINVAL, NAN, "EGL has no OpenGL config on the surfaceless display");
        return NULL;
    }
    return c;
}

static gel_status egl_context(gv_fb_ctx *c, gel_error *err)
{
    if (!has_extension(display, "EGL_KHR_surfaceless_context"))
        return gel_fail(err, GEL_EINVAL, NAN, "EGL cannot make a context current without a "
                        "surface (EGL_KHR_surfaceless_context)");
    EGLConfig cfg = config(err);
    if (!cfg && !has_extension(display, "EGL_KHR_no_config_context"))
        return err->code;
    const EGLint attribs[] = {
        EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE,
    };
    if (!eglBindAPI(EGL_OPENGL_API) ||
        (c->ctx = eglCreateContext(display, cfg, EGL_NO_CONTEXT, attribs)) == EGL_NO_CONTEXT) {
        c->ctx = NULL;
        return gel_fail(err, GEL_EINVAL, NAN, "EGL could not create an OpenGL 3.3 core "
                        "profile context (error 0x%x)", (unsigned)eglGetError());
    }
    return GEL_OK;
}

static gel_status egl_bind(gv_fb_ctx *c, gel_error *err)
{
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, c->ctx))
        return gel_fail(err, GEL_EINVAL, NAN, "eglMakeCurrent failed (error 0x%x)",
                        (unsigned)eglGetError());
    return GEL_OK;
}

static gel_status egl_open(gv_fb_ctx *c, gel_error *err)
{
    gel_status st = display_open(err);
    if (st != GEL_OK)
        return st;
    if ((st = egl_context(c, err)) != GEL_OK)
        return st;
    return egl_bind(c, err);
}

static gv_gl_proc egl_getproc(const char *name)
{
    return (gv_gl_proc)eglGetProcAddress(name);
}

/* The frame's framebuffer objects, renderbuffers, are the GL's to limit. */
static int egl_max_side(const char **name)
{
    *name = "EGL";
    return INT_MAX;
}

static void egl_destroy(gv_fb_ctx *c)
{
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display, c->ctx);
    c->ctx = NULL;
    eglReleaseThread();
}

const gv_fb_backend gv_fb_egl = {
    .name = "egl", .slot = 1, .own_buffer = 0, .open = egl_open, .getproc = egl_getproc,
    .bind = egl_bind, .max_side = egl_max_side, .destroy = egl_destroy,
};
