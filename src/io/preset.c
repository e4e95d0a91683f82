/* Preset reading (inih), command-line overrides, blame for cross-key errors, and writing.
 *
 * inih r55 is built with INI_HANDLER_LINENO=0, so the handler is not told the line number.
 * We feed inih through our own line reader (ini_parse_stream), which counts lines: inih calls
 * the handler right after the reader returned the line, so the reader's count is the
 * handler's line. The reader also catches what inih would silently mangle: lines longer than
 * its buffer (inih would split them into two lines), NUL bytes and read errors. */
#include "preset.h"
#include "suggest.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include <ini.h>

/* ---- messages ---- */

/* Every message must stay one line whatever the input contained. */
static void one_line(char *s)
{
    io_escape(s, IO_MSG_MAX);
}

static void vreport(preset_error *err, const char *origin, const char *fmt, va_list ap)
{
    if (!err)
        return;
    int n = snprintf(err->msg, sizeof err->msg, "%s: ", origin);
    if (n < 0 || (size_t)n >= sizeof err->msg)
        n = 0;
    vsnprintf(err->msg + n, sizeof err->msg - (size_t)n, fmt, ap);
    one_line(err->msg);
}

static io_status report(preset_error *err, const char *origin, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static io_status report(preset_error *err, const char *origin, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vreport(err, origin, fmt, ap);
    va_end(ap);
    return IO_EINPUT;
}

/* A user's text quoted in a message, shortened so that the message stays readable. */
typedef struct { char s[72]; } shown;

static shown show(const char *text)
{
    shown out;
    size_t n = strlen(text);
    if (n < sizeof out.s)
        memcpy(out.s, text, n + 1);
    else
        snprintf(out.s, sizeof out.s, "%.*s...", (int)sizeof out.s - 4, text);
    return out;
}

/* ---- the table ---- */

static size_t table_index(const gel_param_desc *d)
{
    size_t count;
    return (size_t)(d - gel_param_table(&count));
}

static int section_known(const char *section)
{
    size_t count, n = strlen(section);
    const gel_param_desc *t = gel_param_table(&count);
    for (size_t i = 0; i < count; i++)
        if (strncmp(t[i].key, section, n) == 0 && t[i].key[n] == '.')
            return 1;
    return 0;
}

/* ---- "did you mean" (suggest.h) over the table: whole keys, a section's names, sections */

typedef struct {
    const char *section;   /* NULL: whole keys; else the names in it; "": the sections */
    char buf[64];
} key_walk;

static const char *next_key(void *ctx, size_t i)
{
    key_walk *w = ctx;
    size_t count;
    const gel_param_desc *t = gel_param_table(&count);
    for (size_t k = 0, seen = 0; k < count; k++) {
        const char *dot = strchr(t[k].key, '.');
        size_t sec = (size_t)(dot - t[k].key);
        if (w->section && w->section[0] &&
            (strlen(w->section) != sec || strncmp(t[k].key, w->section, sec) != 0))
            continue;
        if (w->section && !w->section[0] && k > 0 && strncmp(t[k - 1].key, t[k].key, sec + 1) == 0)
            continue;  /* each section once */
        if (seen++ < i)
            continue;
        if (!w->section)
            return t[k].key;
        snprintf(w->buf, sizeof w->buf, "%.*s", w->section[0] ? 60 : (int)sec,
                 w->section[0] ? dot + 1 : t[k].key);
        return w->buf;
    }
    return NULL;
}

static void key_hint(const char *word, const char *section, char *buf, size_t size)
{
    key_walk w = { .section = section };
    suggest_hint(word, next_key, &w, buf, size);
}

io_status preset_init(preset *p, preset_error *err)
{
    size_t count;
    memset(p, 0, sizeof *p);
    gel_config_defaults(&p->cfg);
    gel_param_table(&count);
    if (count > PRESET_MAX_KEYS)
        return io_fail(err, IO_EFAIL, "the parameter table has %zu keys, more than "
                       "PRESET_MAX_KEYS = %d: raise it in preset.h", count, PRESET_MAX_KEYS);
    return IO_OK;
}

/* ---- values ---- */

io_status preset_parse_number(const char *text, double *v, preset_error *err)
{
    preset_error local;
    char *end;
    if (!err)
        err = &local;
    errno = 0;
    *v = strtod(text, &end);
    if (*text == '\0')
        snprintf(err->msg, sizeof err->msg, "missing value");
    else if (text[strspn(text, "0123456789+-.eE")] != '\0' && isfinite(*v) && *end == '\0')
        snprintf(err->msg, sizeof err->msg, "'%s' is not a decimal number (write e.g. 16 or "
                 "0.5, not hexadecimal)", show(text).s);
    else if (end == text || *end != '\0')
        snprintf(err->msg, sizeof err->msg, "'%s' is not a number", show(text).s);
    else if (!isfinite(*v))
        snprintf(err->msg, sizeof err->msg, "'%s' is not a finite number", show(text).s);
    else if (errno == ERANGE)  /* only underflow is left: overflow gave inf above */
        snprintf(err->msg, sizeof err->msg, "'%s' is too close to zero (underflow); "
                 "use 0 or a number above 1e-307", show(text).s);
    else
        return IO_OK;
    one_line(err->msg);
    return IO_EINPUT;
}

/* Parses and range-checks value, then stores it and remembers where it came from. */
static io_status set_key(preset *p, const gel_param_desc *d, const char *value,
                         const char *origin, int by_arg, preset_error *err)
{
    double v;
    preset_error perr;
    gel_error gerr;
    if (gel_param_name_value(d, value, &v) == 0)
        ;  /* a named value ("auto") */
    else if (preset_parse_number(value, &v, &perr) != 0 && d->names) {
        char names[120];
        gel_param_names_list(d, names, sizeof names);
        return report(err, origin, "%s: '%s' is not one of %s (or a number %g to %g)", d->key,
                      show(value).s, names, d->min, d->max);
    } else if (preset_parse_number(value, &v, &perr) != 0)
        return report(err, origin, "%s: %s", d->key, perr.msg);
    if (gel_param_set(&p->cfg, d, v, &gerr) != GEL_OK)
        return report(err, origin, "%s", gerr.msg);
    size_t i = table_index(d);
    p->seq[i] = ++p->next_seq;
    p->by_arg[i] = by_arg;
    snprintf(p->origin[i], sizeof p->origin[i], "%s", origin);
    return IO_OK;
}

io_status preset_find_key(const char *key, const char *origin, const gel_param_desc **d,
                          preset_error *err)
{
    char hint[160];
    if ((*d = gel_param_find(key)) != NULL)
        return IO_OK;
    key_hint(key, NULL, hint, sizeof hint);
    return io_fail(err, IO_EINPUT, "%s: unknown preset key '%s'%s (write section.name, e.g. "
                   "model.gamma; gelview --help-keys lists them)", origin, show(key).s, hint);
}

io_status preset_set(preset *p, const char *key, const char *value, const char *origin,
               preset_error *err)
{
    const gel_param_desc *d = gel_param_find(key);
    char hint[160];
    if (!d) {
        key_hint(key, NULL, hint, sizeof hint);
        return report(err, origin, "unknown key '%s'%s; gelview --help-keys lists them",
                      show(key).s, hint);
    }
    return set_key(p, d, value, origin, 1, err);
}

/* Copies s[0..n) without surrounding blanks. */
static void strip_copy(char *dst, size_t size, const char *s, size_t n)
{
    while (n > 0 && isspace((unsigned char)*s)) {
        s++;
        n--;
    }
    while (n > 0 && isspace((unsigned char)s[n - 1]))
        n--;
    if (n >= size)
        n = size - 1;
    memcpy(dst, s, n);
    dst[n] = '\0';
}

/* The whole value is read, however long: a number cut to a buffer would be another one. */
io_status preset_apply_override(preset *p, const char *assignment, preset_error *err)
{
    char origin[PRESET_ORIGIN_MAX], key[128];
    snprintf(origin, sizeof origin, "--set %s", assignment);
    const char *eq = strchr(assignment, '=');
    if (!eq)
        return report(err, origin, "expected KEY=VALUE, for example model.gamma=5");
    if ((size_t)(eq - assignment) >= sizeof key)
        return report(err, origin, "unknown key '%s'; gelview --help-keys lists them",
                      show(assignment).s);
    size_t n = strlen(eq + 1);
    char *value = malloc(n + 1);
    if (!value)
        return io_fail(err, IO_EFAIL, "%s: out of memory", origin);
    strip_copy(key, sizeof key, assignment, (size_t)(eq - assignment));
    strip_copy(value, n + 1, eq + 1, n);
    io_status st = preset_set(p, key, value, origin, err);
    free(value);
    return st;
}

/* ---- blame ---- */

static int is_key_char(char c)
{
    return isalnum((unsigned char)c) || c == '_' || c == '.';
}

/* Whether msg names key as a whole word ("model.xi_c" is not named by "model.xi_c_sup"). */
static int mentions(const char *msg, const char *key)
{
    size_t n = strlen(key);
    for (const char *s = strstr(msg, key); s; s = strstr(s + 1, key))
        if ((s == msg || !is_key_char(s[-1])) && !is_key_char(s[n]))
            return 1;
    return 0;
}

/* The set key named in msg with the latest setting, among command-line ones if only_args. */
static int latest_mentioned(const preset *p, const char *msg, int only_args)
{
    size_t count;
    const gel_param_desc *t = gel_param_table(&count);
    int best = -1;
    for (size_t i = 0; i < count; i++) {
        if (p->seq[i] == 0 || (only_args && !p->by_arg[i]) || !mentions(msg, t[i].key))
            continue;
        if (best < 0 || p->seq[i] > p->seq[best])
            best = (int)i;
    }
    return best;
}

void preset_blame(const preset *p, const char *bad_key, const char *msg, preset_error *err)
{
    int i = latest_mentioned(p, msg, 1);
    const gel_param_desc *d = bad_key ? gel_param_find(bad_key) : NULL;
    if (i < 0 && d && p->seq[table_index(d)] > 0)
        i = (int)table_index(d);
    if (i < 0)
        i = latest_mentioned(p, msg, 0);
    if (i >= 0) {
        report(err, p->origin[i], "%s", msg);
        return;
    }
    char whole[PRESET_ORIGIN_MAX + 8];
    snprintf(whole, sizeof whole, "%s:0", p->file[0] ? p->file : "gelview");
    report(err, p->file[0] ? whole : "gelview", "%s", msg);
}

io_status preset_check(const preset *p, preset_error *err)
{
    const char *bad_key = NULL;
    gel_error gerr;
    if (gel_settings_check(&p->cfg, &bad_key, &gerr) == GEL_OK)
        return IO_OK;
    preset_blame(p, bad_key, gerr.msg, err);
    return IO_EINPUT;
}

/* ---- reading ---- */

typedef struct {
    FILE *f;
    const char *name;
    int line;          /* lines returned by the reader so far = the line being handled */
    int err_line;      /* line of the first error, -1 while none */
    preset_ini_fn fn;
    void *user;
    preset_error *err;
} load_state;

static void fail_at(load_state *st, int line, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static void fail_at(load_state *st, int line, const char *fmt, ...)
{
    if (st->err_line >= 0)
        return;  /* only the first error is reported */
    char origin[PRESET_ORIGIN_MAX + 16];
    snprintf(origin, sizeof origin, "%s:%d", st->name, line);
    va_list ap;
    va_start(ap, fmt);
    vreport(st->err, origin, fmt, ap);
    va_end(ap);
    st->err_line = line;
}

/* Whether a line that filled the buffer goes on (anything but its line end follows). The
 * rest is not skipped: the line is an error, and reading stops at the first error (an
 * endless input such as /dev/zero has no end to skip to). */
static int line_goes_on(FILE *f)
{
    int c = getc(f);
    if (c == '\r')  /* a CRLF line end right after the buffer's worth */
        c = getc(f);
    return c != '\n' && c != EOF;
}

/* What inih would read differently from what it looks like, refused with the line:
 * a CR that ends no CRLF (old Mac line ends: inih would see one long line), an indented
 * line (inih: a continuation of the key above), text after a '[section]' header (inih
 * ignores it). */
static void check_line(load_state *st, const char *line)
{
    const char *cr = strchr(line, '\r');
    size_t lead = strspn(line, " \t");
    const char *text = line + lead, *close = text[0] == '[' ? strchr(text, ']') : NULL;
    if (cr && cr[1] != '\n' && cr[1] != '\0')
        fail_at(st, st->line, "a carriage return (CR) that ends no CRLF line: save the file "
                "with LF or CRLF line ends");
    else if (lead > 0 && text[0] != '\0' && !strchr(";#\r\n", text[0]))
        fail_at(st, st->line, "indented line: remove the indentation (inih would read it as "
                "a continuation of the line above)");
    else if (close && close[1 + strspn(close + 1, " \t\r\n")] != '\0' &&
             !strchr(";#", close[1 + strspn(close + 1, " \t")]))
        fail_at(st, st->line, "text after the section header '%.*s': put each 'name = value' "
                "on a line of its own", (int)(close - text + 1), text);
}

/* fgets-like reader for ini_parse_stream that counts lines. Keeps two bytes of str for the
 * line end and the terminator, so a line of up to num - 2 characters fits. */
static char *read_line(char *str, int num, void *stream)
{
    load_state *st = stream;
    int c = EOF, len = 0, nul = 0;
    if (num < 3 || st->err_line >= 0)
        return NULL;  /* after the first error, the end: only it is reported */
    while (len < num - 2 && (c = getc(st->f)) != EOF) {
        if (c == '\0') {
            nul = 1;
            c = ' ';
        }
        str[len++] = (char)c;
        if (c == '\n')
            break;
    }
    if (ferror(st->f)) {
        fail_at(st, 0, "cannot read: %s", strerror(errno));
        return NULL;
    }
    if (len == 0)
        return NULL;
    str[len] = '\0';
    st->line++;
    if (nul)
        fail_at(st, st->line, "line contains a NUL byte");
    if (str[len - 1] != '\n' && len == num - 2 && line_goes_on(st->f))
        fail_at(st, st->line, "line is longer than %d characters", num - 2);
    check_line(st, str);
    return str;
}

static int on_pair(void *user, const char *section, const char *name, const char *value)
{
    load_state *st = user;
    if (st->err_line >= 0)
        return 1;  /* keep inih going quietly; only the first error counts */
    char origin[PRESET_ORIGIN_MAX];
    snprintf(origin, sizeof origin, "%s:%d", st->name, st->line);
    if (st->fn(st->user, section, name, value, origin, st->line, st->err) != IO_OK)
        st->err_line = st->line;
    return 1;
}

io_status preset_read_ini(FILE *f, const char *name, preset_ini_fn fn, void *user,
                          preset_error *err)
{
    load_state st = { .f = f, .name = name, .err_line = -1, .fn = fn, .user = user,
                      .err = err };
    int ret = ini_parse_stream(read_line, &st, on_pair, &st);
    if (ret > 0 && (st.err_line < 0 || ret < st.err_line)) {
        st.err_line = -1;  /* the syntax error comes first */
        fail_at(&st, ret, "syntax error: expected '[section]', 'name = value' or a comment");
    } else if (ret < 0 && st.err_line < 0) {
        fail_at(&st, 0, "cannot read: out of memory");
    }
    return st.err_line >= 0 ? IO_EINPUT : IO_OK;
}

/* ---- presets over the INI reader ---- */

typedef struct {
    preset *p;
    int seen[PRESET_MAX_KEYS];  /* line where this file set each key */
} preset_reading;

/* Which table entry section/name is, or NULL after reporting why there is none. */
static const gel_param_desc *find_entry(const char *section, const char *name,
                                        const char *origin, preset_error *err)
{
    char key[128];
    if (section[0] == '\0') {
        report(err, origin, "'%s' is outside any [section]", show(name).s);
        return NULL;
    }
    if (name[0] == '\0') {
        report(err, origin, "missing key name before '='");
        return NULL;
    }
    snprintf(key, sizeof key, "%s.%s", section, name);
    const gel_param_desc *d = gel_param_find(key);
    if (d)
        return d;
    char hint[160];
    if (!section_known(section)) {
        key_hint(section, "", hint, sizeof hint);
        report(err, origin, "unknown section [%s]%s", show(section).s, hint);
    } else {
        key_hint(name, section, hint, sizeof hint);
        report(err, origin, "unknown key '%s' in [%s]%s; gelview --help-keys lists them",
                show(name).s, section, hint);
    }
    return NULL;
}

static io_status preset_pair(void *user, const char *section, const char *name,
                             const char *value, const char *origin, int line,
                             preset_error *err)
{
    preset_reading *r = user;
    const gel_param_desc *d = find_entry(section, name, origin, err);
    if (!d)
        return IO_EINPUT;
    size_t i = table_index(d);
    if (r->seen[i])
        return report(err, origin, "duplicate key '%s' in [%s] (first set on line %d)", name,
                      section, r->seen[i]);
    r->seen[i] = line;
    if (set_key(r->p, d, value, origin, 0, err) != 0)
        return IO_EINPUT;
    r->p->line[i] = line;
    return IO_OK;
}

io_status preset_load_stream(preset *p, FILE *f, const char *name, preset_error *err)
{
    preset_reading r = { .p = p };
    snprintf(p->file, sizeof p->file, "%s", name);
    return preset_read_ini(f, name, preset_pair, &r, err);
}

io_status preset_load(preset *p, const char *path, preset_error *err)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        char origin[PRESET_ORIGIN_MAX + 8];
        snprintf(origin, sizeof origin, "%s:0", path);
        return report(err, origin, "cannot open: %s", strerror(errno));
    }
    io_status st = preset_load_stream(p, f, path, err);
    fclose(f);
    return st;
}

