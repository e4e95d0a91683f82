/* realpath */
#define _DEFAULT_SOURCE
#include "out_paths.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* What a path names: an existing object, or a name not yet taken in an existing directory. */
typedef struct {
    int exists;
    struct stat st;      /* the object (links followed), or the directory it would be in */
    char name[256];      /* the last component when !exists */
    int located;         /* parent and base are known (a file's, links followed) */
    struct stat parent;  /* the directory the file is or would be in */
    char base[256];      /* its name there */
} identity;

/* The directory part of path ("." if none), malloc'ed. */
static char *dir_of(const char *path)
{
    const char *slash = strrchr(path, '/');
    if (!slash)
        return strdup(".");
    return strndup(path, slash == path ? 1 : (size_t)(slash - path));
}

static io_status refuse(io_error *err, const out_path *p, const char *why)
{
    return io_fail(err, IO_EINPUT, "%s %s: %s", p->option, p->path, why);
}

/* A new object's directory: must exist; its identity and the name. */
static io_status identify_new(const out_path *p, identity *id, io_error *err)
{
    const char *slash = strrchr(p->path, '/');
    const char *name = slash ? slash + 1 : p->path;
    char *dir = dir_of(p->path);
    if (!dir)
        return io_fail(err, IO_EFAIL, "out of memory");
    int ok = stat(dir, &id->st) == 0 && S_ISDIR(id->st.st_mode);
    int e = errno;
    free(dir);
    if (!ok)
        return io_fail(err, IO_EINPUT, "%s %s: no such directory (%s)", p->option, p->path,
                       strerror(e == 0 ? ENOTDIR : e));
    if (!*name || strcmp(name, ".") == 0 || strcmp(name, "..") == 0 || strlen(name) >= sizeof id->name)
        return refuse(err, p, "not a file name");
    snprintf(id->name, sizeof id->name, "%s", name);
    id->exists = 0;
    return IO_OK;
}

static io_status identify(const out_path *p, identity *id, io_error *err)
{
    struct stat ls;
    memset(id, 0, sizeof *id);
    if (lstat(p->path, &ls) != 0) {
        if (errno != ENOENT)
            return io_fail(err, IO_EINPUT, "%s %s: %s", p->option, p->path, strerror(errno));
        if (p->kind == OUT_INPUT)
            return io_fail(err, IO_EINPUT, "%s %s: cannot open: %s", p->option, p->path,
                           strerror(ENOENT));
        return identify_new(p, id, err);
    }
    if (S_ISLNK(ls.st_mode) && p->kind == OUT_REPLACED)
        return refuse(err, p, "is a symbolic link (a checkpoint replaces its path: name the "
                      "file itself)");
    if (stat(p->path, &id->st) != 0)
        return refuse(err, p, "is a symbolic link to nothing (name the file itself)");
    id->exists = 1;
    int is_dir = S_ISDIR(id->st.st_mode), is_reg = S_ISREG(id->st.st_mode);
    if (p->kind == OUT_DIR && !is_dir)
        return refuse(err, p, "exists and is not a directory");
    if ((p->kind == OUT_FILE || p->kind == OUT_REPLACED) && !is_reg)
        return refuse(err, p, is_dir ? "is a directory" : "is not a regular file (a device, "
                      "FIFO or socket): gelview writes only regular files");
    return IO_OK;
}

static int same(const identity *a, const identity *b)
{
    return a->exists == b->exists && a->st.st_dev == b->st.st_dev &&
           a->st.st_ino == b->st.st_ino && (a->exists || strcmp(a->name, b->name) == 0);
}

/* Whether a file can be created where p will be written: creates and removes a uniquely
 * named empty file in that directory. */
static io_status probe(const out_path *p, const identity *id, io_error *err)
{
    char *dir = p->kind == OUT_DIR && id->exists ? strdup(p->path) : dir_of(p->path);
    size_t n = dir ? strlen(dir) + 32 : 0;
    char *tmp = dir ? malloc(n) : NULL;
    if (!tmp) {
        free(dir);
        return io_fail(err, IO_EFAIL, "out of memory");
    }
    snprintf(tmp, n, "%s/.gelview-probe-XXXXXX", dir);
    int fd = mkstemp(tmp);
    int e = errno;
    if (fd >= 0) {
        close(fd);
        unlink(tmp);
    }
    io_status st = fd >= 0 ? IO_OK
                           : io_fail(err, IO_EINPUT, "%s %s: cannot write in %s: %s", p->option,
                                     p->path, dir, strerror(e));
    free(tmp);
    free(dir);
    return st;
}

