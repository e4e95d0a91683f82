#include "summary.h"

#include <errno.h>
#include <math.h>
#include <string.h>

/* ---- a minimal JSON emitter: objects, arrays, numbers and plain strings */

typedef struct {
    FILE *f;
    int first; /* nothing written yet at the current nesting level */
} json;

static void sep(json *j)
{
    if (!j->first)
        fputc(',', j->f);
    j->first = 0;
}

static void key(json *j, const char *k)
{
    sep(j);
    if (k)
        fprintf(j->f, "\n\"%s\": ", k);
}

static void open_(json *j, const char *k, char c)
{
    key(j, k);
    fputc(c, j->f);
    j->first = 1;
}

static void close_(json *j, char c)
{
    fputc(c, j->f);
    j->first = 0;
}

static void num(json *j, const char *k, double v)
{
    key(j, k);
    if (isfinite(v))
        fprintf(j->f, "%.10g", v);
    else
        fputs("null", j->f);
}

/* s is escaped for quotes, backslashes and control characters. */
static void str(json *j, const char *k, const char *s)
{
    key(j, k);
    fputc('"', j->f);
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            fprintf(j->f, "\\%c", c);
        else if (c < 0x20)
            fprintf(j->f, "\\u%04x", c);
        else
            fputc(c, j->f);
    }
    fputc('"', j->f);
}

/* ---- the summary */

static void write_column(json *j, const derived_result *r)
{
    num(j, "h0", r->h0);
    num(j, "h_end", r->h_end);
    num(j, "h_peak", r->h_peak);
    num(j, "t_peak", r->t_peak);
    open_(j, "acid_steps", '[');
    for (int s = 0; s < r->n_segments; s++) {
        open_(j, NULL, '{');
        num(j, "t_start", r->seg[s].t_start);
        num(j, "h_start", r->seg[s].h_start);
        num(j, "h_peak", r->seg[s].h_peak);
        num(j, "t_peak", r->seg[s].t_peak);
        num(j, "swelling", r->seg[s].swelling);
        close_(j, '}');
    }
    close_(j, ']');
    open_(j, "bound_cu", '{');
    num(j, "initial", r->b0);
    num(j, "at_peak", r->b_at_peak);
    open_(j, "release", '[');
    for (int i = 0; i < DERIVED_RELEASE; i++) {
        open_(j, NULL, '{');
        num(j, "fraction_released", r->release_fraction[i]);
        num(j, "t", r->t_release[i]);
        close_(j, '}');
    }
    close_(j, ']');
    close_(j, '}');
}

static void write_fits(json *j, const derived_result *r)
{
    static const char *const names[DERIVED_FITS] = { "tau_r1", "tau_r2" };
    open_(j, "decay_fits", '[');
    for (int q = 0; q < DERIVED_FITS; q++) {
        const derived_fit *f = &r->fit[q];
        open_(j, NULL, '{');
        str(j, "name", names[q]);
        num(j, "t_from", f->t_from);
        num(j, "t_to", f->t_to);
        num(j, "tau", f->tau);
        num(j, "tau_local_min", f->tau_local_min);
        num(j, "tau_local_max", f->tau_local_max);
        num(j, "samples", (double)f->samples);
        close_(j, '}');
    }
    close_(j, ']');
}

static void write_work(json *j, const derived_result *r)
{
    open_(j, "hysteresis", '{');
    num(j, "dw", r->dw);
    num(j, "dw_without_offset", r->dw_without_offset);
    num(j, "dw_coarse", r->dw_coarse);
    num(j, "dw_coarse_min", r->dw_coarse_min);
    num(j, "dw_coarse_max", r->dw_coarse_max);
    num(j, "coarse_dt", DERIVED_COARSE_DT);
    num(j, "dW_uJ", r->dW_uJ);
    num(j, "power_mW_per_kg", r->power_mW_per_kg);
    close_(j, '}');
    open_(j, "strain", '{');
    num(j, "peak", r->strain_peak);
    num(j, "rate_mean_per_s", r->strain_rate_mean);
    num(j, "rate_max_per_s", r->strain_rate_max);
    close_(j, '}');
}

