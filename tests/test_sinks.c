/* "Add an output" (docs/architecture.md): a toy sink registered from the test through the
 * path every output takes (out_sinks_add), run by the one run loop (out_run.h) on a real
 * column beside the real CSV sink. It counts its snapshots and records their times: one at
 * every row (k * output_dt, the last t_end) and one at a time of its own between two rows,
 * where alone it asks for the fields; finish() once at the end, close() once. A sink that
 * fails stops the loop with its message after the row it failed at. */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csv.h"
#include "out_run.h"
#include "unit_check.h"

typedef struct {
    double extra;        /* a time of its own, between two rows */
    long fail_at;        /* the row whose write fails (LONG_MIN: none) */
    int n;
    double t[16];
    long row[16];
    int had_fields[16];
    int finished, closed;
} toy;

static double toy_next(void *self, const out_clock *c)
{
    const toy *y = self;
    return c->now < y->extra && y->extra < c->t_row ? y->extra : c->t_row;
}

static int toy_needs_fields(void *self, const out_stop *at)
{
    const toy *y = self;
    return at->t == y->extra;
}

static io_status toy_write(void *self, const out_snapshot *snap, io_error *err)
{
    toy *y = self;
    if (snap->at.row == y->fail_at)
        return io_fail(err, IO_EFAIL, "toy: row %ld refused", snap->at.row);
    if (y->n < 16) {
        y->t[y->n] = snap->out->t;
        y->row[y->n] = snap->at.row;
        y->had_fields[y->n] = snap->fields && snap->fields->nx == 1 && snap->fields->t == snap->at.t;
    }
    y->n++;
    return IO_OK;
}

static io_status toy_finish(void *self, const out_snapshot *end, io_error *err)
{
    (void)err;
    toy *y = self;
    y->finished += end->at.last;
    return IO_OK;
}

static io_status toy_close(void *self, io_error *err)
{
    (void)err;
    ((toy *)self)->closed++;
    return IO_OK;
}

static const out_sink_ops TOY_SINK = { .name = "toy", .next = toy_next,
                                       .needs_fields = toy_needs_fields, .write = toy_write,
                                       .finish = toy_finish, .close = toy_close };

static gel_sim *column(void)
{
    gel_config cfg;
    gel_error err;
    gel_sim *s = NULL;
    gel_config_defaults(&cfg);
    cfg.run.t_end = 0.5;
    cfg.run.output_dt = 0.1;
    if (gel_sim_create(&cfg, &s, &err) != GEL_OK)
        printf("FAIL: the column: %s\n", err.msg);
    return s;
}

static int lines(FILE *f)
{
    int n = 0, c;
    rewind(f);
    while ((c = fgetc(f)) != EOF)
        n += c == '\n';
    return n;
}

/* The toy beside the CSV, through the whole run. */
static void toy_with_csv(void)
{
    gel_sim *s = column();
    FILE *f = tmpfile();
    io_error err;
    csv_out *rows = NULL;
    toy y = { .extra = 0.25, .fail_at = LONG_MIN };
    out_sinks set = { .n = 0 };
    check(s && f && csv_write_header(f, "tmp", &err) == IO_OK, "the column and a CSV");
    int header = lines(f);
    check(csv_out_open(f, "tmp", &rows, &err) == IO_OK &&
          out_sinks_add(&set, &CSV_SINK, rows, &err) == IO_OK &&
          out_sinks_add(&set, &TOY_SINK, &y, &err) == IO_OK, "registered: the CSV and the toy");
    out_run run;
    out_run_init(&run, s, &set, 0);
    out_run_result res = out_run_all(&run);
    check(res == OUT_RUN_END, "the loop runs to the end");
    if (res != OUT_RUN_END)
        printf("  result %d, n %d, %s / %s\n", res, y.n, run.err.msg, run.gerr.msg);
    gel_outputs out;
    out_snapshot end = out_run_snapshot(&run, &out);
    check(out_sinks_finish(&set, &end, &err) == IO_OK && y.finished == 1, "finish() once, at the last row");
    check(out_sinks_close(&set, &err) == IO_OK && y.closed == 1 && set.n == 0, "close() once");
    double expect[] = { 0, 0.1, 0.2, 0.25, 3 * 0.1, 4 * 0.1, 0.5 };
    long rows_expect[] = { 0, 1, 2, -1, 3, 4, 5 };
    check(y.n == 7 && run.rows == 6, "7 snapshots: 6 rows and its own time");
    for (int i = 0; i < 7 && i < y.n; i++) {
        check(y.t[i] == expect[i] && y.row[i] == rows_expect[i], "each at its time, rows k * dt");
        check(y.had_fields[i] == (i == 3), "the fields only where it asked for them");
    }
    check(csv_out_close(&rows, &err) == IO_OK && lines(f) == header + 6,
          "the CSV got the 6 rows and not the toy's own time");
    fclose(f);
    gel_sim_free(&s);
}

/* A sink that fails at row 2: the loop stops there with the sink's message. */
static void toy_fails(void)
{
    gel_sim *s = column();
    toy y = { .extra = INFINITY, .fail_at = 2 };
    out_sinks set = { .n = 0 };
    io_error err;
    check(s && out_sinks_add(&set, &TOY_SINK, &y, &err) == IO_OK, "registered: the failing toy");
    out_run run;
    out_run_init(&run, s, &set, 0);
    check(out_run_all(&run) == OUT_RUN_SINK && run.status == IO_EFAIL &&
          strcmp(run.err.msg, "toy: row 2 refused") == 0, "the loop stops with its message");
    check(run.last_done == 2 && y.n == 2, "after rows 0 and 1 written, at row 2");
    out_sinks_close(&set, &err);
    gel_sim_free(&s);
}

int main(void)
{
    toy_with_csv();
    toy_fails();
    return checks_done();
}
