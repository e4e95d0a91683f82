#include "csv.h"

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "gel_clock.h"

#include "output_table.h"

enum { LINE_MAX_BYTES = 4096 };  /* a row of the output table is ~150 bytes */

/* Writes len bytes to fd; returns how many went (len, or fewer with errno set). Only
 * async-signal-safe calls: a signal handler flushes with it. */
static size_t write_all(int fd, const char *line, size_t len)
{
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
    return done;
}

/* The failure of a write that ended part way: a regular file (start >= 0) is cut back to
 * start. */
static io_status write_failed(int fd, const char *name, off_t start, io_error *err)
{
    int e = errno ? errno : EIO;
    if (start < 0)
        return io_fail(err, IO_EFAIL, "cannot write %s: %s", name, strerror(e));
    int cut = ftruncate(fd, start) == 0 && lseek(fd, start, SEEK_SET) == start;
    return io_fail(err, IO_EFAIL, "cannot write %s: %s (%s)", name, strerror(e),
                   cut ? "cut back to its last whole row" : "could not cut it back");
}

io_status csv_write_whole(FILE *f, const char *name, const char *line, size_t len,
                          io_error *err)
{
    int fd = fileno(f);
    struct stat sb;
    if (fflush(f) != 0 || fd < 0)
        return io_fail(err, IO_EFAIL, "cannot write %s: %s", name, strerror(errno));
    off_t start = fstat(fd, &sb) == 0 && S_ISREG(sb.st_mode) ? sb.st_size : -1;
    return write_all(fd, line, len) == len ? IO_OK : write_failed(fd, name, start, err);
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

/* printf's digits of a, rounded to p significant ones: *n (p digits) and the decimal exponent
 * *e10 of its first. Exact: with a = m 2^q, a 10^k = m 5^k 2^(k+q), rounded in 128-bit
 * integers (no floating point). 0 (ask printf) for a tie, whose rounding printf takes from
 * the rounding mode, and where m 5^k would not fit (a below about 1e-20 or at least 10^p). */
__extension__ typedef unsigned __int128 u128;

static int sig_digits(double a, int p, unsigned long long *n, int *e10)
{
    static const unsigned long long pow10[] = {
        1ULL, 10ULL, 100ULL, 1000ULL, 10000ULL, 100000ULL, 1000000ULL, 10000000ULL,
        100000000ULL, 1000000000ULL, 10000000000ULL, 100000000000ULL, 1000000000000ULL,
        10000000000000ULL, 100000000000000ULL, 1000000000000000ULL, 10000000000000000ULL,
        100000000000000000ULL, 1000000000000000000ULL, 10000000000000000000ULL };
    static const unsigned long long pow5[] = {  /* 5^27 < 2^64 */
        1ULL, 5ULL, 25ULL, 125ULL, 625ULL, 3125ULL, 15625ULL, 78125ULL, 390625ULL, 1953125ULL,
        9765625ULL, 48828125ULL, 244140625ULL, 1220703125ULL, 6103515625ULL, 30517578125ULL,
        152587890625ULL, 762939453125ULL, 3814697265625ULL, 19073486328125ULL,
        95367431640625ULL, 476837158203125ULL, 2384185791015625ULL, 11920928955078125ULL,
        59604644775390625ULL, 298023223876953125ULL, 1490116119384765625ULL,
        7450580596923828125ULL };
    const int max_k = 32;  /* m < 2^53 and 5^32 < 2^75: m 5^k fits in 128 bits */
    if (p < 1 || p > 13 || !(a > 0) || !isfinite(a))
        return 0;
    unsigned long long bits;
    memcpy(&bits, &a, sizeof bits);
    int biased = (int)(bits >> 52 & 0x7ff);
    if (biased == 0)  /* subnormal: far below what 5^k reaches */
        return 0;
    unsigned long long m = (bits & ((1ULL << 52) - 1)) | 1ULL << 52;  /* a = m 2^q */
    int q = biased - 1075;
    double e_est = (q + 52) * 0.30102999566398120;  /* log10 of 2^(q+52): e or e - 1 */
    int e = (int)e_est;
    e -= e_est < e;  /* floor, without the call */
    if (e >= -1 && e < 19 && a >= (double)pow10[e + 1])  /* spares a second try */
        e++;
    for (int tries = 0; tries < 4; tries++) {
        int k = p - 1 - e, shift = -(k + q);
        if (k < 0 || k > max_k || shift <= 0 || shift >= 128)
            return 0;
        u128 big = (u128)m * (k > 27 ? pow5[27] : pow5[k]);
        if (k > 27)
            big *= pow5[k - 27];
        u128 fl = big >> shift, rem = big - (fl << shift), half = (u128)1 << (shift - 1);
        if (fl < pow10[p - 1]) {
            e--;
            continue;
        }
        if (fl >= pow10[p]) {
            e++;
            continue;
        }
        if (rem == half)
            return 0;
        *n = (unsigned long long)fl + (rem > half);
        *e10 = e;
        if (*n == pow10[p]) {  /* rounded up to the next decade */
            *n /= 10;
            ++*e10;
        }
        return 1;
    }
    return 0;
}

/* The p digits of n (p <= 13) at d, two a division, in 32 bits: the last eight of more than
 * eight first. */
static void put_digits(char *d, unsigned long long n, int p)
{
    static const char pairs[] = "00010203040506070809101112131415161718192021222324252627282930"
                                "31323334353637383940414243444546474849505152535455565758596061"
                                "62636465666768697071727374757677787980818283848586878889909192"
                                "93949596979899";
    int i = p;
    if (i > 8) {
        unsigned lo = (unsigned)(n % 100000000u);
        n /= 100000000u;
        for (int j = 0; j < 4; j++, lo /= 100)
            memcpy(d + i - 2 * j - 2, pairs + 2 * (lo % 100), 2);
        i -= 8;
    }
    unsigned m = (unsigned)n;
    for (; i >= 2; i -= 2, m /= 100)
        memcpy(d + i - 2, pairs + 2 * (m % 100), 2);
    if (i == 1)
        d[0] = (char)('0' + m % 10);
}

int csv_format_double(char *buf, size_t size, const char *format, double x)
{
    char style = 0, tmp[64];
    int prec = 0, e10, len = 0;
    unsigned long long n;
    if (format[0] == '%' && format[1] == '.' && format[2] >= '0' && format[2] <= '9') {
        prec = format[2] - '0';
        const char *f = format + 3;
        if (*f >= '0' && *f <= '9')
            prec = prec * 10 + *f++ - '0';
        style = (f[0] == 'g' || f[0] == 'e') && f[1] == '\0' ? f[0] : 0;
    }
    int p = style == 'e' ? prec + 1 : prec > 0 ? prec : 1;  /* significant digits */
    if (style && x == 0 && p <= 13) {  /* the column has no flow: zeros are common */
        n = 0;
        e10 = 0;
    } else if (!style || !sig_digits(fabs(x), p, &n, &e10)) {
        return snprintf(buf, size, format, x);
    }
    /* The digits go straight to their place (buf itself when it has the room): copying them
     * there in pieces cost as much as making them. */
    char *out = size >= sizeof tmp ? buf : tmp;
    if (signbit(x))
        out[len++] = '-';
    int exp_form = style == 'e' || e10 < -4 || e10 >= p;
    if (exp_form || e10 >= 0) {  /* one place right, then the point moved in */
        int point = exp_form ? 1 : e10 + 1;
        put_digits(out + len + 1, n, p);
        for (int k = 0; k < point; k++)
            out[len + k] = out[len + k + 1];
        out[len + point] = '.';
        len += p + 1;
        if (point == p && style == 'e')  /* "%.0e": no point (%g drops it below) */
            len--;
    } else {
        memcpy(out + len, "0.0000", 6);  /* e10 >= -4 */
        len += 1 - e10;
        put_digits(out + len, n, p);
        len += p;
    }
    if (style == 'g') {  /* %g drops trailing zeros, and the point with nothing after it */
        while (out[len - 1] == '0')
            len--;
        if (out[len - 1] == '.')
            len--;
    }
    if (exp_form) {
        int ae = e10 < 0 ? -e10 : e10;
        out[len++] = 'e';
        out[len++] = e10 < 0 ? '-' : '+';
        if (ae >= 100)
            out[len++] = (char)('0' + ae / 100);
        out[len++] = (char)('0' + ae / 10 % 10);
        out[len++] = (char)('0' + ae % 10);
    }
    out[len] = '\0';
    if (out == tmp && size > 0)
        snprintf(buf, size, "%s", tmp);
    return len;
}

/* One value in its column's format (the table's conversions are literal printf formats). */
static int format_value(char *buf, size_t size, const gel_output_desc *d, const gel_outputs *o,
                        const gel_stats *st)
{
    const void *v = gel_output_value(d, o, st);
    if (d->type == GEL_OUT_LONG)
        return snprintf(buf, size, d->format, *(const long *)v);
    return csv_format_double(buf, size, d->format, *(const double *)v);
}

enum { CACHE_COLUMNS = 32, CACHE_TEXT = 40 };

/* Each column's last value and its text: what stays the same from row to row (the column's
 * conserved totals and zeros, dt between steps) is not formatted again. */
typedef struct {
    unsigned long long bits[CACHE_COLUMNS];
    char text[CACHE_COLUMNS][CACHE_TEXT];
    unsigned char len[CACHE_COLUMNS];  /* 0: nothing yet */
} value_cache;

/* Column i's value formatted at buf, from the cache when its bits are the last ones. */
static int format_cached(char *buf, size_t size, size_t i, const gel_output_desc *d,
                         const gel_outputs *o, const gel_stats *st, value_cache *cache)
{
    unsigned long long bits = 0;
    const void *v = gel_output_value(d, o, st);
    if (!cache || i >= CACHE_COLUMNS || size < CACHE_TEXT)
        return format_value(buf, size, d, o, st);
    memcpy(&bits, v, d->type == GEL_OUT_LONG ? sizeof(long) : sizeof(double));
    if (cache->len[i] && cache->bits[i] == bits) {
        memcpy(buf, cache->text[i], CACHE_TEXT);
        return cache->len[i];
    }
    int k = format_value(buf, size, d, o, st);
    cache->len[i] = 0;
    if (k > 0 && k < CACHE_TEXT) {
        memcpy(cache->text[i], buf, CACHE_TEXT);
        cache->bits[i] = bits;
        cache->len[i] = (unsigned char)k;
    }
    return k;
}

/* One row with its newline into line (LINE_MAX_BYTES); its length, or 0 if too long. */
static size_t format_row(char *line, const gel_outputs *o, const gel_stats *st,
                         value_cache *cache)
{
    size_t n, len = 0;
    const gel_output_desc *t = gel_output_table(&n);
    for (size_t i = 0; i < n && len + 1 < LINE_MAX_BYTES; i++) {
        int k = format_cached(line + len, LINE_MAX_BYTES - len, i, &t[i], o, st, cache);
        if (k < 0)
            break;
        len += (size_t)k;
        if (len + 1 < LINE_MAX_BYTES)
            line[len++] = i + 1 < n ? ',' : '\n';
    }
    return len == 0 || len + 1 >= LINE_MAX_BYTES || line[len - 1] != '\n' ? 0 : len;
}

io_status csv_write_row(FILE *f, const char *name, const gel_outputs *o, const gel_stats *st,
                        io_error *err)
{
    char line[LINE_MAX_BYTES];
    size_t len = format_row(line, o, st, NULL);
    if (len == 0)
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

/* ---- the buffered writer of a headless run ---- */

enum { BLOCK_BYTES = 64 * 1024 };  /* a few hundred rows a write */

struct csv_out {
    FILE *f;
    const char *name;
    int fd;
    off_t end;                      /* where the written rows end (-1: not a regular file) */
    double flushed_at;              /* gel_clock() of the last flush */
    volatile sig_atomic_t busy;     /* a flush is writing: a signal waits for it */
    volatile sig_atomic_t pending;  /* the signal that waited */
    volatile size_t len;            /* whole rows in block: a row counts once copied in */
    int handlers;                   /* which of SIGINT, SIGTERM are ours (bits 1, 2) */
    struct sigaction old_int, old_term;
    value_cache cache;
    char block[BLOCK_BYTES];
};

/* The one writer the signal handler flushes. */
static csv_out *volatile signal_out;

/* The block out, then the default action: the rows up to the signal are not lost. A
 * flush in progress finishes first (csv_out_flush takes the signal after it). */
static void on_stop_signal(int sig)
{
    csv_out *c = signal_out;
    if (c && c->busy) {
        c->pending = sig;
        return;
    }
    if (c && c->len) {
        int saved = errno;
        size_t done = write_all(c->fd, c->block, c->len);
        if (done < c->len && c->end >= 0)  /* whole rows only, as csv_out_flush leaves them */
            (void)!ftruncate(c->fd, c->end);
        errno = saved;
    }
    signal(sig, SIG_DFL);
    raise(sig);
}

/* Takes SIGINT and SIGTERM where nobody else has (run_hooks' checkpointing handler stays). */
static void take_signals(csv_out *c)
{
    struct sigaction sa, old;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_stop_signal;
    sa.sa_flags = SA_RESTART;
    sigemptyset(&sa.sa_mask);
    signal_out = c;
    if (sigaction(SIGINT, NULL, &old) == 0 && old.sa_handler == SIG_DFL &&
        sigaction(SIGINT, &sa, &c->old_int) == 0)
        c->handlers |= 1;
    if (sigaction(SIGTERM, NULL, &old) == 0 && old.sa_handler == SIG_DFL &&
        sigaction(SIGTERM, &sa, &c->old_term) == 0)
        c->handlers |= 2;
}

io_status csv_out_open(FILE *f, const char *name, csv_out **out, io_error *err)
{
    struct stat sb;
    csv_out *c = calloc(1, sizeof *c);
    *out = c;
    if (!c)
        return io_fail(err, IO_EFAIL, "gelview: out of memory");
    c->f = f;
    c->name = name;
    c->fd = fileno(f);
    if (fflush(f) != 0 || c->fd < 0) {
        free(c);
        *out = NULL;
        return io_fail(err, IO_EFAIL, "cannot write %s: %s", name, strerror(errno));
    }
    c->end = fstat(c->fd, &sb) == 0 && S_ISREG(sb.st_mode) ? sb.st_size : -1;
    c->flushed_at = gel_clock();
    take_signals(c);
    return IO_OK;
}

io_status csv_out_flush(csv_out *c, io_error *err)
{
    if (!c)
        return IO_OK;
    c->flushed_at = gel_clock();
    if (c->len == 0)
        return IO_OK;
    c->busy = 1;
    size_t len = c->len, done = write_all(c->fd, c->block, len);
    io_status st = done == len ? IO_OK : write_failed(c->fd, c->name, c->end, err);
    if (st == IO_OK && c->end >= 0)
        c->end += (off_t)len;
    c->len = 0;
    c->busy = 0;
    if (c->pending)  /* the signal that came during the write, now that the rows are out */
        on_stop_signal(c->pending);
    return st;
}

io_status csv_out_row(csv_out *c, const gel_outputs *o, const gel_stats *st, io_error *err)
{
    char line[LINE_MAX_BYTES];
    size_t len = format_row(line, o, st, &c->cache);
    io_status rc = IO_OK;
    if (len == 0)
        return io_fail(err, IO_EFAIL, "cannot write %s: row too long", c->name);
    if (c->len + len > sizeof c->block && (rc = csv_out_flush(c, err)))
        return rc;
    memcpy(c->block + c->len, line, len);
    c->len += len;
    if (gel_clock() - c->flushed_at >= CSV_FLUSH_SECONDS)  /* tail -f sees the rows */
        rc = csv_out_flush(c, err);
    return rc;
}

long long csv_out_end(const csv_out *c) { return c ? (long long)c->end : -1; }

io_status csv_out_close(csv_out **pc, io_error *err)
{
    csv_out *c = *pc;
    if (!c)
        return IO_OK;
    io_status st = csv_out_flush(c, err);
    if (c->handlers & 1)
        sigaction(SIGINT, &c->old_int, NULL);
    if (c->handlers & 2)
        sigaction(SIGTERM, &c->old_term, NULL);
    signal_out = NULL;
    free(c);
    *pc = NULL;
    return st;
}

static io_status csv_sink_write(void *self, const out_snapshot *snap, io_error *err)
{
    return csv_out_row(self, snap->out, snap->stats, err);
}

static io_status csv_sink_finish(void *self, const out_snapshot *end, io_error *err)
{
    (void)end;
    return csv_out_flush(self, err);
}

const out_sink_ops CSV_SINK = { .name = "--csv", .next = out_sink_every_row,
                                .write = csv_sink_write, .finish = csv_sink_finish };
