#include "render_load.h"

#include <dlfcn.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "data_dirs.h"

static const char MODULE[] = "libgelview-render.so";

/* The stamp of the core this executable was built with, to compare with the module's. */
static const size_t driver_layout[] = { GV_RENDER_LAYOUT };
static const gv_render_stamp driver_stamp = {
    .version = GELVIEW_VERSION,
    .api = GV_RENDER_API_VERSION,
    .n_layout = (int)(sizeof driver_layout / sizeof driver_layout[0]),
    .layout = driver_layout,
};

static int stamps_equal(const gv_render_stamp *a, const gv_render_stamp *b)
{
    return a->api == b->api && strcmp(a->version, b->version) == 0 &&
           a->n_layout == b->n_layout &&
           memcmp(a->layout, b->layout, (size_t)a->n_layout * sizeof a->layout[0]) == 0;
}

/* "gelview 0.1.0, render API 2, layout 1a2b3c4d": the layout as its FNV-1a hash. */
static void stamp_format(const gv_render_stamp *s, char *buf, size_t size)
{
    uint32_t h = 2166136261u;
    for (int i = 0; i < s->n_layout; i++) {
        for (size_t k = 0, v = s->layout[i]; k < sizeof v; k++, v >>= 8)
            h = (h ^ (v & 0xffu)) * 16777619u;
    }
    snprintf(buf, size, "gelview %.40s, render API %d, layout %08lx (%d entries)", s->version,
             s->api, (unsigned long)h, s->n_layout);
}

/* Why a module of the right API version does not fit this executable, or "" if it does. */
static void stamp_check(const gv_render_stamp *module, char *why, size_t why_size)
{
    why[0] = '\0';
    if (stamps_equal(module, &driver_stamp))
        return;
    char theirs[160], ours[160];
    stamp_format(module, theirs, sizeof theirs);
    stamp_format(&driver_stamp, ours, sizeof ours);
    snprintf(why, why_size, "built for %s; this is %s", theirs, ours);
}

/* dlerror()'s message, without the path it repeats at its start. */
static void dl_why(const char *path, char *why, size_t why_size)
{
    const char *e = dlerror();
    if (!e)
        e = "unknown dlopen error";
    size_t n = strlen(path);
    if (strncmp(e, path, n) == 0 && strncmp(e + n, ": ", 2) == 0)
        e += n + 2;
    snprintf(why, why_size, "%s", e);
}

static const gv_render_api *try_load(const char *path, char *why, size_t why_size)
{
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        dl_why(path, why, why_size);
        return NULL;
    }
    const gv_render_api *(*entry)(void);
    *(void **)(&entry) = dlsym(h, GV_RENDER_API_SYMBOL);
    const gv_render_api *api = entry ? entry() : NULL;
    if (!api || api->version != GV_RENDER_API_VERSION)
        snprintf(why, why_size, "not a gelview renderer of API version %d", GV_RENDER_API_VERSION);
    else
        stamp_check(api->stamp, why, why_size);
    if (why[0]) {
        dlclose(h);
        return NULL;
    }
    return api; /* kept loaded for the life of the process */
}

/* The paths to try: $GELVIEW_RENDER_MODULE alone if set, else the module directories
 * (data_dirs.h). Returns their count. */
static int candidates(char paths[GV_DIRS_MAX][PATH_MAX + 64])
{
    const char *env = getenv("GELVIEW_RENDER_MODULE");
    if (env && *env) {
        snprintf(paths[0], sizeof paths[0], "%s", env);
        return 1;
    }
    char dirs[GV_DIRS_MAX][PATH_MAX];
    int n = gv_data_dirs(GV_DIR_MODULE, NULL, dirs), k = 0;
    for (int i = 0; i < n; i++)
        k += snprintf(paths[k], sizeof paths[k], "%s/%s", dirs[i], MODULE) < (int)sizeof paths[k];
    return k;
}

const gv_render_api *render_load(gel_error *err)
{
    static const gv_render_api *loaded; /* the driver's cache, not solver state */
    if (loaded)
        return loaded;
    char paths[GV_DIRS_MAX][PATH_MAX + 64], why[GV_DIRS_MAX][512];
    int n = candidates(paths);
    for (int i = 0; i < n; i++)
        if ((loaded = try_load(paths[i], why[i], sizeof why[i])))
            return loaded;
    static const char NONE[] = "no usable renderer module, tried:";
    if (n == 1)
        gel_fail(err, GEL_EINVAL, NAN, "%s %s (%s)", NONE, paths[0], why[0]);
    else
        gel_fail(err, GEL_EINVAL, NAN, "%s %s (%s); %s (%s)", NONE, paths[0], why[0], paths[1],
                 why[1]);
    return NULL;
}
