#include "csv.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "output_table.h"

enum { LINE_MAX_BYTES = 4096 };  /* a row of the output table is ~150 bytes */

io_status csv_write_whole(FILE *f, const char *name, const char *line, size_t len,
                          io_error *err)
{
    int fd = fileno(f);
    struct stat sb;
    if (fflush(f) != 0 || fd < 0)
        return io_fail(err, IO_EFAIL, "cannot write %s: %s", name, strerror(errno));
    off_t start = fstat(fd, &sb) == 0 && S_ISREG(sb.st_mode) ? sb.st_size : -1;
    size_t done = 0;
    errno = 0;
    while (done < len) {
        ssize_t k = write(fd, line + done, len - done);
        if (k < 0 && errno == EINTR)
            continue;
        if (k <= 0)
            break;
        done += (size_t)k;
    }
    if (done == len)
        return IO_OK;
    int e = errno ? errno : EIO;
    if (start < 0)
        return io_fail(err, IO_EFAIL, "cannot write %s: %s", name, strerror(e));
    int cut = ftruncate(fd, start) == 0 && lseek(fd, start, SEEK_SET) == start;
    return io_fail(err, IO_EFAIL, "cannot write %s: %s (%s)", name, strerror(e),
                   cut ? "cut back to its last whole row" : "could not cut it back");
}

io_status csv_write_header(FILE *f, const char *name, io_error *err)
{
    size_t n, len = 0;
    char line[LINE_MAX_BYTES];
    const gel_output_desc *t = gel_output_table(&n);
    for (size_t i = 0; i < n && len < sizeof line; i++)
        len += (size_t)snprintf(line + len, sizeof line - len, "%s%s", t[i].name,
                                i + 1 < n ? "," : "\n");
    if (len >= sizeof line)
        return io_fail(err, IO_EFAIL, "cannot write %s: header too long", name);
    return csv_write_whole(f, name, line, len, err);
}

/* One value in its column's format (the table's conversions are literal printf formats). */
static int format_value(char *buf, size_t size, const gel_output_desc *d, const gel_outputs *o,
                        const gel_stats *st)
{
    const void *v = gel_output_value(d, o, st);
    if (d->type == GEL_OUT_LONG)
        return snprintf(buf, size, d->format, *(const long *)v);
    return snprintf(buf, size, d->format, *(const double *)v);
}

io_status csv_write_row(FILE *f, const char *name, const gel_outputs *o, const gel_stats *st,
                        io_error *err)
{
    size_t n, len = 0;
    char line[LINE_MAX_BYTES];
    const gel_output_desc *t = gel_output_table(&n);
    for (size_t i = 0; i < n && len + 1 < sizeof line; i++) {
        int k = format_value(line + len, sizeof line - len, &t[i], o, st);
        if (k < 0)
            break;
        len += (size_t)k;
        if (len + 1 < sizeof line)
            line[len++] = i + 1 < n ? ',' : '\n';
    }
    if (len == 0 || len + 1 >= sizeof line || line[len - 1] != '\n')
        return io_fail(err, IO_EFAIL, "cannot write %s: row too long", name);
    return csv_write_whole(f, name, line, len, err);
}

io_status csv_write_comment(FILE *f, const char *name, const char *text, io_error *err)
{
    char line[LINE_MAX_BYTES];
    int len = snprintf(line, sizeof line, "# %s\n", text);
    if (len < 0 || (size_t)len >= sizeof line || strchr(text, '\n'))
        return io_fail(err, IO_EFAIL, "cannot write %s: comment too long or not one line", name);
    return csv_write_whole(f, name, line, (size_t)len, err);
}
