#include "sweep_rows.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "sweep_point.h"

io_status sweep_rows_init(sweep_rows *rs, const sweep_plan *pl, io_error *err)
{
    rs->n = pl->n_points;
    rs->n_done = 0;
    rs->row = calloc((size_t)rs->n, sizeof *rs->row);
    return rs->row ? IO_OK : io_fail(err, IO_EFAIL, "gelview: sweep: out of memory");
}

void sweep_rows_free(sweep_rows *rs)
{
    for (long i = 0; rs->row && i < rs->n; i++)
        free(rs->row[i]);
    free(rs->row);
    rs->row = NULL;
}

io_status sweep_rows_put(sweep_rows *rs, long i, const char *row, io_error *err)
{
    if (rs->row[i])
        return IO_OK;
    if (!(rs->row[i] = strdup(row)))
        return io_fail(err, IO_EFAIL, "gelview: sweep: out of memory");
    rs->n_done++;
    return IO_OK;
}

/* Lines of f after the header; *good ends at the end of the last whole line. */
static io_status read_lines(sweep_rows *rs, const sweep_plan *pl, FILE *f, const char *path,
                            long first, long *good, io_error *err)
{
    char *line = NULL;
    size_t cap = 0;
    ssize_t n;
    io_status st = IO_OK;
    for (long no = first; st == IO_OK && (n = getline(&line, &cap, f)) > 0; no++) {
        if (line[n - 1] != '\n')
            break;  /* torn: not counted */
        long i = sweep_row_point(pl, line);
        if (i < 0)
            st = io_fail(err, IO_EINPUT, "%s:%ld: not a row of a point of %s (a field missing, "
                         "extra or not a number, or another sweep's row: use another --output)",
                         path, no, pl->path);
        else
            st = sweep_rows_put(rs, i, line, err);
        *good += n;
    }
    free(line);
    return st;
}

/* A result's "configuration ID" line (id: the rest of it) against pl's. */
static io_status check_config(const sweep_plan *pl, const char *id, const char *path,
                              io_error *err)
{
    size_t n = strcspn(id, "\n");
    if (n == strlen(pl->config_id) && strncmp(id, pl->config_id, n) == 0)
        return IO_OK;
    return io_fail(err, IO_EINPUT, "%s:1: a result of another sweep: its base preset or [set] "
                   "differ from %s's now (configuration %.*s, %s now): remove it, or run its "
                   "point again", path, pl->path, (int)(n < 32 ? n : 32), id, pl->config_id);
}

io_status sweep_rows_read(sweep_rows *rs, const sweep_plan *pl, const char *path, int cut_torn,
                          io_error *err)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return errno == ENOENT ? IO_OK
                               : io_fail(err, IO_EINPUT, "gelview: sweep: cannot open %s: %s",
                                         path, strerror(errno));
    char header[SWEEP_ROW_MAX], got[SWEEP_ROW_MAX];
    sweep_row_header(pl, header, sizeof header);
    long good = 0, line = 1;
    io_status st = IO_OK;
    const char *first = fgets(got, sizeof got, f);
    if (first && strncmp(first, SWEEP_CONFIG_LINE, strlen(SWEEP_CONFIG_LINE)) == 0) {
        st = check_config(pl, first + strlen(SWEEP_CONFIG_LINE), path, err);
        good = (long)strlen(first);
        line = 2;
        first = fgets(got, sizeof got, f);
    }
    if (!first)
        got[0] = '\0';
    if (st == IO_OK && got[0] && strcmp(got, header) != 0)
        st = io_fail(err, IO_EINPUT, "%s:%ld: not the header of %s's rows (another sweep's "
                     "file: use another --output)", path, line, pl->path);
    else if (st == IO_OK && got[0] && got[strlen(got) - 1] == '\n') {
        good += (long)strlen(got);
        st = read_lines(rs, pl, f, path, line + 1, &good, err);
    }
    fclose(f);
    if (st == IO_OK && cut_torn && truncate(path, good) != 0)
        st = io_fail(err, IO_EFAIL, "gelview: sweep: cannot cut the torn last row of %s: %s",
                     path, strerror(errno));
    return st;
}