io_status preset_config_load(const char *path, gel_config *cfg, preset_error *err)
{
    preset *p = malloc(sizeof *p); /* large: the keys' origins */
    if (!p)
        return io_fail(err, IO_EFAIL, "%s: out of memory", path);
    io_status st = preset_init(p, err);
    if (st == IO_OK)
        st = preset_load(p, path, err);
    if (st == IO_OK)
        st = preset_check(p, err);
    if (st == IO_OK)
        *cfg = p->cfg;
    free(p);
    return st;
}

/* ---- writing ---- */

/* Drops the '+' and leading zeros of an exponent: "1e-05" -> "1e-5", "2.5e+07" -> "2.5e7". */
static void tidy_exponent(char *buf)
{
    char *e = strchr(buf, 'e');
    if (!e)
        return;
    char *src = e + 1, *dst = e + 1;
    if (*src == '+')
        src++;
    else if (*src == '-')
        *dst++ = *src++;
    while (*src == '0' && src[1] != '\0')
        src++;
    memmove(dst, src, strlen(src) + 1);
}

void preset_format_exact(double v, char *buf, size_t size)
{
    if (v == floor(v) && fabs(v) < 1e15) {
        snprintf(buf, size, "%.0f", v);
        return;
    }
    for (int prec = 1; prec <= 17; prec++) {
        snprintf(buf, size, "%.*g", prec, v);
        if (strtod(buf, NULL) == v)
            return;
    }
}

