/* The per-mode Biot operators of the 2D film against manufactured solutions (model.md
 * "Equations"): for a mode k the momentum balance with a prescribed pore pressure, and the
 * Darcy operator lap_k p' = p'' - k^2 p', are solved on gel grids of 18..72 cells and compared
 * with exact fields chosen to meet the boundary conditions (u = 0 and dp/dz = 0 at the
 * substrate; sigma . n = 0 and p' = 0 on top, as for c = 0). Both must converge at second order. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gel2d.h"
#include "support.h"

static const double PI = 3.14159265358979323846;

typedef struct {
    double k, m, l, a1, a2;
} manufactured;

/* U (u_x = i U), u_z = z^2, p' = cos(pi z / 2); a1, a2 make the top traction-free. */
static manufactured make(double k, double poisson)
{
    double ratio = poisson / (1 - 2 * poisson), m = 0.5 / (1 + ratio), l = 1 - 2 * m;
    manufactured f = { .k = k, .m = m, .l = l };
    f.a2 = -k - 2 / (l * k);
    f.a1 = 2 / (l * k) - f.a2;
    return f;
}

static double U(const manufactured *f, double z) { return f->a1 * z + f->a2 * z * z; }
static double P(double z) { return cos(PI * z / 2); }

/* The momentum residuals d/dz sigma_xz/i + k sigma_xx and d/dz sigma_zz - k sigma_xz/i. */
static void forcing(const manufactured *f, double z, double *fx, double *fz)
{
    double k = f->k, m = f->m, l = f->l;
    double Uz = f->a1 + 2 * f->a2 * z, e = -k * U(f, z) + 2 * z, de = -k * Uz + 2;
    double sxz = m * (Uz + k * z * z), dsxz = m * (2 * f->a2 + 2 * k * z);
    double sxx = -2 * m * k * U(f, z) + l * e - P(z);
    double dszz = 4 * m + l * de + (PI / 2) * sin(PI * z / 2);
    *fx = dsxz + k * sxx;
    *fz = dszz - k * sxz;
}

/* Simpson's rule of the forcing over [a, b]. */
static void integral(const manufactured *f, double a, double b, double *ix, double *iz)
{
    enum { N = 16 };
    *ix = *iz = 0;
    for (int q = 0; q <= N; q++) {
        double w = (q == 0 || q == N) ? 1 : (q % 2 ? 4 : 2), fx, fz;
        forcing(f, a + (b - a) * q / N, &fx, &fz);
        *ix += w * fx * (b - a) / (3 * N);
        *iz += w * fz * (b - a) / (3 * N);
    }
}


static gel2d *film(int cells)
{
    gel_config c;
    gel_config_defaults(&c);
    c.dimension = 2;
    c.grid.nx = 8;
    c.grid.gel_cells = cells;
    c.grid.sup_cells = 4;
    c.model.Lambda = 2 * PI; /* k_m = m */
    c.front.phi_i = 0;
    gel2d *s;
    gel_error err;
    if (gel2d_create(&c, &s, &err) != GEL_OK) {
        fprintf(stderr, "%s\n", err.msg);
        exit(1);
    }
    return s;
}

