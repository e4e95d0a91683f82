#include "findfile.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifndef GELVIEW_SHADER_DIR
#define GELVIEW_SHADER_DIR NULL
#endif
#ifndef GELVIEW_SHADER_INSTALL_DIR
#define GELVIEW_SHADER_INSTALL_DIR NULL
#endif

void gv_search_shaders(gv_search *s)
{
    *s = (gv_search){ .dir = { getenv("GELVIEW_SHADERS"), GELVIEW_SHADER_DIR,
                               GELVIEW_SHADER_INSTALL_DIR }, .n = 3 };
}

void gv_search_fonts(gv_search *s)
{
    *s = (gv_search){ .dir = { getenv("GELVIEW_FONT"),
                               "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" }, .n = 2 };
}

static void join(const char *dir, const char *name, char *path, size_t size)
{
    if (name)
        snprintf(path, size, "%s/%s", dir, name);
    else
        snprintf(path, size, "%s", dir);
}

gel_status gv_find_file(const gv_search *s, const char *name, const char *what, char *path,
                        size_t size, gel_error *err)
{
    char tried[sizeof err->msg] = "";
    for (int i = 0; i < s->n; i++) {
        if (!s->dir[i] || !s->dir[i][0])
            continue;
        join(s->dir[i], name, path, size);
        if (access(path, R_OK) == 0)
            return GEL_OK;
        size_t used = strlen(tried);
        snprintf(tried + used, sizeof tried - used, "%s%s", used ? ", " : "", path);
    }
    path[0] = '\0';
    return gel_fail(err, GEL_EINVAL, NAN, "%s%s%s%s not found; tried: %s", what,
                    name ? " '" : "", name ? name : "", name ? "'" : "",
                    tried[0] ? tried : "(no places configured)");
}

char *gv_read_text(const char *path, gel_error *err)
{
    FILE *f = fopen(path, "rb");
    char *text = NULL;
    long n = -1;
    if (f && fseek(f, 0, SEEK_END) == 0 && (n = ftell(f)) >= 0 && fseek(f, 0, SEEK_SET) == 0)
        text = malloc((size_t)n + 1);
    if (text && fread(text, 1, (size_t)n, f) == (size_t)n) {
        text[n] = '\0';
        fclose(f);
        return text;
    }
    gel_fail(err, GEL_EINVAL, NAN, "cannot read %s: %s", path, strerror(errno ? errno : EIO));
    free(text);
    if (f)
        fclose(f);
    return NULL;
}
