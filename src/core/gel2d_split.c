/* The 2D film's pieces for the split methods and the per-step check (gel2d_internal.h):
 * the point-wise reaction step of Strang splitting, the validity of each accepted step, and
 * the explicit stability limits.
 *
 * Physical space here is the nx points of the film with a plain transform (the Nyquist mode,
 * which the state does not carry, is dropped on the way back), not the 3nx/2 de-aliasing
 * points of the reaction terms: the reactions' flow over a step is not a polynomial in the
 * fields, so no padding removes its aliasing, and on nx points the transform back is the
 * exact inverse of the one out for every state the film can hold. */
#include <math.h>
#include <string.h>

#include "gel2d_internal.h"
#include "react_point.h"

/* Line k ng + i: species k in gel cell i; the last line: u_z at the gel's top node. */
static int n_lines(const gel2d *s) { return s->ch->n * s->ng + 1; }
static int n_half(const gel2d *s) { return s->nx / 2 + 1; }
static int line_index(const gel2d *s, int line)
{
    return line < s->ch->n * s->ng ? jg(s, line % s->ng, line / s->ng) : juz(s, s->ng);
}

gel_status gel2d_split_build(gel2d *s, gel_error *err)
{
    int lines = n_lines(s), half = n_half(s), n = s->nx;
    s->pt_spec = fftw_malloc(sizeof(fftw_complex) * (size_t)lines * (size_t)half);
    s->pt_phys = fftw_malloc(sizeof(double) * (size_t)lines * (size_t)n);
    if (!s->pt_spec || !s->pt_phys)
        return gel_fail(err, GEL_ENOMEM, NAN, "gel2d: out of memory");
    s->pt_c2r = fftw_plan_many_dft_c2r(1, &n, lines, s->pt_spec, NULL, 1, half, s->pt_phys, NULL,
                                       1, n, FFTW_ESTIMATE);
    s->pt_r2c = fftw_plan_many_dft_r2c(1, &n, lines, s->pt_phys, NULL, 1, n, s->pt_spec, NULL, 1,
                                       half, FFTW_ESTIMATE);
    if (!s->pt_c2r || !s->pt_r2c)
        return gel_fail(err, GEL_ENOMEM, NAN, "gel2d: FFTW planning failed");
    return GEL_OK;
}

void gel2d_split_free(gel2d *s)
{
    if (s->pt_c2r)
        fftw_destroy_plan(s->pt_c2r);
    if (s->pt_r2c)
        fftw_destroy_plan(s->pt_r2c);
    fftw_free(s->pt_spec);
    fftw_free(s->pt_phys);
}

/* The gel cells' species and the top u_z of y on the nx points, into s->pt_phys. */
static void to_points(gel2d *s, const double *y)
{
    int half = n_half(s);
    for (int l = 0; l < n_lines(s); l++) {
        fftw_complex *L = s->pt_spec + (size_t)l * half;
        int idx = line_index(s, l);
        for (int m = 0; m < s->nm; m++)
            L[m] = mode_coef(s, y, (size_t)s->nb, m, idx);
        for (int m = s->nm; m < half; m++)
            L[m] = 0;
    }
    fftw_execute(s->pt_c2r);
}

/* The species lines of s->pt_phys back into y's coefficients. */
static void species_from_points(gel2d *s, double *y)
{
    fftw_execute(s->pt_r2c);
    int half = n_half(s);
    double scale = 1.0 / s->nx;
    for (int l = 0; l < s->ch->n * s->ng; l++) {
        const fftw_complex *L = s->pt_spec + (size_t)l * half;
        int idx = line_index(s, l);
        for (int m = 0; m < s->nm; m++) {
            mode_set(s, y, (size_t)s->nb, m, idx, scale * creal(L[m]) + I * (scale * cimag(L[m])));
        }
    }
}

/* As gel1d's: sub-steps at a thousandth of the run's tolerances. */
static const double REACT_TOL_FRACTION = 1e-3;

