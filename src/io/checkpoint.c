#include "checkpoint.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include "ode.h"
#include "out_lock.h"
#include "preset.h"

static const char MAGIC[] = "gelview-checkpoint ";
enum { TRAILER_LEN = 15 };  /* "crc32 xxxxxxxx\n" */

unsigned long checkpoint_crc32(unsigned long crc, const void *buf, size_t n)
{
    const unsigned char *p = buf;
    while (n > 0) {
        uInt chunk = n > (size_t)1 << 30 ? (uInt)1 << 30 : (uInt)n;
        crc = crc32(crc, p, chunk);
        p += chunk;
        n -= chunk;
    }
    return crc;
}

static const char *byte_order(void)
{
    const uint16_t one = 1;
    unsigned char first;
    memcpy(&first, &one, 1);
    return first == 1 ? "binary64-le" : "binary64-be";
}

/* ---- writing ---- */

/* The configuration as preset text (malloc'ed, *len bytes), or NULL. */
static char *config_text(const gel_config *cfg, size_t *len)
{
    char *buf = NULL;
    FILE *f = open_memstream(&buf, len);
    if (!f)
        return NULL;
    int bad = preset_write(f, cfg, "gelview checkpoint: the configuration of the run");
    if (fclose(f) != 0 || bad) {
        free(buf);
        return NULL;
    }
    return buf;
}

static int header_text(char *h, size_t size, const checkpoint *c, size_t cfg_len,
                       long long total)
{
    return snprintf(h, size,
                    "%s%d\nlength %016lld\nrow %ld\ntime %.17g\ncsv_rows %ld\ncsv_bytes %lld\n"
                    "csv_crc32 %08lx\nsnapshot_doubles %zu\nsnapshot_format %s\n"
                    "snapshot_method %s\nconfig_bytes %zu\nend-of-header\n",
                    MAGIC, CHECKPOINT_VERSION, total, c->row, c->t, c->csv_rows, c->csv_bytes,
                    c->csv_crc & 0xffffffffUL, c->n_snap, byte_order(),
                    ode_method_name(c->cfg.solver.method), cfg_len);
}

/* Makes the directory entry of a rename durable (best effort: not every file system can). */
static void sync_dir_of(const char *path)
{
    const char *slash = strrchr(path, '/');
    char *dir = slash ? strndup(path, slash == path ? 1 : (size_t)(slash - path)) : strdup(".");
    if (!dir)
        return;
    int fd = open(dir, O_RDONLY);
    if (fd >= 0) {
        fsync(fd);
        close(fd);
    }
    free(dir);
}

/* PATH.tmp-XXXXXX, unique: two runs checkpointing to one path never share a temporary. */
static FILE *create_temp(const char *path, char **tmp_out)
{
    size_t n = strlen(path) + 12;
    char *tmp = malloc(n);
    if (!tmp)
        return NULL;
    snprintf(tmp, n, "%s.tmp-XXXXXX", path);
    int fd = mkstemp(tmp);
    mode_t mask = umask(0);  /* mkstemp makes 0600; a checkpoint is an ordinary file */
    umask(mask);
    FILE *f = fd >= 0 && fchmod(fd, 0666 & ~mask) == 0 ? fdopen(fd, "wb") : NULL;
    if (!f) {
        int e = errno;
        if (fd >= 0) {
            close(fd);
            unlink(tmp);
        }
        free(tmp);
        errno = e;
        return NULL;
    }
    *tmp_out = tmp;
    return f;
}

/* The rename may replace only a regular file (or nothing): never a device, FIFO or link
 * that appeared at the path since the run was checked. */
static int replaceable(const char *path)
{
    struct stat sb;
    if (lstat(path, &sb) != 0)
        return errno == ENOENT;
    return S_ISREG(sb.st_mode);
}

/* Whether another process holds the flock on the file at path (then its description is in
 * who): a second run checkpointing to the same path. */
