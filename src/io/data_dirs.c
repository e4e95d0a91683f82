#include "data_dirs.h"

#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* meson.build sets GELVIEW_DATA_DIR and GELVIEW_MODULE_DIR, the configured directories,
 * and GELVIEW_REL_DATA_DIR and GELVIEW_REL_MODULE_DIR, the same relative to bindir ("" when
 * either is absolute outside the prefix). */
static const char MARKER[] = "gelview-uninstalled";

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

/* The source tree named by the marker beside the executable, if this is the build tree. */
static int source_tree(const char *exe, char *buf, size_t size)
{
    char path[PATH_MAX + sizeof MARKER];
    snprintf(path, sizeof path, "%s/%s", exe, MARKER);
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    int ok = fgets(buf, (int)size, f) != NULL;
    fclose(f);
    buf[strcspn(buf, "\n")] = '\0';
    return ok && buf[0] == '/' ? 0 : -1;
}

/* dir/rel/sub into out; 0, or -1 if it does not fit. */
static int join(char *out, const char *dir, const char *rel, const char *sub)
{
    int n = snprintf(out, PATH_MAX, "%s%s%s%s%s", dir, rel[0] ? "/" : "", rel, sub ? "/" : "",
                     sub ? sub : "");
    return n < PATH_MAX ? 0 : -1;
}

static int same_dir(const char *a, const char *b)
{
    struct stat sa, sb;
    return stat(a, &sa) == 0 && stat(b, &sb) == 0 && sa.st_dev == sb.st_dev &&
           sa.st_ino == sb.st_ino;
}

int gv_data_dirs(gv_dir_kind kind, const char *sub, char dirs[GV_DIRS_MAX][PATH_MAX])
{
    char exe[PATH_MAX], src[PATH_MAX];
    int have_exe = exe_dir(exe, sizeof exe) == 0, n = 0;
    if (have_exe && source_tree(exe, src, sizeof src) == 0)
        return join(dirs[0], kind == GV_DIR_DATA ? src : exe, "", sub) == 0;
    const char *rel = kind == GV_DIR_DATA ? GELVIEW_REL_DATA_DIR : GELVIEW_REL_MODULE_DIR;
    const char *configured = kind == GV_DIR_DATA ? GELVIEW_DATA_DIR : GELVIEW_MODULE_DIR;
    if (have_exe && rel[0] && join(dirs[n], exe, rel, sub) == 0)
        n++;
    /* the same directory twice (the copy runs from its prefix): once is enough */
    if (join(dirs[n], configured, "", sub) == 0 && !(n && same_dir(dirs[0], dirs[n])))
        n++;
    return n;
}
