#include "progress.h"

#include <math.h>

void progress_start(progress *p, FILE *out, int tty, double t0, double t_end, double wall)
{
    *p = (progress){ .out = out, .tty = tty, .t0 = t0, .t_end = t_end, .wall0 = wall,
                     .last_draw = -INFINITY };
}

/* The fraction of the simulated span done, in [0, 1]. */
static double done(const progress *p, double t)
{
    double span = p->t_end - p->t0;
    double f = span > 0 ? (t - p->t0) / span : 1;
    return f < 0 ? 0 : f > 1 ? 1 : f;
}

/* "1h02m", "3m05s", "12s" or "?" (nothing to extrapolate from yet). */
static void format_eta(double seconds, char *buf, size_t size)
{
    if (!isfinite(seconds) || seconds < 0) {
        snprintf(buf, size, "?");
        return;
    }
    long s = lround(seconds);
    if (s >= 3600)
        snprintf(buf, size, "%ldh%02ldm", s / 3600, s / 60 % 60);
    else if (s >= 60)
        snprintf(buf, size, "%ldm%02lds", s / 60, s % 60);
    else
        snprintf(buf, size, "%lds", s);
}

static void print_line(progress *p, const progress_state *s, double f, double wall)
{
    char eta[32], frames[40] = "";
    double elapsed = wall - p->wall0;
    format_eta(f > 0 ? elapsed * (1 - f) / f : NAN, eta, sizeof eta);
    if (s->frames >= 0)
        snprintf(frames, sizeof frames, "  frames %ld", s->frames);
    fprintf(p->out, "%sgelview: %5.1f%%  t = %.4g of %g  steps %ld%s  ETA %s%s",
            p->tty ? "\r" : "", 100 * f, s->t, p->t_end, s->steps, frames, eta,
            p->tty ? "\033[K" : "\n");
    fflush(p->out);
}

void progress_update(progress *p, const progress_state *s, double wall)
{
    if (!p->out || wall - p->wall0 < PROGRESS_QUIET_S)
        return;
    double f = done(p, s->t);
    if (p->tty) {
        if (wall - p->last_draw < 0.5)
            return;
        p->last_draw = wall;
        p->drawn = 1;
        print_line(p, s, f, wall);
        return;
    }
    int tenths = (int)floor(10 * f + 1e-9);
    if (tenths <= p->tenths)
        return;
    p->tenths = tenths;
    print_line(p, s, f, wall);
}

void progress_end(progress *p, const progress_state *s, double wall)
{
    if (!p->drawn)
        return;
    print_line(p, s, done(p, s->t), wall);
    fputc('\n', p->out);
    p->drawn = 0;
}