static int held_elsewhere(const char *path, int mine, char *who, size_t size)
{
    struct stat a, b;
    int fd = open(path, O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return 0;
    int held = fstat(fd, &a) == 0 && !(mine >= 0 && fstat(mine, &b) == 0 &&
                                       a.st_dev == b.st_dev && a.st_ino == b.st_ino) &&
               flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK &&
               out_lock_holder_pid(&a) != (long)getpid();  /* main's lock of --resume */
    if (held)
        out_lock_holder(&a, who, size);
    close(fd);  /* a lock taken just now goes with it */
    return held;
}

/* The new file's lock, taken on the temporary before the rename so that the checkpoint is
 * never unlocked at its path; the lock on the replaced file is dropped. -1 on failure. */
static int lock_new(FILE *f)
{
    int fd = dup(fileno(f));
    if (fd >= 0 && flock(fd, LOCK_EX | LOCK_NB) != 0) {
        close(fd);
        return -1;
    }
    return fd;
}

static io_status write_all(const char *path, const char *buf, size_t len, int *lock_fd,
                           io_error *err)
{
    char *tmp = NULL, who[128];
    if (!replaceable(path))
        return io_fail(err, IO_EFAIL, "cannot write %s: not a regular file (not replaced)",
                       path);
    if (lock_fd && held_elsewhere(path, *lock_fd, who, sizeof who))
        return io_fail(err, IO_EFAIL, "cannot write %s: in use by %s, which checkpoints to it "
                       "too", path, who);
    FILE *f = create_temp(path, &tmp);
    if (!f)
        return io_fail(err, IO_EFAIL, "cannot create a temporary file for %s: %s", path,
                       strerror(errno));
    int ok = fwrite(buf, 1, len, f) == len && fflush(f) == 0 && fsync(fileno(f)) == 0;
    int e = errno, lock = ok && lock_fd ? lock_new(f) : -1;
    if (ok && lock_fd && lock < 0) {
        ok = 0;
        e = errno;
    }
    if (fclose(f) != 0 && ok) {
        ok = 0;
        e = errno;
    }
    if (ok && rename(tmp, path) != 0) {
        ok = 0;
        e = errno;
    }
    if (!ok) {
        remove(tmp);
        if (lock >= 0)
            close(lock);
        io_fail(err, IO_EFAIL, "cannot write %s: %s", path, strerror(e));
    } else {
        sync_dir_of(path);
        if (lock_fd && *lock_fd >= 0)
            close(*lock_fd);
        if (lock_fd)
            *lock_fd = lock;
    }
    free(tmp);
    return ok ? IO_OK : IO_EFAIL;
}

io_status checkpoint_write(const char *path, const checkpoint *c, io_error *err)
{
    return checkpoint_write_locked(path, c, NULL, err);
}

io_status checkpoint_write_locked(const char *path, const checkpoint *c, int *lock_fd,
                                  io_error *err)
{
    size_t cfg_len;
    char *cfg = config_text(&c->cfg, &cfg_len);
    if (!cfg)
        return io_fail(err, IO_EFAIL, "checkpoint: cannot format the configuration");
    size_t snap_bytes = c->n_snap * sizeof(double);
    char head[1024];
    int hlen = header_text(head, sizeof head, c, cfg_len, 0);
    if (hlen < 0 || (size_t)hlen >= sizeof head) {
        free(cfg);
        return io_fail(err, IO_EFAIL, "checkpoint: header too long");
    }
    size_t total = (size_t)hlen + cfg_len + snap_bytes + TRAILER_LEN;
    header_text(head, sizeof head, c, cfg_len, (long long)total);  /* same length: fixed width */
    char *buf = malloc(total + 1);
    if (!buf) {
        free(cfg);
        return io_fail(err, IO_EFAIL, "checkpoint: out of memory");
    }
    memcpy(buf, head, (size_t)hlen);
    memcpy(buf + hlen, cfg, cfg_len);
    if (snap_bytes)
        memcpy(buf + (size_t)hlen + cfg_len, c->snap, snap_bytes);
    size_t body = total - TRAILER_LEN;
    snprintf(buf + body, TRAILER_LEN + 1, "crc32 %08lx\n",
             checkpoint_crc32(0, buf, body) & 0xffffffffUL);
    free(cfg);
    io_status st = write_all(path, buf, total, lock_fd, err);
    free(buf);
    return st;
}

/* ---- reading ---- */

static io_status read_file(const char *path, char **out, size_t *len, io_error *err)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return io_fail(err, IO_EINPUT, "cannot open: %s", strerror(errno));
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap);
    while (buf) {
        n += fread(buf + n, 1, cap - n, f);
        if (n < cap)
            break;
        char *more = cap > SIZE_MAX / 2 ? NULL : realloc(buf, cap * 2);
        if (!more) {
            free(buf);
            buf = NULL;
        } else {
            buf = more;
            cap *= 2;
        }
    }
    int bad = ferror(f);
    fclose(f);
    if (!buf)
        return io_fail(err, IO_EFAIL, "out of memory");
    if (bad) {
        free(buf);
        return io_fail(err, IO_EINPUT, "cannot read: %s", strerror(errno));
    }
    *out = buf;
    *len = n;
    return IO_OK;
}

