/* GMRES on a small nonsymmetric system with a known solution: the converged exit (which
 * trusts the residual estimate, with no residual product) must meet the tolerance in the
 * true residual, with and without restarts, and an iteration budget too small must fail
 * with GEL_ESOLVE. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "gmres.h"
#include "support.h"

enum { N = 200 };

/* A: a convection-diffusion stencil (nonsymmetric, well conditioned after Jacobi); P: its
 * diagonal. */
typedef struct {
    double diag[N], lower[N], upper[N];
    int applies, preconditions;
} problem;

static void apply(void *ctx, const double *x, double *Ax)
{
    problem *p = ctx;
    p->applies++;
    for (int i = 0; i < N; i++)
        Ax[i] = p->diag[i] * x[i] + (i > 0 ? p->lower[i] * x[i - 1] : 0) +
                (i + 1 < N ? p->upper[i] * x[i + 1] : 0);
}

static gel_status precondition_apply(void *ctx, const double *v, double *z, double *Az,
                                     gel_error *err)
{
    (void)err;
    problem *p = ctx;
    p->preconditions++;
    for (int i = 0; i < N; i++)
        z[i] = v[i] / p->diag[i];
    apply(ctx, z, Az);
    return GEL_OK;
}

static int thread_count = 1;
static int threads(void *ctx) { (void)ctx; return thread_count; }

static problem make_problem(void)
{
    problem p = { .applies = 0 };
    for (int i = 0; i < N; i++) {
        p.diag[i] = 2.0 + 0.01 * i;
        p.lower[i] = -1.3;
        p.upper[i] = -0.6;
    }
    return p;
}

/* |b - A x| / |b| for the x the solver returned. */
static double true_residual(problem *p, const double *b, const double *x)
{
    double Ax[N], r = 0, nb = 0;
    apply(p, x, Ax);
    for (int i = 0; i < N; i++) {
        r += (b[i] - Ax[i]) * (b[i] - Ax[i]);
        nb += b[i] * b[i];
    }
    return sqrt(r / nb);
}

/* Solves the test system into x and checks the status (and, when it converged, x). */
static void solve_case(const char *name, int restart, int max_iters, gel_status want, double *x)
{
    problem p = make_problem();
    double x_exact[N], b[N];
    for (int i = 0; i < N; i++)
        x_exact[i] = sin(0.1 * i) + 0.5;
    apply(&p, x_exact, b);
    memcpy(x, b, sizeof b);
    gmres_work w;
    gel_error err = { 0 };
    if (gmres_alloc(&w, N, restart, &err) != GEL_OK) {
        check(0, err.msg, 0, "allocated");
        return;
    }
    gmres_operator op = { .ctx = &p, .apply = apply, .precondition_apply = precondition_apply,
                          .threads = threads };
    int iters = 0;
    const double rtol = 1e-8;
    gel_status st = gmres_solve(&w, &op, x, rtol, max_iters, &iters, &err);
    char what[1200];
    snprintf(what, sizeof what, "%s: status (%s)", name, st == GEL_OK ? "ok" : err.msg);
    check(st == want, what, st, want == GEL_OK ? "GEL_OK" : "GEL_ESOLVE");
    if (want == GEL_OK) {
        double res = true_residual(&p, b, x);
        snprintf(what, sizeof what, "%s: true residual after %d iterations", name, iters);
        check(res <= 1.5 * rtol, what, res, "1.5 rtol");
        double e = 0;
        for (int i = 0; i < N; i++)
            e = fmax(e, fabs(x[i] - x_exact[i]));
        snprintf(what, sizeof what, "%s: max |x - x_exact|", name);
        check(e <= 1e-6, what, e, "1e-6");
    }
    gmres_free(&w);
}

int main(void)
{
    double x1[N], x2[N];
    solve_case("one cycle", 60, 200, GEL_OK, x1);
    solve_case("restarted every 5", 5, 400, GEL_OK, x1);
    thread_count = 2; /* the sweeps' pieces are summed in a fixed order */
    solve_case("restarted every 5, two threads", 5, 400, GEL_OK, x2);
    check(memcmp(x1, x2, sizeof x1) == 0, "two threads give the same bits as one", 0, "equal");
    solve_case("budget of 3 iterations", 60, 3, GEL_ESOLVE, x1);
    gmres_work w;
    gel_error err = { 0 };
    check(gmres_alloc(&w, N, GMRES_MAX_RESTART + 1, &err) == GEL_EINVAL,
          "restart above GMRES_MAX_RESTART refused", 0, "GEL_EINVAL");
    return checks_result();
}