/* One point's reactions over dt; its species are strided by ng nx in s->pt_phys. */
static gel_status react_one(gel2d *s, int i, int x, double dt, const react_point_opts *o,
                            gel_error *err)
{
    double v[GEL_SPECIES_MAX];
    size_t stride = (size_t)s->ng * s->nx, at = (size_t)i * s->nx + x;
    for (int k = 0; k < s->ch->n; k++)
        v[k] = s->pt_phys[at + k * stride];
    gel_status st = react_point_advance(s->ch, &s->cfg.model, v, dt, o, err);
    for (int k = 0; k < s->ch->n; k++)
        s->pt_phys[at + k * stride] = v[k];
    return st;
}

gel_status gel2d_react_advance(void *ctx, double *y, double dt, gel_error *err)
{
    gel2d *s = ctx;
    const gel_solver_opts *so = &s->cfg.solver;
    const react_point_opts o = { .rtol = REACT_TOL_FRACTION * so->rtol,
                                 .atol = REACT_TOL_FRACTION * so->atol, .max_substeps = 100000 };
    to_points(s, y);
    double t0 = gel_clock();
    for (int i = 0; i < s->ng; i++)
        for (int x = 0; x < s->nx; x++) {
            gel_status st = react_one(s, i, x, dt, &o, err);
            if (st != GEL_OK)
                return st;
        }
    s->timing.reactions += gel_clock() - t0;
    species_from_points(s, y);
    return GEL_OK;
}

/* ---- the validity of each accepted step (ode_problem.check), as gel1d's */


static double last_step(const gel2d *s)
{
    ode_step_points p = ode_get_last_step(s->drv.integ);
    return p.t - p.t_old;
}

/* The gel cells' volume fractions and the height on the nx points. */
static gel_status check_points(gel2d *s, double t, gel_error *err)
{
    double floor = -GEL_NEGATIVE_TOL_FOURIER * s->cfg.model.phi_star, L = s->cfg.model.Lambda;
    const double *top = s->pt_phys + (size_t)(n_lines(s) - 1) * s->nx;
    for (int x = 0; x < s->nx; x++)
        if (!(1.0 + top[x] > 0))
            return gel_fail(err, GEL_EHEIGHT, t, "gel height h = %.3g at x = %.4g is not positive "
                            "after a step of %.3g", 1.0 + top[x], L * x / s->nx, last_step(s));
    for (int l = 0; l + 1 < n_lines(s); l++)
        for (int x = 0; x < s->nx; x++) {
            double v = s->pt_phys[(size_t)l * s->nx + x];
            if (v < floor)
                return gel_fail(err, GEL_ENEGATIVE, t,
                                "negative volume fraction %s = %.3g in gel cell %d at x = %.4g "
                                "after a step of %.3g: beyond the method's stability limit",
                                s->ch->sp[l / s->ng].name, v, l % s->ng, L * x / s->nx,
                                last_step(s));
        }
    return GEL_OK;
}

gel_status gel2d_check_state(void *ctx, double t, const double *y, gel_error *err)
{
    gel2d *s = ctx;
    for (int i = 0; i < s->n; i++)
        if (!isfinite(y[i]))
            return gel_fail(err, GEL_ENAN, t, "non-finite state (blow-up) after a step of %.3g",
                            last_step(s));
    to_points(s, y);
    return check_points(s, t, err);
}

/* The diffusion limit across the film's fastest mode; the reactions' at the x-mean fields
 * (mode 0 of the output state). */
void gel2d_explicit_limits(const gel2d *s, gel_explicit_limits *lim)
{
    lim->diffusion = gel_diffusion_limit(&s->col, &s->grid, &s->co, kx(s, s->nm - 1));
    lim->reaction = INFINITY;
    for (int i = 0; i < s->ng; i++)
        lim->reaction = fmin(lim->reaction, gel_reaction_time(s->ch, &s->cfg.model,
                                                              gel2d_output_state(s) + jg(s, i, 0)));
}
