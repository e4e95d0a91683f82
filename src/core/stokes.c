#include "stokes.h"

#include <math.h>

/* Gaussian elimination with partial pivoting on a 4x4 system (in place). */
static void solve4(double a[4][4], double b[4])
{
    for (int c = 0; c < 4; c++) {
        int p = c;
        for (int r = c + 1; r < 4; r++)
            if (fabs(a[r][c]) > fabs(a[p][c]))
                p = r;
        for (int q = 0; q < 4; q++) {
            double t = a[c][q];
            a[c][q] = a[p][q];
            a[p][q] = t;
        }
        double t = b[c];
        b[c] = b[p];
        b[p] = t;
        for (int r = c + 1; r < 4; r++) {
            double f = a[r][c] / a[c][c];
            for (int q = c; q < 4; q++)
                a[r][q] -= f * a[c][q];
            b[r] -= f * b[c];
        }
    }
    for (int c = 3; c >= 0; c--) {
        for (int q = c + 1; q < 4; q++)
            b[c] -= a[c][q] * b[q];
        b[c] /= a[c][c];
    }
}

void stokes_mode_solve(stokes_mode *sm, double k, double alpha, double vt0, double vz0)
{
    double E = exp(-k * alpha);
    /* rows: psi(0) = vz0 / k, psi'(0) = vt0, psi(alpha) = 0, psi'(alpha) = 0 */
    double a[4][4] = {
        { 1, 0, E, -alpha * E },
        { -k, 1, k * E, (1 - k * alpha) * E },
        { E, alpha * E, 1, 0 },
        { -k * E, (1 - k * alpha) * E, k, 1 },
    };
    double b[4] = { vz0 / k, vt0, 0, 0 };
    solve4(a, b);
    *sm = (stokes_mode){ .k = k, .alpha = alpha, .A = b[0], .B = b[1], .C = b[2], .D = b[3] };
}

void stokes_mode_eval(const stokes_mode *sm, double s, double *vt, double *vz)
{
    double k = sm->k, em = exp(-k * s), ep = exp(k * (s - sm->alpha));
    double lo = sm->A + sm->B * s, hi = sm->C + sm->D * (s - sm->alpha);
    double psi = lo * em + hi * ep;
    double dpsi = (sm->B - k * lo) * em + (sm->D + k * hi) * ep;
    *vt = dpsi;
    *vz = k * psi;
}