/* Momentum: unknowns U, u_z at the nodes; the pressure goes to the right-hand side. */
static double momentum_error(int cells, int mode)
{
    gel2d *s = film(cells);
    const gel_grid1d *g = gel2d_grid(s);
    int nb = gel2d_block_size(s), n = 2 * cells;
    manufactured f = make(gel2d_wavenumber(s, mode), gel2d_config(s)->model.poisson);
    double *x = calloc((size_t)nb, sizeof *x), *Lx = malloc(sizeof *Lx * (size_t)nb);
    double *A = malloc(sizeof *A * (size_t)n * n), *b = malloc(sizeof *b * (size_t)n);
    int *idx = malloc(sizeof *idx * (size_t)n);
    for (int j = 0; j < cells; j++) {
        idx[2 * j] = gel2d_block_index(s, GEL2D_UX, j);
        idx[2 * j + 1] = gel2d_block_index(s, GEL2D_UZ, j);
    }
    for (int c = 0; c < n; c++) { /* columns of the momentum block */
        memset(x, 0, sizeof *x * (size_t)nb);
        x[idx[c]] = 1;
        gel2d_apply_linear(s, mode, x, Lx);
        for (int r = 0; r < n; r++)
            A[r * n + c] = Lx[idx[r]];
    }
    memset(x, 0, sizeof *x * (size_t)nb);
    for (int i = 0; i < cells; i++)
        x[gel2d_block_index(s, GEL2D_P, i)] = P(g->center[i]);
    gel2d_apply_linear(s, mode, x, Lx);
    for (int j = 0; j < cells; j++) { /* dual cell of node j + 1: centre to centre */
        double lo = g->center[j], hi = j + 1 < cells ? g->center[j + 1] : 1.0, ix, iz;
        integral(&f, lo, hi, &ix, &iz);
        b[2 * j] = ix - Lx[idx[2 * j]];
        b[2 * j + 1] = iz - Lx[idx[2 * j + 1]];
    }
    dense_solve(A, b, n);
    double e = 0;
    for (int j = 0; j < cells; j++) {
        double z = g->face[j + 1];
        e = fmax(e, fmax(fabs(b[2 * j] - U(&f, z)), fabs(b[2 * j + 1] - z * z)));
    }
    free(x), free(Lx), free(A), free(b), free(idx);
    gel2d_free(&s);
    return e;
}

/* Darcy: lap_k p' = g with p'(1) = 0 (no copper) and an impermeable bottom. */
static double darcy_error(int cells, int mode)
{
    gel2d *s = film(cells);
    const gel_grid1d *g = gel2d_grid(s);
    int nb = gel2d_block_size(s);
    double k = gel2d_wavenumber(s, mode), q = PI / 2;
    double *x = calloc((size_t)nb, sizeof *x), *Lx = malloc(sizeof *Lx * (size_t)nb);
    double *A = malloc(sizeof *A * (size_t)cells * cells), *b = malloc(sizeof *b * (size_t)cells);
    for (int c = 0; c < cells; c++) {
        memset(x, 0, sizeof *x * (size_t)nb);
        x[gel2d_block_index(s, GEL2D_P, c)] = 1;
        gel2d_apply_linear(s, mode, x, Lx);
        for (int r = 0; r < cells; r++)
            A[r * cells + c] = Lx[gel2d_block_index(s, GEL2D_P, r)];
    }
    for (int i = 0; i < cells; i++) { /* cell average of -(q^2 + k^2) cos(q z) */
        double zl = g->face[i], zr = g->face[i + 1];
        b[i] = -(q * q + k * k) * (sin(q * zr) - sin(q * zl)) / (q * (zr - zl));
    }
    dense_solve(A, b, cells);
    double e = 0;
    for (int i = 0; i < cells; i++)
        e = fmax(e, fabs(b[i] - P(g->center[i])));
    free(x), free(Lx), free(A), free(b);
    gel2d_free(&s);
    return e;
}

static void convergence(const char *what, double (*err)(int, int), int mode)
{
    double e[3];
    for (int l = 0; l < 3; l++)
        e[l] = err(18 << l, mode);
    printf("  %s, k = %d: errors %.3e %.3e %.3e (18, 36, 72 cells)\n", what, mode, e[0], e[1], e[2]);
    check(log2(e[1] / e[2]) >= 1.8, what, log2(e[1] / e[2]), "order >= 1.8");
    check(e[2] < 1e-3, "error on 72 cells", e[2], "< 1e-3");
}

int main(void)
{
    convergence("momentum with prescribed p'", momentum_error, 1);
    convergence("momentum with prescribed p'", momentum_error, 3);
    convergence("Darcy operator", darcy_error, 1);
    convergence("Darcy operator", darcy_error, 3);
    return checks_result();
}