/* The next header line "name VALUE" at *pos: the value text (NUL-terminated in line). */
static const char *field(const char *buf, size_t len, size_t *pos, const char *name,
                         char *line, size_t size)
{
    const char *start = buf + *pos, *nl = memchr(start, '\n', len - *pos);
    size_t n = strlen(name);
    if (!nl || (size_t)(nl - start) >= size)
        return NULL;
    memcpy(line, start, (size_t)(nl - start));
    line[nl - start] = '\0';
    *pos += (size_t)(nl - start) + 1;
    if (strncmp(line, name, n) != 0 || line[n] != ' ')
        return NULL;
    return line + n + 1;
}

static int parse_ll(const char *s, long long *v)
{
    char *end;
    errno = 0;
    if (!s || !*s)
        return 0;
    *v = strtoll(s, &end, 10);
    return errno == 0 && *end == '\0';
}

static int parse_long(const char *s, long *v)
{
    long long x;
    if (!parse_ll(s, &x) || x < LONG_MIN || x > LONG_MAX)
        return 0;
    *v = (long)x;
    return 1;
}

static io_status bad(io_error *err, const char *what)
{
    return io_fail(err, IO_EINPUT, "corrupt checkpoint: %s", what);
}

/* The snapshot's method from its line (version 2), or -1 for an untagged version 1. */
static io_status parse_method(const char *buf, size_t len, size_t *pos, long version,
                              int *method, io_error *err)
{
    char line[256];
    *method = -1;
    if (version == CHECKPOINT_VERSION_UNTAGGED)
        return IO_OK;
    const char *v = field(buf, len, pos, "snapshot_method", line, sizeof line);
    if (!v)
        return bad(err, "bad snapshot_method");
    if ((*method = ode_method_find(v)) < 0)
        return io_fail(err, IO_EINPUT, "the snapshot is of integrator '%.60s', which this "
                       "gelview does not have", v);
    return IO_OK;
}

