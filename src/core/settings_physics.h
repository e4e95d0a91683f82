/* The physics module's settings: the scene's dimension and the model's parameters (model.md,
 * Table S1), with the film's model options. Rows of the parameter table (gel_config.h). */
#ifndef SETTINGS_PHYSICS_H
#define SETTINGS_PHYSICS_H

#include "gel_config.h"

/* The named values of scene.geometry (the old key scene.dimension is still read: its numbers
 * are the geometries' dimensions), model.advection and model.lateral_mechanics. */
extern const gel_param_name gel_geometry_names[];
extern const gel_param_name gel_advection_names[];
extern const gel_param_name gel_lateral_names[];
extern const gel_param_name gel_mechanics_names[];

#define GEL_SETTINGS_PHYSICS                                                                  \
    GEL_PARAM("scene.geometry", "-", "column (1): the uniaxial column, film (2): the periodic film", INT, dimension, 1, 2, 0, RESTART, 0, gel_geometry_names) \
    GEL_PARAM("model.gamma", "pbar", "bound-copper stress modulus", DOUBLE, model.gamma, 0, 1e3, 0, LIVE, 1, NULL) \
    GEL_PARAM("model.chi", "pbar", "bound-acid (COOH) stress modulus", DOUBLE, model.chi, 0, 1e3, 0, LIVE, 1, NULL) \
    GEL_PARAM("model.nu", "pbar", "diffusio-phoretic mobility K*eta_DP", DOUBLE, model.nu, 0, 1e6, 0, LIVE, 1, NULL) \
    GEL_PARAM("model.K", "pbar", "k_B T / (v_c pbar)", DOUBLE, model.K, 0, 1e9, 1, LIVE, 1, NULL) \
    GEL_PARAM("model.phi_p", "volume fraction", "polymer volume fraction", DOUBLE, model.phi_p, 0, 1, 0, LIVE, 1, NULL) \
    GEL_PARAM("model.phi_star", "volume fraction", "COO- sites; initial bound copper is half of it", DOUBLE, model.phi_star, 0, 1, 1, RESTART, 1, NULL) \
    GEL_PARAM("model.r", "1/(tau * volume fraction)", "reaction rate constant", DOUBLE, model.r, 0, 1e9, 0, LIVE, 1, NULL) \
    GEL_PARAM("model.xi_c", "D", "copper diffusivity in the gel", DOUBLE, model.xi_c, 0, 1e6, 1, LIVE, 1, NULL) \
    GEL_PARAM("model.xi_a", "D", "acid diffusivity in the gel", DOUBLE, model.xi_a, 0, 1e6, 1, LIVE, 1, NULL) \
    GEL_PARAM("model.xi_c_sup", "D", "copper diffusivity in the supernatant", DOUBLE, model.xi_c_sup, 0, 1e6, 1, LIVE, 1, NULL) \
    GEL_PARAM("model.xi_a_sup", "D", "acid diffusivity in the supernatant", DOUBLE, model.xi_a_sup, 0, 1e6, 1, LIVE, 1, NULL) \
    GEL_PARAM("model.alpha", "H", "supernatant height", DOUBLE, model.alpha, 0, 1e6, 1, RESTART, 1, NULL) \
    GEL_PARAM("model.Lambda", "H", "periodic length (2D only)", DOUBLE, model.Lambda, 0, 1e7, 1, RESTART, 1, NULL) \
    GEL_PARAM("model.poisson", "-", "Poisson ratio of the gel (2D only)", DOUBLE, model.poisson, 0, 0.499, 0, LIVE, 1, NULL) \
    GEL_PARAM("model.advection", "-", "2D: on (1): copper and acid advected by the flow, off (0) not, auto (-1): as the outputs need", INT, model.advection, -1, 1, 0, LIVE, 0, gel_advection_names) \
    GEL_PARAM("model.lateral_mechanics", "-", "2D: full (1) Biot mechanics, reduced (0) film of uniaxial columns, auto (-1): as the outputs need", INT, model.lateral_mechanics, -1, 1, 0, RESTART, 0, gel_lateral_names) \
    GEL_PARAM("model.interface_pressure", "-", "pore pressure at the gel surface: 0 p' = -nu c (the paper's jump), 1 p' = 0", INT, model.interface_pressure, 0, 1, 0, RESTART, 0, NULL) \
    GEL_PARAM("model.mechanics", "-", "1D: linear (0) small strain, finite (1) finite strain (neo-Hookean, current geometry)", INT, model.mechanics, 0, 1, 0, RESTART, 1, gel_mechanics_names)

#endif