static void write_film(json *j, const derived_result *r)
{
    static const double at[3] = DERIVED_FRONT_TIMES;
    open_(j, "film", '{');
    num(j, "t_max_leaves_centre", r->t_leave_centre);
    num(j, "t_flow_reversal", r->t_flow_reversal);
    num(j, "qz_up_max", r->qz_up_max);
    num(j, "flow_first_sign", r->flow_first_sign);
    num(j, "flow_sign_changes", r->n_flow_signs);
    open_(j, "t_flow_sign_change", '[');
    for (int i = 0; i < r->n_flow_signs && i < DERIVED_SIGNS; i++)
        num(j, NULL, r->t_flow_sign[i]);
    close_(j, ']');
    num(j, "qz_max_abs", r->qz_max_abs);
    num(j, "front_window_from", r->front_window[0]);
    num(j, "front_window_to", r->front_window[1]);
    num(j, "front_speed_left", r->front_speed_left);
    num(j, "front_speed_right", r->front_speed_right);
    open_(j, "front_right", '[');
    for (int i = 0; i < 3; i++) {
        open_(j, NULL, '{');
        num(j, "t", at[i]);
        num(j, "x_over_Lambda", r->front_x_right_at[i]);
        close_(j, '}');
    }
    close_(j, ']');
    num(j, "range_max", r->range_max);
    num(j, "t_range_max", r->t_range_max);
    close_(j, '}');
}

io_status summary_write_json(FILE *f, const char *name, const char *preset, const char *model,
                             const derived_result *r, io_error *err)
{
    json j = { .f = f, .first = 1 };
    open_(&j, NULL, '{');
    str(&j, "preset", preset);
    str(&j, "model", model);
    num(&j, "dimension", r->dimension);
    num(&j, "t_end", r->t_end);
    num(&j, "sample_dt", DERIVED_DT);
    write_column(&j, r);
    write_fits(&j, r);
    write_work(&j, r);
    if (r->dimension == 2)
        write_film(&j, r);
    close_(&j, '}');
    fputc('\n', f);
    if (fflush(f) != 0 || ferror(f))
        return io_fail(err, IO_EFAIL, "cannot write %s: %s", name, strerror(errno));
    return IO_OK;
}

/* A time, or "never" for one that did not come (NaN). */
static const char *when(double t, char *buf, size_t size)
{
    if (isnan(t))
        return "never";
    snprintf(buf, size, "%.4g", t);
    return buf;
}

void summary_print(FILE *f, const char *prefix, const derived_result *r)
{
    char t50[32], t90[32];
    fprintf(f, "%sh(0) = %.6f   peak h = %.6f at t = %.4g   bound copper 50 %% / 90 %% released "
            "at t = %s / %s\n", prefix, r->h0, r->h_peak, r->t_peak,
            when(r->t_release[0], t50, sizeof t50), when(r->t_release[1], t90, sizeof t90));
    /* the decay after one burst, once its first window is reached */
    if (r->n_segments == 1 && r->fit[0].samples > 1)
        fprintf(f, "%stau_r1 = %.3g (fit over t = %g-%g)   tau_r2 = %.3g (t = %g-%g)\n", prefix,
                r->fit[0].tau, r->fit[0].t_from, r->fit[0].t_to, r->fit[1].tau, r->fit[1].t_from,
                r->fit[1].t_to);
    fprintf(f, "%sstrain rate mean %.3g, max %.3g 1/s   hysteresis work dw = %.4g (%.3g uJ, %.3g "
            "mW/kg with the SI's sample)\n", prefix, r->strain_rate_mean, r->strain_rate_max,
            r->dw, r->dW_uJ, r->power_mW_per_kg);
    for (int s = 0; r->n_segments > 1 && s < r->n_segments; s++)
        fprintf(f, "%sacid step %d (t >= %g): swelling %.3g %% H\n", prefix, s + 1,
                r->seg[s].t_start, 100 * r->seg[s].swelling);
    if (r->dimension != 2)
        return;
    char tl[32], tr[32];
    fprintf(f, "%sfilm: maximum leaves the centre at t = %s; interface flow at x = L/2 turns down "
            "at t = %s (%d sign changes)\n", prefix, when(r->t_leave_centre, tl, sizeof tl),
            when(r->t_flow_reversal, tr, sizeof tr), r->n_flow_signs);
    fprintf(f, "%sfilm: fronts %.3g H/tau (t %g-%g); lateral range max %.3g at t = %.4g\n", prefix,
            r->front_speed_right, r->front_window[0], r->front_window[1], r->range_max,
            r->t_range_max);
}