/* The header fields after the length line; *pos ends after "end-of-header". */
static io_status parse_header(const char *buf, size_t len, size_t *pos, long version,
                              checkpoint *c, size_t *cfg_len, int *method, io_error *err)
{
    char line[256];
    const char *v;
    long long ll;
    char *end;
    if (!parse_long(field(buf, len, pos, "row", line, sizeof line), &c->row) || c->row < 0)
        return bad(err, "bad row");
    v = field(buf, len, pos, "time", line, sizeof line);
    c->t = v ? strtod(v, &end) : NAN;
    if (!v || *end != '\0' || !isfinite(c->t))
        return bad(err, "bad time");
    if (!parse_long(field(buf, len, pos, "csv_rows", line, sizeof line), &c->csv_rows))
        return bad(err, "bad csv_rows");
    if (!parse_ll(field(buf, len, pos, "csv_bytes", line, sizeof line), &c->csv_bytes))
        return bad(err, "bad csv_bytes");
    v = field(buf, len, pos, "csv_crc32", line, sizeof line);
    c->csv_crc = v ? strtoul(v, &end, 16) : 0;
    if (!v || *end != '\0')
        return bad(err, "bad csv_crc32");
    if (!parse_ll(field(buf, len, pos, "snapshot_doubles", line, sizeof line), &ll) || ll < 0 ||
        (unsigned long long)ll > len / sizeof(double))
        return bad(err, "bad snapshot_doubles");
    c->n_snap = (size_t)ll;
    v = field(buf, len, pos, "snapshot_format", line, sizeof line);
    if (!v)
        return bad(err, "bad snapshot_format");
    if (strcmp(v, byte_order()) != 0)
        return io_fail(err, IO_EINPUT, "snapshot format %s, this machine reads %s", v,
                        byte_order());
    io_status st = parse_method(buf, len, pos, version, method, err);
    if (st != IO_OK)
        return st;
    if (!parse_ll(field(buf, len, pos, "config_bytes", line, sizeof line), &ll) || ll <= 0 ||
        (unsigned long long)ll > len)
        return bad(err, "bad config_bytes");
    *cfg_len = (size_t)ll;
    const char *eoh = "end-of-header\n";
    if (len - *pos < strlen(eoh) || memcmp(buf + *pos, eoh, strlen(eoh)) != 0)
        return bad(err, "no end-of-header");
    *pos += strlen(eoh);
    return IO_OK;
}

/* The configuration from its preset text. */
static io_status parse_config(const char *text, size_t len, gel_config *cfg, io_error *err)
{
    preset *p = malloc(sizeof *p);
    preset_error perr;
    FILE *f = p ? fmemopen((void *)text, len, "r") : NULL;
    if (!f) {
        free(p);
        return io_fail(err, IO_EFAIL, "out of memory");
    }
    int rc = preset_init(p, &perr) || preset_load_stream(p, f, "configuration", &perr);
    fclose(f);
    if (!rc)
        *cfg = p->cfg;
    free(p);
    if (rc)
        return io_fail(err, IO_EINPUT, "corrupt checkpoint: %.200s", perr.msg);
    return IO_OK;
}

/* Magic, version and length: what tells a wrong or truncated file from a damaged one. */
static io_status check_frame(const char *buf, size_t len, size_t *pos, long *version_out,
                             io_error *err)
{
    char line[64];
    size_t m = strlen(MAGIC);
    if (len < m || memcmp(buf, MAGIC, m) != 0)
        return io_fail(err, IO_EINPUT, "not a gelview checkpoint (bad magic)");
    const char *nl = memchr(buf, '\n', len);
    long version;
    if (!nl || (size_t)(nl - buf) - m >= sizeof line)
        return bad(err, "bad version line");
    memcpy(line, buf + m, (size_t)(nl - buf) - m);
    line[(nl - buf) - (long)m] = '\0';
    if (!parse_long(line, &version))
        return bad(err, "bad version line");
    if (version != CHECKPOINT_VERSION && version != CHECKPOINT_VERSION_UNTAGGED)
        return io_fail(err, IO_EINPUT, "checkpoint version %ld, this gelview reads "
                        "versions %d and %d", version, CHECKPOINT_VERSION_UNTAGGED,
                        CHECKPOINT_VERSION);
    *version_out = version;
    *pos = (size_t)(nl - buf) + 1;
    long long total;
    const char *v = field(buf, len, pos, "length", line, sizeof line);
    if (!v)
        return io_fail(err, IO_EINPUT, "truncated checkpoint: %zu bytes, no length", len);
    if (!parse_ll(v, &total) || total < 0)
        return bad(err, "bad length");
    if ((unsigned long long)total > len)
        return io_fail(err, IO_EINPUT, "truncated checkpoint: %zu of %lld bytes", len,
                        total);
    if ((unsigned long long)total < len)
        return io_fail(err, IO_EINPUT, "corrupt checkpoint: %zu bytes, the header "
                        "says %lld", len, total);
    if (len < *pos + TRAILER_LEN)
        return bad(err, "too short");
    unsigned long want;
    char trailer[TRAILER_LEN + 1], *end;
    memcpy(trailer, buf + len - TRAILER_LEN, TRAILER_LEN);
    trailer[TRAILER_LEN] = '\0';
    if (strncmp(trailer, "crc32 ", 6) != 0 || trailer[TRAILER_LEN - 1] != '\n')
        return bad(err, "no checksum line at the end");
    want = strtoul(trailer + 6, &end, 16);
    if (end != trailer + TRAILER_LEN - 1)
        return bad(err, "bad checksum line");
    if ((checkpoint_crc32(0, buf, len - TRAILER_LEN) & 0xffffffffUL) != want)
        return io_fail(err, IO_EINPUT, "corrupt checkpoint: checksum mismatch");
    return IO_OK;
}

