/* major(), minor() */
#define _DEFAULT_SOURCE
#include "out_lock.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

long out_lock_holder_pid(const struct stat *st)
{
    FILE *f = fopen("/proc/locks", "r");
    char line[256];
    long pid = 0;
    while (f && pid == 0 && fgets(line, sizeof line, f)) {
        char kind[16];
        long p;
        unsigned maj, min;
        unsigned long ino;
        if (!strstr(line, "->") &&
            sscanf(line, "%*d: %15s %*s %*s %ld %x:%x:%lu", kind, &p, &maj, &min, &ino) == 5 &&
            strcmp(kind, "FLOCK") == 0 && maj == major(st->st_dev) && min == minor(st->st_dev) &&
            ino == (unsigned long)st->st_ino)
            pid = p;
    }
    if (f)
        fclose(f);
    return pid;
}

/* "process 1234 (gelview)" for pid (0: "another process"). */
static void describe(long pid, char *buf, size_t size)
{
    char path[64], argv0[256] = "", *comm = argv0;
    snprintf(path, sizeof path, "/proc/%ld/cmdline", pid);
    FILE *f = pid > 0 ? fopen(path, "r") : NULL;
    if (f && fgets(argv0, sizeof argv0, f))  /* argv[0]: comm says "exe" after a re-exec */
        comm = strrchr(argv0, '/') ? strrchr(argv0, '/') + 1 : argv0;
    if (f)
        fclose(f);
    if (pid > 0)
        snprintf(buf, size, "process %ld%s%s%s", pid, comm[0] ? " (" : "", comm,
                 comm[0] ? ")" : "");
    else
        snprintf(buf, size, "another process");
}

void out_lock_holder(const struct stat *st, char *buf, size_t size)
{
    describe(out_lock_holder_pid(st), buf, size);
}

static int open_for_lock(const char *path, out_lock_mode mode, int *created)
{
    int fd = open(path, O_RDONLY | O_CLOEXEC);
    *created = 0;
    if (fd >= 0 || errno != ENOENT || mode != OUT_LOCK_CREATE)
        return fd;
    fd = open(path, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0)
        *created = 1;
    else if (errno == EEXIST)  /* another process created it just now: lock that one */
        fd = open(path, O_RDONLY | O_CLOEXEC);
    return fd;
}

/* Whether fd is still the file at path (not replaced by a rename while we locked it). */
static int still_there(int fd, const char *path)
{
    struct stat a, b;
    return fstat(fd, &a) == 0 && stat(path, &b) == 0 && a.st_dev == b.st_dev &&
           a.st_ino == b.st_ino;
}

static io_status keep(out_locks *l, int fd, int created, const char *path, io_error *err)
{
    char *copy = strdup(path);
    if (!copy) {
        close(fd);
        return io_fail(err, IO_EFAIL, "gelview: out of memory");
    }
    l->fd[l->n] = fd;
    l->created[l->n] = created;
    l->path[l->n++] = copy;
    return IO_OK;
}

/* flock's failure (errno e) on fd, the file at path, as one line naming the holder. */
static io_status refuse_held(int fd, const char *option, const char *path, int e,
                             io_error *err)
{
    struct stat st;
    char who[128];
    long pid = e == EWOULDBLOCK && fstat(fd, &st) == 0 ? out_lock_holder_pid(&st) : 0;
    /* a checkpoint replaced since (every row, with --checkpoint-every 1) moved its lock to
     * the new file: the holder is found there */
    for (int k = 0; k < 3 && e == EWOULDBLOCK && pid == 0 && stat(path, &st) == 0; k++)
        pid = out_lock_holder_pid(&st);
    describe(pid, who, sizeof who);
    close(fd);
    if (e == EWOULDBLOCK)
        return io_fail(err, IO_EINPUT, "%s %s: in use by %s, which is writing it: wait for "
                       "it to end or choose another file", option, path, who);
    return io_fail(err, IO_EINPUT, "%s %s: cannot lock: %s", option, path, strerror(e));
}

io_status out_lock(out_locks *l, const char *option, const char *path, out_lock_mode mode,
                   io_error *err)
{
    if (!path)
        return IO_OK;
    for (int i = 0; i < l->n; i++)
        if (strcmp(l->path[i], path) == 0)  /* held already: a second flock would conflict */
            return IO_OK;
    if (l->n == OUT_LOCKS_MAX)
        return io_fail(err, IO_EFAIL, "gelview: more than %d outputs to lock", OUT_LOCKS_MAX);
    for (int attempt = 0; attempt < 8; attempt++) {
        int created, fd = open_for_lock(path, mode, &created);
        if (fd < 0 && errno == ENOENT && mode == OUT_LOCK_EXISTING)
            return IO_OK;
        if (fd < 0)
            return io_fail(err, IO_EINPUT, "%s %s: cannot open to lock it: %s", option, path,
                           strerror(errno));
        int locked = flock(fd, LOCK_EX | LOCK_NB) == 0, e = errno;
        if (still_there(fd, path))
            return locked ? keep(l, fd, created, path, err) : refuse_held(fd, option, path, e, err);
        close(fd);  /* replaced meanwhile (a checkpoint's or a sorted sweep's rename): the new
                       file is the one to lock, or whose holder to name */
    }
    return io_fail(err, IO_EINPUT, "%s %s: replaced again and again while being locked",
                   option, path);
}

void out_locks_unlink_created(out_locks *l)
{
    for (int i = 0; i < l->n; i++)
        if (l->created[i]) {
            unlink(l->path[i]);
            l->created[i] = 0;
        }
}

void out_locks_release(out_locks *l)
{
    for (int i = 0; i < l->n; i++) {
        close(l->fd[i]);
        free(l->path[i]);
    }
    l->n = 0;
}
