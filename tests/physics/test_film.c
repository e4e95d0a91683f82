/* The 2D film (model.md "Checks that need no paper" and Fig. 3 / S7): a uniform front
 * reproduces the 1D column; the strong-acid scene is mirror-symmetric, conserves copper and
 * acid, swells over the centre first, then sends the height maximum outward while the
 * vertical flow at the centre of the interface reverses; the weak-acid scene stays flat. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "film_support.h"
#include "support.h"

static void check_uniform_front(void)
{
    gel_config c1;
    gel_config_defaults(&c1);
    gel_config c2 = c1;
    c2.dimension = 2;
    c2.grid.nx = 8;
    gel1d *col;
    gel_error err;
    if (gel1d_create(&c1, &col, &err) != GEL_OK)
        exit(1);
    gel2d *film = film_create_or_die(&c2);
    double d = 0;
    for (int k = 1; k <= 300; k++) {
        gel_outputs o1, o2;
        if (gel1d_advance(col, 0.01 * k, &err) != GEL_OK)
            exit(1);
        film_advance_or_die(film, 0.01 * k);
        gel1d_outputs_get(col, &o1);
        gel2d_outputs_get(film, &o2);
        d = fmax(d, fabs(o1.h - o2.h));
    }
    check(d <= 1e-4, "uniform front: max |h_2D - h_1D| over 0..3", d, "<= 1e-4");
    gel1d_free(&col);
    gel2d_free(&film);
}

typedef struct {
    double t, centre_minus_far, x_max, vz_centre, asym, spread;
} scene_row;

static double asymmetry(const gel2d *s)
{
    int nx = gel2d_config(s)->grid.nx;
    double *h = malloc(sizeof *h * (size_t)nx), worst = 0;
    if (!h)
        exit(1);
    gel2d_height_profile(s, h);
    for (int j = 1; j < nx; j++)
        worst = fmax(worst, fabs(h[j] - h[nx - j]));
    free(h);
    return worst;
}

static scene_row observe(const gel2d *s, double t)
{
    gel_fields f;
    gel_error err;
    if (gel2d_fields(s, &f, &err) != GEL_OK)
        exit(1);
    int nx = f.nx, ng = f.z.n_gel;
    scene_row r = { .t = t };
    r.centre_minus_far = f.uz[(size_t)ng * nx + nx / 2] - f.uz[(size_t)ng * nx];
    r.vz_centre = f.vz[(size_t)ng * nx + nx / 2]; /* first supernatant cell over the centre */
    gel_fields_free(&f);
    r.spread = film_spread(s, &r.x_max);
    r.asym = asymmetry(s);
    return r;
}

/* Fig. 3's sequence: bump over the centre, maximum moving out, flow reversal at the centre. */
static void check_sequence(const scene_row *r, int n)
{
    int up = 0, down = 0, outward = 1;
    double prev_x = 0.5;
    for (int k = 0; k < n; k++) {
        printf("  t = %.2f  centre - far %.4f  max at x/L = %.3f  vz(centre) %+.2e  spread %.4f\n",
               r[k].t, r[k].centre_minus_far, r[k].x_max, r[k].vz_centre, r[k].spread);
        if (r[k].t > 0.1 && r[k].t < 0.7) {
            up |= r[k].vz_centre > 0 && !down;
            down |= up && r[k].vz_centre < 0;
        }
        if (r[k].t >= 0.4 && r[k].t <= 0.9) {
            outward &= r[k].x_max >= prev_x;
            prev_x = r[k].x_max;
        }
    }
    check(r[3].centre_minus_far > 0.02, "centre minus far-field height at t = 0.2", r[3].centre_minus_far, "> 0.02");
    check(fabs(r[3].x_max - 0.5) < 1e-9, "height maximum at t = 0.2 (x/L)", r[3].x_max, "0.5: over the centre");
    check(r[17].x_max - 0.5 > 0.03, "maximum's distance from the centre at t = 0.9 (x/L)", r[17].x_max - 0.5, "> 0.03");
    check(outward, "maximum moves outward over 0.4..0.9", outward, "1");
    check(up && down, "vertical flow at the centre goes up, then down, in 0.1..0.7", up && down, "1");
}

int main(void)
{
    check_uniform_front();
    gel_config cfg = film_strong(64);
    gel2d *s = film_create_or_die(&cfg);
    gel_outputs o0, o;
    gel2d_outputs_get(s, &o0);
    enum { N = 20 };
    scene_row rows[N];
    double asym = 0, dcu = 0, da = 0, strong_spread = 0;
    for (int k = 0; k < N; k++) {
        film_advance_or_die(s, 0.05 * (k + 1));
        rows[k] = observe(s, 0.05 * (k + 1));
        gel2d_outputs_get(s, &o);
        asym = fmax(asym, rows[k].asym);
        strong_spread = fmax(strong_spread, rows[k].spread);
        dcu = fmax(dcu, fabs(o.cu_total - o0.cu_total) / o0.cu_total);
        da = fmax(da, fabs(o.acid_total - o0.acid_total) / o0.acid_total);
    }
    check_sequence(rows, N);
    check(asym < 1e-9, "mirror asymmetry max |h(x) - h(L - x)|", asym, "< 1e-9");
    check(dcu <= 1e-10, "copper drift (relative)", dcu, "<= 1e-10");
    check(da <= 1e-10, "acid drift (relative)", da, "<= 1e-10");
    gel2d_free(&s);

    gel_config weak = film_weak(64);
    s = film_create_or_die(&weak);
    double weak_spread = 0;
    for (int k = 1; k <= 240; k++) {
        film_advance_or_die(s, 0.1 * k);
        weak_spread = fmax(weak_spread, film_spread(s, NULL));
    }
    printf("  lateral height differences: strong %.4f (to t = 1), weak %.4f (to t = 24)\n",
           strong_spread, weak_spread);
    check(weak_spread < strong_spread / 5, "weak / strong lateral differences", weak_spread / strong_spread, "< 0.2");
    gel2d_free(&s);
    return checks_result();
}
