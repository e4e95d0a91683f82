#include "shipped_presets.h"

#include <dirent.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "data_dirs.h"
#include "suggest.h"

typedef struct {
    struct dirent **names;
    int n;
} dir_names;

static const char *next_name(void *ctx, size_t i)
{
    const dir_names *d = ctx;
    return (int)i < d->n ? d->names[i]->d_name : NULL;
}

static int is_preset(const struct dirent *d);

/* " (did you mean 'X'?)" for the shipped preset nearest arg, or "". */
static void name_hint(const char *dir, const char *arg, char *buf, size_t size)
{
    dir_names d = { NULL, 0 };
    d.n = scandir(dir, &d.names, is_preset, alphasort);
    buf[0] = '\0';
    if (d.n <= 0)
        return;
    suggest_hint(arg, next_name, &d, buf, size);
    for (int k = 0; k < d.n; k++)
        free(d.names[k]);
    free(d.names);
}

io_status shipped_preset_path(const char *arg, char path[PATH_MAX], io_error *err)
{
    char dirs[GV_DIRS_MAX][PATH_MAX];
    snprintf(path, PATH_MAX, "%s", arg);
    if (strchr(arg, '/') || access(arg, F_OK) == 0 || !arg[0])
        return IO_OK;  /* the file as given (or preset_load's own error for it) */
    int n = gv_data_dirs(GV_DIR_DATA, "presets", dirs);
    for (int i = 0; i < n; i++) {
        char candidate[PATH_MAX];
        if (snprintf(candidate, sizeof candidate, "%s/%s", dirs[i], arg) < PATH_MAX &&
            access(candidate, R_OK) == 0) {
            memcpy(path, candidate, PATH_MAX);
            return IO_OK;
        }
    }
    char hint[PATH_MAX + 32] = "";
    if (n > 0)
        name_hint(dirs[0], arg, hint, sizeof hint);
    return io_fail(err, IO_EINPUT, "%s:0: cannot open: no such file, nor a shipped preset of "
                   "that name%s (gelview --list-presets)", arg, hint);
}

/* The description from a preset's first line, "; gelview preset: ...", or "". */
static void describe(const char *path, char *buf, size_t size)
{
    static const char TAG[] = "; gelview preset: ";
    char line[256] = "";
    FILE *f = fopen(path, "r");
    if (f && fgets(line, sizeof line, f) && strncmp(line, TAG, sizeof TAG - 1) == 0)
        snprintf(buf, size, "%s", line + sizeof TAG - 1);
    else
        buf[0] = '\0';
    buf[strcspn(buf, "\r\n")] = '\0';
    if (f)
        fclose(f);
}

static int is_preset(const struct dirent *d)
{
    return d->d_name[0] != '.';
}

static void list_dir(FILE *f, const char *dir, struct dirent **names, int n)
{
    for (int i = 0; i < n; i++) {
        char path[PATH_MAX], what[256];
        struct stat st;
        if (snprintf(path, sizeof path, "%s/%s", dir, names[i]->d_name) < PATH_MAX &&
            stat(path, &st) == 0 && S_ISREG(st.st_mode)) {
            describe(path, what, sizeof what);
            fprintf(f, "%-16s %s\n", names[i]->d_name, what);
        }
    }
}

io_status shipped_presets_list(FILE *f, io_error *err)
{
    char dirs[GV_DIRS_MAX][PATH_MAX];
    int n = gv_data_dirs(GV_DIR_DATA, "presets", dirs);
    for (int i = 0; i < n; i++) {
        struct dirent **names;
        int count = scandir(dirs[i], &names, is_preset, alphasort);
        if (count < 0)
            continue;
        list_dir(f, dirs[i], names, count);
        for (int k = 0; k < count; k++)
            free(names[k]);
        free(names);
        return IO_OK;
    }
    return io_fail(err, IO_EFAIL, "gelview: no presets directory: tried %s%s%s", dirs[0],
                   n > 1 ? ", " : "", n > 1 ? dirs[1] : "");
}
