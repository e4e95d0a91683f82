#include "render_load.h"

#include <dlfcn.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifndef GELVIEW_MODULE_INSTALL_DIR
#define GELVIEW_MODULE_INSTALL_DIR "/usr/local/lib/gelview"
#endif

static const char MODULE[] = "libgelview-render.so";

/* Directory of the running executable, from /proc/self/exe. */
static int exe_dir(char *buf, size_t size)
{
    ssize_t n = readlink("/proc/self/exe", buf, size - 1);
    if (n <= 0)
        return -1;
    buf[n] = '\0';
    char *slash = strrchr(buf, '/');
    if (!slash)
        return -1;
    *slash = '\0';
    return 0;
}

static const gv_render_api *try_load(const char *path, char *why, size_t why_size)
{
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        snprintf(why, why_size, "%s", dlerror());
        return NULL;
    }
    const gv_render_api *(*entry)(void);
    *(void **)(&entry) = dlsym(h, GV_RENDER_API_SYMBOL);
    const gv_render_api *api = entry ? entry() : NULL;
    if (!api || api->version != GV_RENDER_API_VERSION) {
        snprintf(why, why_size, "%.300s: not a gelview renderer of version %d", path,
                 GV_RENDER_API_VERSION);
        dlclose(h);
        return NULL;
    }
    return api; /* kept loaded for the life of the process */
}

const gv_render_api *render_load(gel_error *err)
{
    static const gv_render_api *loaded; /* the driver's cache, not solver state */
    if (loaded)
        return loaded;
    char dir[PATH_MAX], paths[3][PATH_MAX + 64], why[3][512];
    const char *env = getenv("GELVIEW_RENDER_MODULE");
    int n = 0;
    if (env && *env)
        snprintf(paths[n++], sizeof paths[0], "%s", env);
    if (exe_dir(dir, sizeof dir) == 0)
        snprintf(paths[n++], sizeof paths[0], "%s/%s", dir, MODULE);
    snprintf(paths[n++], sizeof paths[0], "%s/%s", GELVIEW_MODULE_INSTALL_DIR, MODULE);
    for (int i = 0; i < n; i++)
        if ((loaded = try_load(paths[i], why[i], sizeof why[i])))
            return loaded;
    char msg[sizeof err->msg] = "renderer module not found, tried:";
    for (int i = 0; i < n; i++) {
        size_t used = strlen(msg);
        snprintf(msg + used, sizeof msg - used, " %.120s (%.60s)%s", paths[i], why[i], i + 1 < n ? ";" : "");
    }
    gel_fail(err, GEL_EINVAL, NAN, "%s", msg);
    return NULL;
}