io_status sweep_rows_read_dir(sweep_rows *rs, const sweep_plan *pl, const char *dir,
                              io_error *err)
{
    DIR *d = opendir(dir);
    if (!d)
        return errno == ENOENT ? IO_OK : io_fail(err, IO_EINPUT, "gelview: sweep: cannot "
                                                 "read %s: %s", dir, strerror(errno));
    io_status st = IO_OK;
    struct dirent *e;
    while (st == IO_OK && (e = readdir(d))) {
        size_t n = strlen(e->d_name);
        if (strncmp(e->d_name, "point_", 6) != 0 || n < 4 || strcmp(e->d_name + n - 4, ".csv"))
            continue;  /* ., .., and results still being written (point_N.csv.tmp.PID) */
        char path[SWEEP_PATH_MAX + 300];
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        st = sweep_rows_read(rs, pl, path, 0, err);
    }
    closedir(d);
    return st;
}

io_status sweep_write_all(int fd, const char *buf, size_t len, const char *path, io_error *err)
{
    while (len > 0) {
        ssize_t n = write(fd, buf, len);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return io_fail(err, IO_EFAIL, "gelview: sweep: cannot write %s: %s", path,
                           n < 0 ? strerror(errno) : "nothing written");
        buf += n;
        len -= (size_t)n;
    }
    return IO_OK;
}

io_status sweep_append_whole(int fd, const char *line, const char *path, io_error *err)
{
    off_t before = lseek(fd, 0, SEEK_END);
    io_status st = sweep_write_all(fd, line, strlen(line), path, err);
    if (st == IO_OK || before < 0)
        return st;
    io_error werr = *err;  /* its own message, then whether the cut worked */
    if (ftruncate(fd, before) != 0)
        return io_fail(err, IO_EFAIL, "%s (and cannot cut back its torn last row: %s)",
                       werr.msg, strerror(errno));
    return io_fail(err, IO_EFAIL, "%s (cut back to its last whole row)", werr.msg);
}

io_status sweep_write_atomic(const char *path, const char *const *parts, long n, io_error *err)
{
    char tmp[SWEEP_PATH_MAX + 32];
    snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid());
    int fd = open(tmp, O_WRONLY | O_CREAT | O_TRUNC, 0666);
    if (fd < 0)
        return io_fail(err, IO_EFAIL, "gelview: sweep: cannot create %s: %s", tmp,
                       strerror(errno));
    io_status st = IO_OK;
    for (long i = 0; st == IO_OK && i < n; i++)
        if (parts[i])
            st = sweep_write_all(fd, parts[i], strlen(parts[i]), tmp, err);
    if (st == IO_OK && fsync(fd) != 0)
        st = io_fail(err, IO_EFAIL, "gelview: sweep: cannot sync %s: %s", tmp, strerror(errno));
    close(fd);
    if (st == IO_OK && rename(tmp, path) != 0)
        st = io_fail(err, IO_EFAIL, "gelview: sweep: cannot rename %s to %s: %s", tmp, path,
                     strerror(errno));
    if (st != IO_OK)
        unlink(tmp);
    return st;
}

io_status sweep_rows_write(const sweep_rows *rs, const sweep_plan *pl, const char *path,
                           io_error *err)
{
    char header[SWEEP_ROW_MAX];
    sweep_row_header(pl, header, sizeof header);
    const char **parts = malloc(sizeof *parts * (size_t)(rs->n + 1));
    if (!parts)
        return io_fail(err, IO_EFAIL, "gelview: sweep: out of memory");
    parts[0] = header;
    for (long i = 0; i < rs->n; i++)
        parts[i + 1] = rs->row[i];
    io_status st = sweep_write_atomic(path, parts, rs->n + 1, err);
    free(parts);
    return st;
}
