/* Per-mode Stokes flow (stokes.h) against an independent numerical solution: the fourth-order
 * problem (d^2/ds^2 - k^2)^2 psi = 0 with psi, psi' given at s = 0 and zero at s = alpha,
 * solved by finite differences on uniform grids; the closed form must be approached at
 * second order, for a long mode (k alpha ~ 2, the lid matters) and a short one. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "stokes.h"
#include "support.h"

/* psi on s_i = i h, i = 0..N, with ghost points for the slope conditions; returns the max
 * difference of V_z = k psi against the closed form. */
static double fd_error(double k, double alpha, double vt0, double vz0, int N)
{
    int n = N + 3; /* unknowns psi_{-1} .. psi_{N+1} */
    double h = alpha / N, *a = calloc((size_t)n * n, sizeof(double)), *b = calloc((size_t)n, sizeof(double));
    if (!a || !b)
        exit(1);
    /* boundary rows: psi_0, (psi_1 - psi_-1)/2h, psi_N, (psi_N+1 - psi_N-1)/2h */
    a[0 * n + 1] = 1, b[0] = vz0 / k;
    a[1 * n + 2] = 1 / (2 * h), a[1 * n + 0] = -1 / (2 * h), b[1] = vt0;
    a[2 * n + N + 1] = 1;
    a[3 * n + N + 2] = 1 / (2 * h), a[3 * n + N] = -1 / (2 * h);
    double c4[5] = { 1, -4, 6, -4, 1 }, c2[5] = { 0, 1, -2, 1, 0 };
    for (int i = 1; i < N; i++) /* interior: D4 - 2 k^2 D2 + k^4 at node i (unknown i + 1) */
        for (int q = 0; q < 5; q++)
            a[(3 + i) * n + (i - 1 + q)] = c4[q] / pow(h, 4) - 2 * k * k * c2[q] / (h * h) + (q == 2 ? pow(k, 4) : 0);
    dense_solve(a, b, n);
    stokes_mode sm;
    stokes_mode_solve(&sm, k, alpha, vt0, vz0);
    double err = 0;
    for (int i = 0; i <= N; i++) {
        double vt, vz;
        stokes_mode_eval(&sm, i * h, &vt, &vz);
        err = fmax(err, fabs(k * b[i + 1] - vz));
    }
    free(a);
    free(b);
    return err;
}

static void check_mode(double k, double alpha, const char *what)
{
    double e1 = fd_error(k, alpha, 0.3, -0.2, 100), e2 = fd_error(k, alpha, 0.3, -0.2, 200);
    printf("  %s: k = %g, alpha = %g: FD errors %.3e (N=100), %.3e (N=200)\n", what, k, alpha, e1, e2);
    check(log2(e1 / e2) > 1.8, "FD converges to the closed form, order", log2(e1 / e2), "> 1.8");
    check(e2 < 2e-3 * 0.3, "FD difference on the finer grid", e2, "small");
}

static void check_boundaries(double k, double alpha)
{
    stokes_mode sm;
    double vt, vz, vt1, vz1;
    stokes_mode_solve(&sm, k, alpha, 0.3, -0.2);
    stokes_mode_eval(&sm, 0, &vt, &vz);
    stokes_mode_eval(&sm, alpha, &vt1, &vz1);
    double e = fmax(fmax(fabs(vt - 0.3), fabs(vz + 0.2)), fmax(fabs(vt1), fabs(vz1)));
    check(e < 1e-12, "interface velocity and no slip at the lid, worst", e, "< 1e-12");
}

int main(void)
{
    double L = 2500, alpha = 770, pi = 3.14159265358979323846;
    check_mode(2 * pi / L, 10.0, "long mode in a shallow layer");
    check_mode(2 * pi * 10 / L, 60.0, "short mode");
    check_boundaries(2 * pi / L, alpha);
    check_boundaries(2 * pi * 63 / L, alpha); /* k alpha = 122: no overflow */
    return checks_result();
}
