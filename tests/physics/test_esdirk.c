/* The Butcher table of ESDIRK3(2)4L[2]SA: order conditions of the method (3) and of its
 * embedding (2), and L-stability: |R(z)| <= 1 on the left half plane's boundary and on the
 * negative real axis, R(z) -> 0 as z -> -inf. This is why stiff diffusion (xi_a/dz^2 ~ 1e6)
 * and fast reactions (r phi* ~ 450) cannot make the implicit steps blow up. */
#include <complex.h>
#include <math.h>
#include <stdio.h>

#include "ode.h"
#include "support.h"

static void check_order_conditions(const esdirk_table *t)
{
    double sb = 0, sbc = 0, sbc2 = 0, sbac = 0, sh = 0, shc = 0, rows = 0;
    for (int i = 0; i < ESDIRK_STAGES; i++) {
        double ac = 0, arow = 0;
        for (int j = 0; j < ESDIRK_STAGES; j++) {
            ac += t->A[i][j] * t->c[j];
            arow += t->A[i][j];
        }
        rows = fmax(rows, fabs(arow - t->c[i]));
        sb += t->b[i], sbc += t->b[i] * t->c[i], sbc2 += t->b[i] * t->c[i] * t->c[i];
        sbac += t->b[i] * ac, sh += t->bhat[i], shc += t->bhat[i] * t->c[i];
    }
    double e3 = fmax(fmax(fabs(sb - 1), fabs(sbc - 0.5)), fmax(fabs(sbc2 - 1.0 / 3), fabs(sbac - 1.0 / 6)));
    check(rows < 1e-14, "row sums of A minus c", rows, "< 1e-14");
    check(e3 < 1e-12, "third-order conditions, worst residual", e3, "< 1e-12");
    check(fmax(fabs(sh - 1), fabs(shc - 0.5)) < 1e-12, "embedding second-order residual",
          fmax(fabs(sh - 1), fabs(shc - 0.5)), "< 1e-12");
    double sa = 0;
    for (int j = 0; j < ESDIRK_STAGES; j++)
        sa = fmax(sa, fabs(t->A[ESDIRK_STAGES - 1][j] - t->b[j]));
    check(sa < 1e-15, "stiffly accurate: last row of A minus b", sa, "0");
}

/* R(z) = 1 + z b^T (I - z A)^{-1} 1, by forward substitution (A is lower triangular). */
static double complex stability(const esdirk_table *t, double complex z)
{
    double complex k[ESDIRK_STAGES], r = 1;
    for (int i = 0; i < ESDIRK_STAGES; i++) {
        double complex acc = 1;
        for (int j = 0; j < i; j++)
            acc += z * t->A[i][j] * k[j];
        k[i] = acc / (1 - z * t->A[i][i]);
        r += z * t->b[i] * k[i];
    }
    return r;
}

int main(void)
{
    const esdirk_table *t = esdirk_table_get();
    check(t->stages == ESDIRK_STAGES && t->order == 3 && t->embedded_order == 2,
          "the table declares the orders checked here (3, embedded 2)", t->order, "3");
    check_order_conditions(t);
    double worst = 0;
    for (int i = -400; i <= 400; i++) {
        double y = pow(10.0, i / 50.0);
        worst = fmax(worst, cabs(stability(t, I * y)));
        worst = fmax(worst, cabs(stability(t, -y)));
    }
    check(worst <= 1 + 1e-12, "max |R| on the imaginary and negative real axes", worst, "<= 1");
    double inf = cabs(stability(t, -1e12));
    check(inf < 1e-9, "|R(-1e12)|", inf, "-> 0 (L-stable)");
    return checks_result();
}
