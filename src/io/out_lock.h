/* Exclusive locks (flock) on a run's outputs, held for the run's life, so that two gelview
 * processes never write one file at once (two runs on one --csv, a sweep and --collect on
 * one CSV): the second is refused (IO_EINPUT) with one line naming the file and the process
 * that holds it. flock locks the file, not the path: a file that the holder later replaces
 * by a rename (a sorted sweep CSV) is unlocked again only when the holder is done with it. */
#ifndef OUT_LOCK_H
#define OUT_LOCK_H

#include <stddef.h>

#include "io_error.h"

enum { OUT_LOCKS_MAX = 16 };

typedef struct {
    int n;
    int fd[OUT_LOCKS_MAX];
    int created[OUT_LOCKS_MAX];           /* the file did not exist: made empty to be locked */
    char *path[OUT_LOCKS_MAX];
} out_locks;

typedef enum {
    OUT_LOCK_EXISTING,  /* lock the file or directory if it exists (else nothing) */
    OUT_LOCK_CREATE     /* create the file (empty, not truncated) if it does not exist */
} out_lock_mode;

/* Locks path (NULL, or a path locks holds already: nothing) for locks' holder; option names it in the message ("--csv").
 * IO_OK, IO_EINPUT (held by another process, or cannot be opened) or IO_EFAIL. */
io_status out_lock(out_locks *locks, const char *option, const char *path, out_lock_mode mode,
                   io_error *err);

struct stat;
/* "process 1234 (gelview)": who holds the flock on st's file, as far as /proc/locks says
 * ("another process" when it cannot). */
void out_lock_holder(const struct stat *st, char *buf, size_t size);
/* Its process id (0: not found, e.g. no /proc). */
long out_lock_holder_pid(const struct stat *st);

/* Removes the files out_lock created (after bad input: nothing is left behind). */
void out_locks_unlink_created(out_locks *locks);

/* Releases every lock (closing the files); locks may be reused. */
void out_locks_release(out_locks *locks);

#endif
