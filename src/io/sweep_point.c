#include "sweep_point.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "out_run.h"
#include "run_hooks.h"
#include "run_model.h"
#include "sim.h"

static void fail(sweep_outcome *o, const char *msg)
{
    o->failed = 1;
    snprintf(o->reason, sizeof o->reason, "%.*s", (int)sizeof o->reason - 1, msg);
}

/* Advances s with d tracking it, through the headless run's loop (out_run.h: the same
 * stops, so the same derived quantities); IO_ESIGINT when stopped, else IO_OK (o->failed on
 * failure). */
static io_status run_to_end(gel_sim *s, gel_derived *d, sweep_outcome *o)
{
    gel_error gerr;
    if (gel_sim_track(s, d, &gerr) != GEL_OK) {
        fail(o, gerr.msg);
        return IO_OK;
    }
    out_sinks none = { .n = 0 };
    out_run run;
    out_run_init(&run, s, &none, 1);
    if (out_run_all(&run) != OUT_RUN_END) {
        if (run.gerr.code == GEL_EINTR)
            return IO_ESIGINT;
        char msg[IO_MSG_MAX];
        double when = isnan(run.gerr.t) ? gel_sim_time(s) : run.gerr.t;
        snprintf(msg, sizeof msg, "run failed at t = %.9g: %.700s", when,
                 run.gerr.msg[0] ? run.gerr.msg : gel_status_name(run.gerr.code));
        fail(o, msg);
        return IO_OK;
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
    char model[GEL_MODEL_TEXT_MAX + 64];
    if (!p)
        fail(o, "out of memory");
    else if (sweep_point_preset(pl, v, p, &err) != IO_OK)
        fail(o, err.msg);
    else if (sweep_choose_model(pl, p, model, sizeof model), run_sim_create(p, "", &s, &err))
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

typedef enum { Q_STATUS, Q_NUMBER, Q_STEPS, Q_REJECTED, Q_REASON } quantity_kind;

static double q_h0(const derived_result *r) { return r->h0; }
static double q_h_peak(const derived_result *r) { return r->h_peak; }
static double q_t_peak(const derived_result *r) { return r->t_peak; }
static double q_swelling(const derived_result *r) { return r->h_peak - r->h0; }
static double q_release_50(const derived_result *r) { return r->t_release[0]; }
static double q_release_90(const derived_result *r) { return r->t_release[1]; }
static double q_release_99(const derived_result *r) { return r->t_release[2]; }
static double q_h_end(const derived_result *r) { return r->h_end; }
static double q_dw(const derived_result *r) { return r->dw; }
static double q_tau_r1(const derived_result *r) { return r->fit[0].tau; }
static double q_tau_r2(const derived_result *r) { return r->fit[1].tau; }
static double q_strain_peak(const derived_result *r) { return r->strain_peak; }
static double q_rate_mean(const derived_result *r) { return r->strain_rate_mean; }
static double q_rate_max(const derived_result *r) { return r->strain_rate_max; }
static double q_dW(const derived_result *r) { return r->dW_uJ; }
static double q_power(const derived_result *r) { return r->power_mW_per_kg; }
static double q_swelling_2(const derived_result *r)
{
    return r->n_segments == 2 ? r->seg[1].swelling : NAN;
}
static double q_t_peak_2(const derived_result *r)
{
    return r->n_segments == 2 ? r->seg[1].t_peak : NAN;
}
static double q_t_leave(const derived_result *r) { return r->t_leave_centre; }
static double q_t_reversal(const derived_result *r) { return r->t_flow_reversal; }
static double q_qz_up(const derived_result *r) { return r->qz_up_max; }
static double q_signs(const derived_result *r) { return r->n_flow_signs; }
static double q_range(const derived_result *r) { return r->range_max; }
static double q_t_range(const derived_result *r) { return r->t_range_max; }

/* The columns after the axes, in CSV order: H the gel thickness, tau the time unit, U0 = H/tau
 * (docs/model.md); dw in units of H pbar L^2. In 2D, h is the centre band's (as in --summary);
 * the film's columns (film = 1) are written only by sweeps that can run a 2D point, so a 1D
 * sweep's CSV is unchanged by them. Each number is derived.h's, named as --summary names it. */
#define H_ GEL_SHOWS_H
#define B_ GEL_SHOWS_B
#define P_ GEL_SHOWS_P
#define FLOW_ GEL_SHOWS_FLOW
static const struct {
    sweep_column col;
    quantity_kind kind;
    double (*get)(const derived_result *r);
    int film;
    unsigned shows;  /* the kinds of quantity it is (model_choice.h): they choose the model */
} QUANTITIES[] = {
    { { "status", "ok or failed" }, Q_STATUS, NULL, 0, 0 },
    { { "h0", "H" }, Q_NUMBER, q_h0, 0, H_ },
    { { "h_peak", "H" }, Q_NUMBER, q_h_peak, 0, H_ },
    { { "t_peak", "tau" }, Q_NUMBER, q_t_peak, 0, H_ },
    { { "swelling", "H" }, Q_NUMBER, q_swelling, 0, H_ },
    { { "t_release_50", "tau" }, Q_NUMBER, q_release_50, 0, B_ },
    { { "t_release_90", "tau" }, Q_NUMBER, q_release_90, 0, B_ },
    { { "t_release_99", "tau" }, Q_NUMBER, q_release_99, 0, B_ },
    { { "h_end", "H" }, Q_NUMBER, q_h_end, 0, H_ },
    { { "dw", "H pbar L^2" }, Q_NUMBER, q_dw, 0, P_ },
    { { "tau_r1", "tau" }, Q_NUMBER, q_tau_r1, 0, H_ },
    { { "tau_r2", "tau" }, Q_NUMBER, q_tau_r2, 0, H_ },
    { { "strain_peak", "1" }, Q_NUMBER, q_strain_peak, 0, H_ },
    { { "strain_rate_mean", "1/s" }, Q_NUMBER, q_rate_mean, 0, H_ },
    { { "strain_rate_max", "1/s" }, Q_NUMBER, q_rate_max, 0, H_ },
    { { "dW_uJ", "uJ" }, Q_NUMBER, q_dW, 0, P_ },
    { { "power_mW_per_kg", "mW/kg" }, Q_NUMBER, q_power, 0, P_ },
    { { "swelling_2", "H" }, Q_NUMBER, q_swelling_2, 0, H_ },
    { { "t_peak_2", "tau" }, Q_NUMBER, q_t_peak_2, 0, H_ },
    { { "t_max_leaves_centre", "tau" }, Q_NUMBER, q_t_leave, 1, H_ },
    { { "t_flow_reversal", "tau" }, Q_NUMBER, q_t_reversal, 1, FLOW_ },
    { { "qz_up_max", "U0" }, Q_NUMBER, q_qz_up, 1, FLOW_ },
    { { "flow_sign_changes", "1" }, Q_NUMBER, q_signs, 1, FLOW_ },
    { { "range_max", "H" }, Q_NUMBER, q_range, 1, H_ },
    { { "t_range_max", "tau" }, Q_NUMBER, q_t_range, 1, H_ },
    { { "steps", "1" }, Q_STEPS, NULL, 0, 0 },
    { { "rejected", "1" }, Q_REJECTED, NULL, 0, 0 },
    { { "reason", "text" }, Q_REASON, NULL, 0, 0 },
};
#undef H_
#undef B_
#undef P_
#undef FLOW_
enum { N_QUANTITIES = sizeof QUANTITIES / sizeof QUANTITIES[0] };
_Static_assert(N_QUANTITIES <= 8 * sizeof(unsigned long), "a bit per quantity in sweep_plan");

/* 1 if a point of pl can be a 2D film: the base preset is one, or the dimension is an axis. */
static int has_film(const sweep_plan *pl)
{
    if (pl->base.cfg.dimension == 2)
        return 1;
    for (int k = 0; k < pl->n_axes; k++)
        if (strcmp(pl->axis[k].d->key, "scene.geometry") == 0)
            return 1;
    return 0;
}

static int included(const sweep_plan *pl, size_t i)
{
    int asked = !QUANTITIES[i].shows || !pl->quantities || (pl->quantities >> i & 1ul);
    return asked && (!QUANTITIES[i].film || has_film(pl));
}

unsigned long sweep_quantity_bit(const char *name, char *known, size_t size)
{
    unsigned long bit = 0;
    size_t len = 0;
    known[0] = '\0';
    for (size_t i = 0; i < N_QUANTITIES; i++) {
        if (!QUANTITIES[i].shows)
            continue;
        if (strcmp(QUANTITIES[i].col.name, name) == 0)
            bit = 1ul << i;
        if (len < size)
            len += (size_t)snprintf(known + len, size - len, "%s%s", len ? ", " : "",
                                    QUANTITIES[i].col.name);
    }
    return bit;
}

void sweep_choose_model(const sweep_plan *pl, preset *p, char *desc, size_t size)
{
    gel_shown row = { "the sweep's quantities", 0 };
    for (size_t i = 0; i < N_QUANTITIES; i++)
        if (included(pl, i))
            row.kinds |= QUANTITIES[i].shows;
    gel_model_choice choice;
    run_choose_model(p, &row, 1, &choice, desc, size);
}

size_t sweep_quantities(const sweep_plan *pl, sweep_column *out, size_t max)
{
    size_t n = 0;
    for (size_t i = 0; i < N_QUANTITIES; i++)
        if (included(pl, i) && n < max)
            out[n++] = QUANTITIES[i].col;
    return n;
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
    int first = 1;
    for (size_t i = 0; i < N_QUANTITIES; i++)
        if (included(pl, i)) {
            put(&t, "%s%s", first ? "" : ",", QUANTITIES[i].col.name);
            first = 0;
        }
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
    for (int k = 0; k < pl->n_axes; k++) {
        char num[40];
        sweep_format_exact(v[k], num, sizeof num);
        put(&t, "%s,", num);
    }
    for (size_t i = 0; i < N_QUANTITIES; i++) {
        if (!included(pl, i))
            continue;
        switch (QUANTITIES[i].kind) {
        case Q_STATUS:
            put(&t, "%s", o->failed ? "failed" : "ok");
            break;
        case Q_NUMBER:
            quantity(&t, o->failed ? NAN : QUANTITIES[i].get(&o->r));
            break;
        case Q_STEPS:
            put(&t, ",%ld", o->steps);
            break;
        case Q_REJECTED:
            put(&t, ",%ld", o->rejected);
            break;
        case Q_REASON:
            if (o->failed)
                put_reason(&t, o->reason);
            else
                put(&t, ",");
            break;
        }
    }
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

/* Whether the fields after the axes (at c) are a row of pl's: status, its quantities
 * (numbers or empty), steps and rejected (whole numbers), the reason. */
static int row_fields(const sweep_plan *pl, const char *c)
{
    int failed = strncmp(c, "failed,", 7) == 0;
    if (!failed && strncmp(c, "ok,", 3) != 0)
        return 0;
    c += failed ? 7 : 3;
    for (size_t i = 0; i < N_QUANTITIES; i++)
        if (QUANTITIES[i].kind == Q_NUMBER && included(pl, i) && !number_field(&c, 0))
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
    return row_fields(pl, c) ? sweep_point_index(pl, v) : -1;
}