/* The shortest form that reads back to exactly v, so written presets stay readable. */
static void format_number(double v, char *buf, size_t size)
{
    preset_format_exact(v, buf, size);
    if (!(v == floor(v) && fabs(v) < 1e15))
        tidy_exponent(buf);
}

static void write_title(FILE *f, const char *title)
{
    while (title && *title) {
        size_t n = strcspn(title, "\n");
        fprintf(f, "; %.*s\n", (int)n, title);
        title += n + (title[n] == '\n');
    }
}

static void write_entry(FILE *f, const gel_config *cfg, const gel_param_desc *d)
{
    const char *name = strchr(d->key, '.') + 1;
    double v = gel_param_get(cfg, d);
    char num[40];
    if (isnan(v)) {  /* only event.time may be unset; preset_load keeps it NaN when absent */
        fprintf(f, ";%s = ; %s: %s (unset: remove ';' and give a time)\n", name, d->unit,
                d->help);
        return;
    }
    if (gel_param_value_name(d, v))
        snprintf(num, sizeof num, "%s", gel_param_value_name(d, v));
    else if (d->type == GEL_PARAM_INT)
        snprintf(num, sizeof num, "%d", (int)v);
    else
        format_number(v, num, sizeof num);
    char names[120];
    gel_param_names_list(d, names, sizeof names);
    fprintf(f, "%s = %s ; %s: %s%s%s\n", name, num, d->unit, d->help, names[0] ? "; one of " : "",
            names);
}

int preset_write(FILE *f, const gel_config *cfg, const char *title)
{
    size_t count;
    const gel_param_desc *t = gel_param_table(&count);
    write_title(f, title);
    fprintf(f, "; Format: [section] headers, then 'name = value ; unit: meaning'.\n");
    for (size_t i = 0; i < count; i++) {
        size_t sec = (size_t)(strchr(t[i].key, '.') - t[i].key);
        if (i == 0 || strncmp(t[i].key, t[i - 1].key, sec + 1) != 0)
            fprintf(f, "\n[%.*s]\n", (int)sec, t[i].key);
        write_entry(f, cfg, &t[i]);
    }
    return ferror(f) ? -1 : 0;
}
