/* The geometry module's settings: the finite-volume grid and the film's Fourier points. Rows
 * of the parameter table (gel_config.h). */
#ifndef SETTINGS_GEOMETRY_H
#define SETTINGS_GEOMETRY_H

#include "gel_config.h"

#define GEL_SETTINGS_GEOMETRY                                                                 \
    GEL_PARAM("grid.gel_cells", "-", "finite volumes in the gel", INT, grid.gel_cells, 4, 100000, 0, RESTART, 0, NULL) \
    GEL_PARAM("grid.gel_ratio", "-", "bottom over top gel cell size (1 = uniform)", DOUBLE, grid.gel_ratio, 0.01, 100, 0, RESTART, 0, NULL) \
    GEL_PARAM("grid.sup_cells", "-", "finite volumes in the supernatant", INT, grid.sup_cells, 4, 100000, 0, RESTART, 0, NULL) \
    GEL_PARAM("grid.sup_first", "H", "height of the supernatant cell at the gel", DOUBLE, grid.sup_first, 0, 1e6, 1, RESTART, 0, NULL) \
    GEL_PARAM("grid.nx", "-", "2D: points in x, a multiple of 4 (nx/2 Fourier modes)", INT, grid.nx, 8, 65536, 0, RESTART, 0, NULL)

#endif
