/* The output schedule (out_schedule.h): row times are k * output_dt as a product (never a
 * running sum), the last row exactly t_end; a stop is the earliest of the next row and what
 * the sinks want at or before it; ties make one stop at which every sink that asked is due;
 * a sink wanting no more (INFINITY) is never due; the run ends after its last row. */
#include <math.h>
#include <stdio.h>

#include "out_schedule.h"
#include "unit_check.h"

static void grid(void)
{
    gel_run_opts r = { .t_end = 1.0, .output_dt = 0.1 };
    double t = -1;
    check(out_grid_last(&r) == 10, "t_end 1, dt 0.1: the last row is 10");
    check(out_grid_time(&r, 3, &t) && t == 3 * 0.1, "row 3 is 3 * 0.1 (0.30000000000000004)");
    check(out_grid_time(&r, 10, &t) && t == 1.0, "the last row is t_end exactly");
    check(!out_grid_time(&r, 11, &t), "no row after the last");
    r.t_end = 1.05;
    check(out_grid_last(&r) == 11 && out_grid_time(&r, 11, &t) && t == 1.05,
          "t_end 1.05: an 11th row, at t_end");
    check(out_grid_time(&r, 10, &t) && t == 10 * 0.1, "and row 10 at 10 * 0.1");
    check(out_grid_row_after(&r, 3 * 0.1) == 4 && out_grid_row_after(&r, 0) == 1 &&
          out_grid_row_after(&r, 0.35) == 4, "the row after a time on the grid and between");
    check(out_grid_row_after(&r, 1.05) == 12, "after t_end (not a multiple): no row left");
    r.t_end = 1.0 + 1e-12;
    check(out_grid_last(&r) == 10 && out_grid_time(&r, 10, &t) && t == r.t_end,
          "a multiple within 1e-9 dt of t_end is the last row, at t_end");
}

/* k * dt against the running sum that a loop adding dt would make: they part, and the grid
 * keeps the product. */
static void no_drift(void)
{
    gel_run_opts r = { .t_end = 1000, .output_dt = 1e-3 };
    double sum = 0, t;
    long parted = -1;
    for (long k = 1; k < 1000000; k++) {
        sum += r.output_dt;
        check(out_grid_time(&r, k, &t), "a row before the last");
        if (t != k * r.output_dt) {
            check(0, "row k is k * dt");
            break;
        }
        if (parted < 0 && sum != t)
            parted = k;
    }
    check(parted > 0, "the running sum parts from k * dt (the test can see drift)");
    check(fabs(sum - 1000) > 1e-12, "after 1e6 rows the sum has drifted from 1000");
}

static void stops(void)
{
    gel_run_opts r = { .t_end = 1.0, .output_dt = 0.1 };
    out_stop s;
    out_clock c = out_schedule_clock(&r, 0, 0.0);
    check(out_schedule_next(&c, NULL, 0, &s) && s.t == 0 && s.row == 0 && !s.last,
          "no sinks: row 0 at t = 0");
    c = out_schedule_clock(&r, 3, 0.2);
    double want[3] = { 0.25, INFINITY, 0.3 };
    check(out_schedule_next(&c, want, 3, &s) && s.t == 0.25 && s.row == -1,
          "a sink wanting 0.25 before row 3: a stop at 0.25, not a row");
    check(out_schedule_due(want[0], &s) && !out_schedule_due(want[1], &s) &&
          !out_schedule_due(want[2], &s), "only that sink is due there");
    c = out_schedule_clock(&r, 3, 0.25);
    want[0] = c.t_row;
    want[2] = c.t_row;
    check(out_schedule_next(&c, want, 3, &s) && s.t == 3 * 0.1 && s.row == 3,
          "two sinks wanting row 3's time: one stop, the row");
    check(out_schedule_due(want[0], &s) && out_schedule_due(want[2], &s) &&
          !out_schedule_due(want[1], &s), "both due at the tie, INFINITY never");
    want[0] = 0.1;  /* earlier than now: at once */
    check(out_schedule_next(&c, want, 1, &s) && s.t == 0.25 && s.row == -1,
          "a want before now is a stop at now");
    want[0] = 0.5;  /* after the row: not before it */
    check(out_schedule_next(&c, want, 1, &s) && s.row == 3 && !out_schedule_due(0.5, &s),
          "a want after the next row waits for that row");
    c = out_schedule_clock(&r, 10, 0.9);
    check(out_schedule_next(&c, NULL, 0, &s) && s.t == 1.0 && s.row == 10 && s.last,
          "row 10 is the last, at t_end");
    c = out_schedule_clock(&r, 11, 1.0);
    want[0] = 0.0;
    check(!out_schedule_next(&c, want, 1, &s) && isinf(c.t_row),
          "after the last row: no stop, whatever a sink wants");
}

/* A whole run driven by the schedule with a sink wanting every 0.25 (clipped to the row, as
 * frames are) and one wanting every third row: the stops in order. */
static void whole_run(void)
{
    gel_run_opts r = { .t_end = 0.6, .output_dt = 0.1 };
    double now = 0, expect[] = { 0, 0.1, 0.2, 0.25, 3 * 0.1, 0.4, 0.5, 0.6 };
    long rows_expect[] = { 0, 1, 2, -1, 3, 4, 5, 6 }, row = 0, third = 0;
    int n = 0, frames = 0, thirds = 0;
    double next_frame = 0;
    out_stop s;
    for (;;) {
        out_clock c = out_schedule_clock(&r, row, now);
        double want[2] = { fmin(next_frame, c.t_row), c.row % 3 == 0 ? c.t_row : INFINITY };
        if (!out_schedule_next(&c, want, 2, &s))
            break;
        check(n < 8 && s.t == expect[n] && s.row == rows_expect[n], "the stops in order");
        if (next_frame <= s.t)
            frames++, next_frame += 0.25;
        thirds += out_schedule_due(want[1], &s);
        third += s.row >= 0 && s.row % 3 == 0;
        row += s.row >= 0;
        now = s.t;
        n++;
    }
    check(n == 8, "8 stops: 7 rows and the frame at 0.25");
    check(frames == 3 && thirds == 3 && third == 3, "3 frames (0, 0.25, 0.5), rows 0, 3, 6");
}

int main(void)
{
    grid();
    no_drift();
    stops();
    whole_run();
    return checks_done();
}
