#include "output_table.h"

#define FROM_OUT(field) GEL_OUT_FROM_OUTPUTS, GEL_OUT_DOUBLE, offsetof(gel_outputs, field)

/* %.12g keeps h and the profiles' integrals well past their accuracy; the conserved totals
 * get %.12e so that drifts of 1e-10 relative stay visible in every row. The first six
 * columns' names and order are fixed by the project's contract. */
static const gel_output_desc table[] = {
    { "t", "tau", "time", "the output time", "%.12g", FROM_OUT(t) },
    { "h", "H", "gel height",
      "1 + u_z at z = 1 (2D: averaged over the centre band x/Lambda = 0.5 +- 1e-4)", "%.12g",
      FROM_OUT(h) },
    { "bound_cu", "volume fraction x H", "bound copper in the gel",
      "integral of b over 0 < z < 1 (2D: the centre band)", "%.12g", FROM_OUT(bound_cu) },
    { "cu_total", "volume fraction x H", "all copper (conserved)",
      "integral of c + b over gel and supernatant (2D: mean over x)", "%.12e",
      FROM_OUT(cu_total) },
    { "acid_total", "volume fraction x H", "all acid (conserved between events)",
      "integral of a + beta over gel and supernatant (2D: mean over x)", "%.12e",
      FROM_OUT(acid_total) },
    { "p_avg", "pbar", "mean pore pressure of the gel",
      "integral of p over 0 < z < 1, the gel's reference depth (2D: the centre band)",
      "%.12g", FROM_OUT(p_avg) },
    { "bound_acid", "volume fraction x H", "bound acid in the gel",
      "integral of beta over 0 < z < 1 (2D: the centre band)", "%.12g", FROM_OUT(bound_acid) },
    { "c_interface", "volume fraction", "free copper at the gel's surface",
      "c interpolated to z = 1 (2D: the centre band)", "%.12g", FROM_OUT(c_interface) },
    { "h_max", "H", "the film's highest point",
      "max over x of 1 + u_z at z = 1 on the nx points x_i = i Lambda / nx (1D: h)", "%.12g",
      FROM_OUT(h_max) },
    { "x_h_max", "H", "where the film is highest",
      "the smallest x_i with 1 + u_z within 1e-9 of h_max (1D: 0)", "%.12g",
      FROM_OUT(x_h_max) },
    { "qz_interface", "U0", "vertical fluid flux at the gel's surface (up > 0)",
      "q_z at z = 1 from the discrete mass balance, the lateral seepage of the gel below "
      "(2D: the centre band; the column has no flow: 0)", "%.12g", FROM_OUT(qz_interface) },
    { "steps", "count", "accepted time steps so far", "the integrator's counter", "%ld",
      GEL_OUT_FROM_STATS, GEL_OUT_LONG, offsetof(gel_stats, steps) },
    { "dt", "tau", "last accepted step size", "the integrator's last step", "%.6e",
      GEL_OUT_FROM_STATS, GEL_OUT_DOUBLE, offsetof(gel_stats, dt) },
};

/* Every field of gel_outputs is a double with a row above: a new field without its row (or
 * the other way round) fails here or in tests/test_outputs.c. */
_Static_assert(sizeof(gel_outputs) == 11 * sizeof(double),
               "gel_outputs changed: update the output table");
_Static_assert(sizeof table / sizeof table[0] == 11 + 2,
               "the table has a row per gel_outputs field plus steps and dt");

const gel_output_desc *gel_output_table(size_t *count)
{
    *count = sizeof table / sizeof table[0];
    return table;
}

const void *gel_output_value(const gel_output_desc *d, const gel_outputs *o,
                             const gel_stats *st)
{
    const char *base = d->source == GEL_OUT_FROM_STATS ? (const char *)st : (const char *)o;
    return base + d->offset;
}
