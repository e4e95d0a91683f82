/* Grid self-convergence of the strong-acid h(t): every resolution (gel cells, supernatant
 * cells and the first supernatant cell) is refined by 2 three times with tight tolerances,
 * so differences between successive levels must shrink at the scheme's second order. */
#include <math.h>
#include <stdio.h>

#include "support.h"

enum { LEVELS = 4 };

int main(void)
{
    series s[LEVELS];
    for (int l = 0; l < LEVELS; l++) {
        gel_config c;
        gel_config_defaults(&c);
        c.grid.gel_cells = 18 << l;
        c.grid.sup_cells = 45 << l;
        c.grid.sup_first = 0.4 / (1 << l);
        c.solver.rtol = 1e-8;
        c.solver.atol = 1e-12;
        run_series(&c, 4.0, 0.01, &s[l]);
    }
    double d[LEVELS - 1];
    for (int l = 0; l + 1 < LEVELS; l++) {
        d[l] = series_max_dh(&s[l], &s[l + 1]);
        printf("  cells %3d+%-3d -> x2: max |dh| = %.3e", 18 << l, 45 << l, d[l]);
        if (l > 0)
            printf("  order %.2f", log2(d[l - 1] / d[l]));
        printf("\n");
    }
    double p1 = log2(d[0] / d[1]), p2 = log2(d[1] / d[2]);
    check(p1 >= 1.7, "observed order, coarse pair", p1, ">= 1.7");
    check(p2 >= 1.8, "observed order, fine pair", p2, ">= 1.8");
    check(d[2] < 1e-5, "max |dh| between the two finest", d[2], "< 1e-5");
    for (int l = 0; l < LEVELS; l++)
        series_free(&s[l]);
    return checks_result();
}
