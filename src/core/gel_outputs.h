/* The scalar outputs of a run at one output time, the same for the 1D column and the 2D film
 * (model.md "Outputs"); the table of their names, units and meanings is in output_table.h. */
#ifndef GEL_OUTPUTS_H
#define GEL_OUTPUTS_H

#include "gel_stats.h"

typedef struct {
    double t;
    double h;           /* gel height 1 + u(1) (2D: the centre band x/Lambda = 0.5 +- 1e-4) */
    double bound_cu;    /* integral of b over the gel */
    double bound_acid;  /* integral of beta over the gel */
    double cu_total;    /* integral of c + b over the column (conserved) */
    double acid_total;  /* integral of a + beta over the column (conserved between events) */
    double p_avg;       /* integral of the gel pore pressure p over the gel */
    double c_interface; /* free copper at z = 1 */
    double h_max;       /* the film's highest point: max over the nx points of 1 + u_z(x, 1)
                           (1D: h) */
    double x_h_max;     /* its x, the smallest of the points within 1e-9 of h_max (1D: 0) */
    double qz_interface; /* vertical lab-frame fluid flux at z = 1 (2D; the column: 0) */
} gel_outputs;

#endif