/* An existing file written in place must open for writing (without changing it). */
static io_status probe_existing(const out_path *p, io_error *err)
{
    FILE *f = fopen(p->path, "r+");
    if (!f)
        return io_fail(err, IO_EINPUT, "%s %s: cannot write: %s", p->option, p->path,
                       strerror(errno));
    fclose(f);
    return IO_OK;
}

/* Where a file is, links followed: its directory's identity and its name there, so that a
 * file inside an output directory is found however it is spelled. */
static void locate(const out_path *p, identity *id)
{
    char *real = id->exists ? realpath(p->path, NULL) : NULL;
    const char *path = real ? real : p->path;
    const char *slash = strrchr(path, '/');
    char *dir = dir_of(path);
    const char *base = slash ? slash + 1 : path;
    id->located = dir && strlen(base) < sizeof id->base && stat(dir, &id->parent) == 0;
    if (id->located)
        snprintf(id->base, sizeof id->base, "%s", base);
    free(dir);
    free(real);
}

/* Whether name matches pattern, whose '#' stands for one or more digits. */
static int matches(const char *pattern, size_t plen, const char *name)
{
    const char *p = pattern, *end = pattern + plen;
    for (; p < end; p++) {
        if (*p != '#') {
            if (*name++ != *p)
                return 0;
            continue;
        }
        size_t digits = strspn(name, "0123456789");
        if (digits == 0)
            return 0;
        name += digits;
    }
    return *name == '\0';
}

/* Whether an output directory's writer owns name: one of its space-separated patterns, or
 * the temporary ".NAME.tmp" a file is written to before its rename. */
static int owned(const char *patterns, const char *name)
{
    size_t n = strlen(name);
    char bare[256];
    if (n > 5 && name[0] == '.' && strcmp(name + n - 4, ".tmp") == 0 && n - 5 < sizeof bare) {
        snprintf(bare, sizeof bare, "%.*s", (int)(n - 5), name + 1);
        name = bare;
    }
    for (const char *p = patterns; *p;) {
        size_t len = strcspn(p, " ");
        if (matches(p, len, name))
            return 1;
        p += len + strspn(p + len, " ");
    }
    return 0;
}

/* A file that an output directory's writer would write over: its directory is that one and
 * its name one the writer uses. */
static int inside(const out_path *dir, const identity *d, const identity *f)
{
    return dir->kind == OUT_DIR && dir->owns && d->exists && f->located &&
           d->st.st_dev == f->parent.st_dev && d->st.st_ino == f->parent.st_ino &&
           owned(dir->owns, f->base);
}

static io_status check_one(const out_path *p, identity *id, io_error *err)
{
    io_status st = identify(p, id, err);
    if (st == IO_OK && p->kind != OUT_DIR)
        locate(p, id);
    if (st != IO_OK || p->kind == OUT_INPUT)
        return st;
    if (p->kind == OUT_FILE && id->exists)
        return probe_existing(p, err);
    return probe(p, id, err);
}

/* One path is a file the other, an output directory, writes. */
static io_status collision(const out_path *a, const out_path *b, int a_is_dir, io_error *err)
{
    const out_path *dir = a_is_dir ? a : b, *file = a_is_dir ? b : a;
    return io_fail(err, IO_EINPUT, "%s %s: a file that %s %s writes", file->option, file->path,
                   dir->option, dir->path);
}

io_status out_paths_check(const out_path *paths, size_t n, io_error *err)
{
    identity *ids = calloc(n ? n : 1, sizeof *ids);
    if (!ids)
        return io_fail(err, IO_EFAIL, "out of memory");
    io_status st = IO_OK;
    for (size_t i = 0; st == IO_OK && i < n; i++) {
        if (paths[i].path)
            st = check_one(&paths[i], &ids[i], err);
        for (size_t j = 0; st == IO_OK && paths[i].path && j < i; j++) {
            const out_path *a = &paths[j], *b = &paths[i];
            int allowed = (a->group && a->group == b->group) ||
                          (a->kind == OUT_INPUT && b->kind == OUT_INPUT);
            if (a->path && !allowed && same(&ids[j], &ids[i]))
                st = io_fail(err, IO_EINPUT, "%s %s: the same file as %s %s", b->option,
                             b->path, a->option, a->path);
            else if (a->path && (inside(a, &ids[j], &ids[i]) || inside(b, &ids[i], &ids[j])))
                st = collision(a, b, inside(a, &ids[j], &ids[i]), err);
        }
    }
    free(ids);
    return st;
}