io_status checkpoint_read(const char *path, checkpoint *c, io_error *err)
{
    char *buf = NULL;
    size_t len = 0;
    memset(c, 0, sizeof *c);
    io_status st = read_file(path, &buf, &len, err);
    if (st != IO_OK)
        return st;
    st = checkpoint_parse(buf, len, c, err);
    free(buf);
    return st;
}

/* A tagged snapshot must be of the method its configuration runs. */
static io_status same_method(int method, const gel_config *cfg, io_error *err)
{
    if (method < 0 || method == cfg->solver.method)
        return IO_OK;
    return io_fail(err, IO_EINPUT, "corrupt checkpoint: the snapshot is of solver.method %s, "
                   "its configuration says %s", ode_method_name(method),
                   ode_method_name(cfg->solver.method));
}

io_status checkpoint_parse(const char *buf, size_t len, checkpoint *c, io_error *err)
{
    size_t pos = 0, cfg_len = 0;
    long version = 0;
    int method = -1;
    memset(c, 0, sizeof *c);
    io_status st = check_frame(buf, len, &pos, &version, err);
    if (st == IO_OK)
        st = parse_header(buf, len, &pos, version, c, &cfg_len, &method, err);
    if (st == IO_OK && (cfg_len > len - pos ||
                         c->n_snap * sizeof(double) != len - pos - cfg_len - TRAILER_LEN))
        st = bad(err, "the sizes do not add up");
    if (st == IO_OK)
        st = parse_config(buf + pos, cfg_len, &c->cfg, err);
    if (st == IO_OK)
        st = same_method(method, &c->cfg, err);
    if (st == IO_OK && !(c->snap = malloc(sizeof(double) * (c->n_snap ? c->n_snap : 1))))
        st = io_fail(err, IO_EFAIL, "out of memory");
    if (st == IO_OK && c->n_snap)
        memcpy(c->snap, buf + pos + cfg_len, c->n_snap * sizeof(double));
    if (st != IO_OK)
        checkpoint_free(c);
    return st;
}

void checkpoint_free(checkpoint *c)
{
    free(c->snap);
    c->snap = NULL;
    c->n_snap = 0;
}

const char *checkpoint_config_diff(const gel_config *a, const gel_config *b)
{
    size_t count;
    const gel_param_desc *t = gel_param_table(&count);
    for (size_t i = 0; i < count; i++) {
        if (strcmp(t[i].key, "run.t_end") == 0 || strncmp(t[i].key, "render.", 7) == 0)
            continue;
        double x = gel_param_get(a, &t[i]), y = gel_param_get(b, &t[i]);
        if (!(x == y || (isnan(x) && isnan(y))))
            return t[i].key;
    }
    return NULL;
}
