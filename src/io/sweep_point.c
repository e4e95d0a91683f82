#include "sweep_point.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "run_hooks.h"
#include "sim.h"

/* Output time k as the headless run has it: k * output_dt, the last one exactly t_end
 * (main.c output_time: the same steps, so the same derived quantities). */
static int output_time(const gel_run_opts *r, long k, double *t)
{
    const double slack = 1e-9;
    long n = (long)floor(r->t_end / r->output_dt + slack);
    long last = fabs(n * r->output_dt - r->t_end) <= slack * r->output_dt ? n : n + 1;
    if (k > last)
        return 0;
    *t = k == last ? r->t_end : k * r->output_dt;
    return 1;
}

static void fail(sweep_outcome *o, const char *msg)
{
    o->failed = 1;
    snprintf(o->reason, sizeof o->reason, "%.*s", (int)sizeof o->reason - 1, msg);
}

/* Advances s with d tracking it; IO_ESIGINT when stopped, else IO_OK (o->failed on failure). */
static io_status run_to_end(gel_sim *s, gel_derived *d, sweep_outcome *o)
{
    gel_error gerr;
    const gel_run_opts *r = &gel_sim_config(s)->run;
    double t;
    if (gel_sim_track(s, d, &gerr) != GEL_OK) {
        fail(o, gerr.msg);
        return IO_OK;
    }
    for (long k = 1; output_time(r, k, &t); k++) {
        gel_status st = gel_sim_advance(s, t, &gerr);
        if (st == GEL_EINTR)
            return IO_ESIGINT;
        if (st != GEL_OK) {
            char msg[IO_MSG_MAX];
            double when = isnan(gerr.t) ? gel_sim_time(s) : gerr.t;
            snprintf(msg, sizeof msg, "run failed at t = %.9g: %.700s", when,
                     gerr.msg[0] ? gerr.msg : gel_status_name(gerr.code));
            fail(o, msg);
            return IO_OK;
        }
    }
    gel_derived_result(d, &o->r);
    return IO_OK;
}

io_status sweep_run_point(const sweep_plan *pl, const double *v,
                          const volatile sig_atomic_t *stop, sweep_outcome *o)
{
    memset(o, 0, sizeof *o);
    preset *p = malloc(sizeof *p);
    gel_sim *s = NULL;
    gel_derived *d = NULL;
    io_error err;
    gel_error gerr;
    io_status st = IO_OK;
    if (!p)
        fail(o, "out of memory");
    else if (sweep_point_preset(pl, v, p, &err) != IO_OK || run_sim_create(p, "", &s, &err))
        fail(o, err.msg);
    else if (gel_derived_create(&p->cfg, &d, &gerr) != GEL_OK)
        fail(o, gerr.msg);
    else {
        gel_sim_set_stop_flag(s, stop);
        st = run_to_end(s, d, o);
        o->steps = gel_sim_stats(s)->steps;
        o->rejected = gel_sim_stats(s)->rejected;
    }
    gel_derived_free(&d);
    gel_sim_free(&s);
    free(p);
    return st;
}

/* ---- rows ---- */

/* The columns after the axes, in CSV order: H the gel thickness, tau the time unit
 * (docs/model.md); dw in units of H pbar L^2. */
static const sweep_column QUANTITIES[] = {
    { "status", "ok or failed" }, { "h0", "H" }, { "h_peak", "H" }, { "t_peak", "tau" },
    { "swelling", "H" }, { "t_release_50", "tau" }, { "t_release_90", "tau" },
    { "t_release_99", "tau" }, { "h_end", "H" }, { "dw", "H pbar L^2" },
    { "swelling_2", "H" }, { "t_peak_2", "tau" }, { "steps", "1" }, { "rejected", "1" },
    { "reason", "text" }
};

const sweep_column *sweep_quantities(size_t *count)
{
    *count = sizeof QUANTITIES / sizeof QUANTITIES[0];
    return QUANTITIES;
}

typedef struct {
    char *s;
    size_t size, len;
} text;

