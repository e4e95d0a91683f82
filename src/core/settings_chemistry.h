/* The chemistry module's settings: the initial acid front and the acid-replacement event.
 * Rows of the parameter table (gel_config.h). */
#ifndef SETTINGS_CHEMISTRY_H
#define SETTINGS_CHEMISTRY_H

#include "gel_config.h"

#define GEL_SETTINGS_CHEMISTRY                                                                \
    GEL_PARAM("acid.phi_i", "volume fraction", "acid far from the gel at t = 0 (1 M = 0.006)", DOUBLE, front.phi_i, 0, 1, 0, RESTART, 1, NULL) \
    GEL_PARAM("acid.Gamma", "1/zeta", "steepness of the initial tanh front", DOUBLE, front.Gamma, 0, 1e7, 1, RESTART, 0, NULL) \
    GEL_PARAM("acid.z0", "zeta", "initial front position, zeta = 1 + (z-1)/alpha", DOUBLE, front.z0, 1, 2, 0, RESTART, 0, NULL) \
    GEL_PARAM("acid.dip_depth", "zeta", "2D: how much nearer the gel the front is over the centre", DOUBLE, front.dip_depth, 0, 1, 0, RESTART, 0, NULL) \
    GEL_PARAM("acid.dip_width", "Lambda", "2D: standard deviation of the front's Gaussian dip", DOUBLE, front.dip_width, 0, 1, 1, RESTART, 0, NULL) \
    GEL_PARAM("acid.zeta_length", "H", "length one unit of zeta spans in the initial acid profile (0: model.alpha)", DOUBLE, front.zeta_length, 0, 1e7, 0, RESTART, 0, NULL) \
    GEL_PARAM("event.time", "tau", "supernatant acid replaced at this time", DOUBLE, event.time, 0, 1e6, 0, RESTART, 0, NULL) \
    GEL_PARAM("event.phi_i", "volume fraction", "acid of the replacement front", DOUBLE, event.phi_i, 0, 1, 0, LIVE, 0, NULL)

#endif
