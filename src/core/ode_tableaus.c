/* Butcher tables as data, one constant each, like ARKODE's: a new ESDIRK method is a table
 * here and a row in ode_methods.h. */
#include "ode.h"

#define G_ 0.43586652150845899941601945 /* 1767732205903/4055673282236 */

/* ESDIRK3(2)4L[2]SA, the implicit part of Kennedy & Carpenter's ARK3(2)4L[2]SA (2003):
 * L-stable, stiffly accurate (the last row of A is b), first stage explicit. */
const esdirk_table ode_tableau_ark324l2sa = {
    .name = "ARK3(2)4L[2]SA-ESDIRK",
    .stages = 4, .order = 3, .embedded_order = 2,
    .gamma = G_,
    .A = {
        { 0, 0, 0, 0 },
        { G_, G_, 0, 0 },
        { 2746238789719.0 / 10658868560708.0, -640167445237.0 / 6845629431997.0, G_, 0 },
        { 1471266399579.0 / 7840856788654.0, -4482444167858.0 / 7529755066697.0,
          11266239266428.0 / 11593286722821.0, G_ },
    },
    .b = { 1471266399579.0 / 7840856788654.0, -4482444167858.0 / 7529755066697.0,
           11266239266428.0 / 11593286722821.0, G_ },
    .bhat = { 2756255671327.0 / 12835298489170.0, -10771552573575.0 / 22201958757719.0,
              9247589265047.0 / 10645013368117.0, 2193209047091.0 / 5459859503100.0 },
    .c = { 0, 1767732205903.0 / 2027836641118.0, 0.6, 1.0 },
};

const esdirk_table *esdirk_table_get(void) { return &ode_tableau_ark324l2sa; }