static void put(text *t, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void put(text *t, const char *fmt, ...)
{
    if (t->len >= t->size)
        return;
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(t->s + t->len, t->size - t->len, fmt, ap);
    va_end(ap);
    t->len = n < 0 ? t->size : t->len + (size_t)n;
}

static void quantity(text *t, double v)
{
    if (isfinite(v))
        put(t, ",%.10g", v);
    else
        put(t, ",");
}

void sweep_row_header(const sweep_plan *pl, char *buf, size_t size)
{
    text t = { buf, size, 0 };
    for (int k = 0; k < pl->n_axes; k++)
        put(&t, "%s,", pl->axis[k].d->key);
    for (size_t i = 0; i < sizeof QUANTITIES / sizeof QUANTITIES[0]; i++)
        put(&t, "%s%s", i ? "," : "", QUANTITIES[i].name);
    put(&t, "\n");
}

static void put_reason(text *t, const char *reason)
{
    put(t, ",\"");
    for (const char *c = reason; *c; c++)
        put(t, *c == '"' ? "\"\"" : "%c", *c);
    put(t, "\"");
}

void sweep_row_format(const sweep_plan *pl, const double *v, const sweep_outcome *o,
                      char *buf, size_t size)
{
    text t = { buf, size, 0 };
    const derived_result *r = &o->r;
    for (int k = 0; k < pl->n_axes; k++) {
        char num[40];
        sweep_format_exact(v[k], num, sizeof num);
        put(&t, "%s,", num);
    }
    put(&t, "%s", o->failed ? "failed" : "ok");
    double nan = o->failed ? NAN : 0, two = !o->failed && r->n_segments == 2 ? 0 : NAN;
    const double q[] = { r->h0, r->h_peak, r->t_peak, r->h_peak - r->h0, r->t_release[0],
                         r->t_release[1], r->t_release[2], r->h_end, r->dw };
    for (size_t i = 0; i < sizeof q / sizeof q[0]; i++)
        quantity(&t, q[i] + nan);
    quantity(&t, r->seg[1].swelling + two);
    quantity(&t, r->seg[1].t_peak + two);
    put(&t, ",%ld,%ld", o->steps, o->rejected);
    if (o->failed)
        put_reason(&t, o->reason);
    else
        put(&t, ",");
    put(&t, "\n");
}

/* A quantity field at *c: empty or a finite decimal number, then a comma. */
static int number_field(const char **c, int integer)
{
    char *end;
    if (**c == ',') {
        (*c)++;
        return !integer;
    }
    if (!strchr("+-.0123456789", **c))
        return 0;  /* strtod's hexadecimal, inf and nan are not written here */
    double v = integer ? (double)strtol(*c, &end, 10) : strtod(*c, &end);
    if (end == *c || *end != ',' || !isfinite(v))
        return 0;
    *c = end + 1;
    return 1;
}

/* The reason at c to the line's end: empty for ok, a quoted text for failed. */
static int reason_field(const char *c, int failed)
{
    if (!failed)
        return strcmp(c, "\n") == 0;
    if (*c++ != '"')
        return 0;
    for (; *c; c++)
        if (*c == '"' && *++c != '"')
            return strcmp(c, "\n") == 0;
    return 0;
}

/* Whether the fields after the axes (at c) are a row's: status, eleven quantities (numbers
 * or empty), steps and rejected (whole numbers), the reason. */
static int row_fields(const char *c)
{
    int failed = strncmp(c, "failed,", 7) == 0;
    if (!failed && strncmp(c, "ok,", 3) != 0)
        return 0;
    c += failed ? 7 : 3;
    for (int i = 0; i < 11; i++)
        if (!number_field(&c, 0))
            return 0;
    return number_field(&c, 1) && number_field(&c, 1) && reason_field(c, failed);
}

long sweep_row_point(const sweep_plan *pl, const char *row)
{
    double v[SWEEP_MAX_AXES];
    const char *c = row;
    for (int k = 0; k < pl->n_axes; k++) {
        char *end;
        v[k] = strtod(c, &end);
        if (end == c || *end != ',')
            return -1;
        c = end + 1;
    }
    return row_fields(c) ? sweep_point_index(pl, v) : -1;
}
