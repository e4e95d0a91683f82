#include "out_schedule.h"

#include <math.h>

/* Relative to output_dt: a multiple of it this close to t_end is t_end. */
static const double GRID_SLACK = 1e-9;

long out_grid_last(const gel_run_opts *r)
{
    long n = (long)floor(r->t_end / r->output_dt + GRID_SLACK);  /* whole intervals */
    return fabs(n * r->output_dt - r->t_end) <= GRID_SLACK * r->output_dt ? n : n + 1;
}

/* Row k's time given the last row's index. */
static double row_time(const gel_run_opts *r, long k, long last)
{
    return k == last ? r->t_end : k * r->output_dt;
}

int out_grid_time(const gel_run_opts *r, long k, double *t)
{
    long last = out_grid_last(r);
    if (k > last)
        return 0;
    *t = row_time(r, k, last);
    return 1;
}

long out_grid_row_after(const gel_run_opts *r, double t)
{
    long k = (long)floor(t / r->output_dt + GRID_SLACK) + 1;
    double tk;
    while (out_grid_time(r, k, &tk) && tk <= t)
        k++;
    return k;
}

out_clock out_schedule_clock(const gel_run_opts *r, long row, double now)
{
    return out_schedule_clock_last(r, row, out_grid_last(r), now);
}

out_clock out_schedule_clock_last(const gel_run_opts *r, long row, long last, double now)
{
    return (out_clock){ .now = now, .t_row = row > last ? INFINITY : row_time(r, row, last),
                        .row = row, .last_row = last };
}

int out_schedule_next(const out_clock *c, const double *want, int n, out_stop *stop)
{
    if (c->row > c->last_row)
        return 0;
    double t = c->t_row;
    for (int i = 0; i < n; i++)
        if (want[i] < t)
            t = want[i];
    if (t < c->now)
        t = c->now;
    int is_row = t == c->t_row;
    *stop = (out_stop){ .t = t, .row = is_row ? c->row : -1,
                        .last = is_row && c->row == c->last_row };
    return 1;
}

int out_schedule_due(double want, const out_stop *stop)
{
    return want <= stop->t;
}
