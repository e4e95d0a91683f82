#include "react_point.h"

#include <math.h>
#include <string.h>

#include "ode.h"

enum { N_MAX = GEL_SPECIES_MAX, NEWTON_MAXIT = 8 };

typedef struct {
    const gel_chemistry *ch;
    const gel_model *m;
    const react_point_opts *o;
    int n;
    double k[ESDIRK_STAGES][N_MAX];
} point;

/* Solves A x = b in place (A n x n row-major, destroyed) by LU with partial pivoting;
 * 0 if A is singular. */
static int dense_solve(int n, double *A, double *b)
{
    for (int c = 0; c < n; c++) {
        int p = c;
        for (int r = c + 1; r < n; r++)
            if (fabs(A[r * n + c]) > fabs(A[p * n + c]))
                p = r;
        if (A[p * n + c] == 0)
            return 0;
        for (int j = 0; j < n && p != c; j++) {
            double t = A[c * n + j];
            A[c * n + j] = A[p * n + j], A[p * n + j] = t;
        }
        double t = b[c];
        b[c] = b[p], b[p] = t;
        for (int r = c + 1; r < n; r++) {
            double f = A[r * n + c] / A[c * n + c];
            for (int j = c; j < n; j++)
                A[r * n + j] -= f * A[c * n + j];
            b[r] -= f * b[c];
        }
    }
    for (int r = n - 1; r >= 0; r--) {
        for (int j = r + 1; j < n; j++)
            b[r] -= A[r * n + j] * b[j];
        b[r] /= A[r * n + r];
    }
    return 1;
}

/* max_i |e_i| / (atol + rtol |v_i|) */
static double err_norm(const point *p, const double *e, const double *v)
{
    double worst = 0;
    for (int i = 0; i < p->n; i++)
        worst = fmax(worst, fabs(e[i]) / (p->o->atol + p->o->rtol * fabs(v[i])));
    return worst;
}

/* Full Newton for Y - z - gdt R(Y) = 0 from the Y given. 1 on convergence. */
static int newton(const point *p, const double *z, double gdt, double *Y)
{
    int n = p->n;
    double R[N_MAX], J[N_MAX * N_MAX];
    for (int it = 0; it < NEWTON_MAXIT; it++) {
        p->ch->react(p->ch, p->m, Y, R, J);
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < n; j++)
                J[i * n + j] = (i == j) - gdt * J[i * n + j];
            R[i] = -(Y[i] - z[i] - gdt * R[i]);
        }
        if (!dense_solve(n, J, R))
            return 0;
        for (int i = 0; i < n; i++)
            Y[i] += R[i];
        double dn = err_norm(p, R, Y);
        if (!isfinite(dn))
            return 0;
        if (dn < 1e-3)
            return 1;
    }
    return 0;
}

/* One ESDIRK step of size h from v into Y; returns the error norm, or INFINITY when a stage
 * did not converge. */
static double try_step(point *p, const double *v, double h, double *Y)
{
    const esdirk_table *t = esdirk_table_get();
    int n = p->n;
    double gdt = t->gamma * h, z[N_MAX], e[N_MAX];
    p->ch->react(p->ch, p->m, v, p->k[0], NULL);
    for (int s = 1; s < ESDIRK_STAGES; s++) {
        for (int i = 0; i < n; i++) {
            double acc = 0;
            for (int j = 0; j < s; j++)
                acc += t->A[s][j] * p->k[j][i];
            z[i] = v[i] + h * acc;
            Y[i] = z[i] + gdt * p->k[s - 1][i];
        }
        if (!newton(p, z, gdt, Y))
            return INFINITY;
        for (int i = 0; i < n; i++)
            p->k[s][i] = (Y[i] - z[i]) / gdt;
    }
    for (int i = 0; i < n; i++) {
        e[i] = 0;
        for (int j = 0; j < ESDIRK_STAGES; j++)
            e[i] += h * (t->b[j] - t->bhat[j]) * p->k[j][i];
    }
    return err_norm(p, e, v);
}

gel_status react_point_advance(const gel_chemistry *ch, const gel_model *m, double *v, double dt,
                               const react_point_opts *o, gel_error *err)
{
    point p = { .ch = ch, .m = m, .o = o, .n = ch->n };
    double w[N_MAX], Y[N_MAX], t = 0, h = dt;
    memcpy(w, v, sizeof(double) * (size_t)p.n);
    for (int steps = 0; t < dt; steps++) {
        if (steps >= o->max_substeps || h <= 1e-14 * dt)
            return gel_fail(err, GEL_ESTEP, NAN,
                            "react_point: no convergence over dt = %.3g (%d sub-steps, at %.3g)",
                            dt, steps, t);
        h = fmin(h, dt - t);
        double e = try_step(&p, w, h, Y);
        double grow = isfinite(e) ? 0.9 * pow(fmax(e, 1e-10), -1.0 / 3.0) : 0.25;
        if (e <= 1.0) {
            memcpy(w, Y, sizeof(double) * (size_t)p.n);
            t = dt - t <= h ? dt : t + h;
        }
        h *= fmin(5.0, fmax(0.2, grow));
    }
    memcpy(v, w, sizeof(double) * (size_t)p.n);
    return GEL_OK;
}
