#include "findfile.h"

#include <errno.h>
#include <fontconfig/fontconfig.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "data_dirs.h"

void gv_search_shaders(gv_search *s)
{
    char dirs[GV_DIRS_MAX][PATH_MAX];
    int n = gv_data_dirs(GV_DIR_DATA, "shaders", dirs);
    s->n = 0;
    s->dir[s->n++] = getenv("GELVIEW_SHADERS");
    for (int i = 0; i < n; i++)
        if (snprintf(s->store[i], sizeof s->store[i], "%s", dirs[i]) < (int)sizeof s->store[i])
            s->dir[s->n++] = s->store[i];
}

/* The file of fontconfig's best match for family into path; 0, or -1 if it has none. */
static int fontconfig_match(const char *family, char *path, size_t size)
{
    FcConfig *config = FcInitLoadConfigAndFonts();
    FcPattern *want = FcNameParse((const FcChar8 *)family), *got = NULL;
    FcResult result;
    FcChar8 *file = NULL;
    if (config && want && FcConfigSubstitute(config, want, FcMatchPattern)) {
        FcDefaultSubstitute(want);
        got = FcFontMatch(config, want, &result);
    }
    int found = got && FcPatternGetString(got, FC_FILE, 0, &file) == FcResultMatch;
    if (found)
        snprintf(path, size, "%s", (const char *)file);
    if (got)
        FcPatternDestroy(got);
    if (want)
        FcPatternDestroy(want);
    if (config)
        FcConfigDestroy(config);
    return found ? 0 : -1;
}

void gv_search_fonts(gv_search *s)
{
    s->n = 0;
    s->dir[s->n++] = getenv("GELVIEW_FONT");
    if (fontconfig_match("DejaVu Sans", s->store[0], sizeof s->store[0]) == 0)
        s->dir[s->n++] = s->store[0];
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
