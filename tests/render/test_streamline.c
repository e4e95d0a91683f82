/* Streamline integration (plain C) on fields with known streamlines: a rigid rotation
 * (circles about the centre) and a uniform flow (evenly spaced straight lines). */
#include <math.h>
#include <stdio.h>

#include "streamline.h"

static int failures;
#define CHECK(ok, ...) do { if (!(ok)) { printf("FAIL: " __VA_ARGS__); putchar('\n'); failures++; } } while (0)

static int rotation(void *ctx, double x, double y, double *u, double *v)
{
    (void)ctx;
    *u = -(y - 0.5);
    *v = x - 0.5;
    return 0;
}

static int uniform(void *ctx, double x, double y, double *u, double *v)
{
    (void)ctx, (void)x, (void)y;
    *u = 2;
    *v = 0;
    return 0;
}

/* Points of different lines keep at least sep_test * spacing apart (minus one step). */
static double min_separation(const gv_sl_set *s)
{
    double best = INFINITY;
    for (int a = 0; a < s->n; a++)
        for (int b = a + 1; b < s->n; b++)
            for (int i = 0; i < s->line[a].n; i += 3)
                for (int j = 0; j < s->line[b].n; j += 3)
                    best = fmin(best, hypot(s->line[a].x[i] - s->line[b].x[j],
                                            s->line[a].y[i] - s->line[b].y[j]));
    return best;
}

static void test_rotation(void)
{
    gv_sl_opts o;
    gv_sl_set s = { 0 };
    gv_sl_defaults(&o, 0, 0, 1, 1);
    o.spacing = 0.08;
    o.step = 0.01;
    CHECK(gv_streamlines(&o, rotation, NULL, &s) == 0, "rotation: out of memory");
    CHECK(s.n >= 4, "rotation: %d lines, want several rings", s.n);
    double worst = 0;
    for (int k = 0; k < s.n; k++) {
        const gv_streamline *l = &s.line[k];
        double r0 = hypot(l->x[0] - 0.5, l->y[0] - 0.5);
        for (int i = 0; i < l->n; i++)
            worst = fmax(worst, fabs(hypot(l->x[i] - 0.5, l->y[i] - 0.5) - r0));
        /* counter-clockwise in (x, y): the cross product of r and the step is positive */
        if (l->n > 2) {
            double cross = (l->x[0] - 0.5) * (l->y[1] - l->y[0]) - (l->y[0] - 0.5) * (l->x[1] - l->x[0]);
            CHECK(cross > 0, "rotation: line %d runs against the flow", k);
        }
    }
    CHECK(worst < 1e-5, "rotation: radius drifts by %g along a line", worst);
    double sep = min_separation(&s);
    CHECK(sep > 0.5 * o.spacing - o.step, "rotation: lines %g apart", sep);
    gv_sl_set_free(&s);
}

static void test_uniform(void)
{
    gv_sl_opts o;
    gv_sl_set s = { 0 };
    gv_sl_defaults(&o, 0, 0, 2, 1);
    o.spacing = 0.1;
    o.step = 0.02;
    CHECK(gv_streamlines(&o, uniform, NULL, &s) == 0, "uniform: out of memory");
    CHECK(s.n == 10, "uniform: %d lines, want one per spacing (10)", s.n);
    for (int k = 0; k < s.n; k++) {
        const gv_streamline *l = &s.line[k];
        double dy = 0;
        for (int i = 0; i < l->n; i++)
            dy = fmax(dy, fabs(l->y[i] - l->y[0]));
        CHECK(dy < 1e-12, "uniform: line %d bends by %g", k, dy);
        CHECK(l->x[0] < 0.03 && l->x[l->n - 1] > 1.97, "uniform: line %d spans %g..%g, want "
              "the whole width", k, l->x[0], l->x[l->n - 1]);
        CHECK(fabs(l->y[0] - (k + 0.5) * 0.1) < 1e-9, "uniform: line %d at y = %g", k, l->y[0]);
        CHECK(fabs(l->speed[0] - 2) < 1e-12, "uniform: speed %g, want 2", l->speed[0]);
    }
    gv_sl_set_free(&s);
}

/* A slow region (below min_speed) gets no lines. */
static int half_still(void *ctx, double x, double y, double *u, double *v)
{
    (void)ctx;
    *u = x < 0.5 ? 1e-9 : 1;
    *v = 0.1 * (y - 0.5) * 0;
    return 0;
}

static void test_threshold(void)
{
    gv_sl_opts o;
    gv_sl_set s = { 0 };
    gv_sl_defaults(&o, 0, 0, 1, 1);
    o.spacing = 0.1;
    o.step = 0.01;
    o.min_speed = 1e-4;
    CHECK(gv_streamlines(&o, half_still, NULL, &s) == 0, "threshold: out of memory");
    for (int k = 0; k < s.n; k++)
        for (int i = 0; i < s.line[k].n; i++)
            CHECK(s.line[k].x[i] > 0.49, "threshold: a line enters the still half at x = %g",
                  s.line[k].x[i]);
    CHECK(s.n == 10, "threshold: %d lines in the moving half, want 10", s.n);
    gv_sl_set_free(&s);
}

int main(void)
{
    test_rotation();
    test_uniform();
    test_threshold();
    if (failures)
        printf("%d check(s) failed\n", failures);
    return failures != 0;
}
