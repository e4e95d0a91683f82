/* Everything that defines a run: the model's parameters (model.md, Table S1), the initial
 * acid profile, the optional acid-replacement event, the grid, the integrator's tolerances
 * and the driver's run settings. Plain data with defaults; no globals.
 *
 * Every settable field is described once, as a row of its module's table (key, unit, range,
 * whether a change can apply mid-run, the names of enumerated values): physics, chemistry,
 * geometry, solver and run here in core (settings_*.h), render in the render layer
 * (src/io/settings_render.h). One registry (src/io/settings.h) joins them for the preset
 * reader, the preset writer, --set, --help-keys and the control panel; the model itself sees
 * only the core modules' rows (gel_core_param_table). */
#ifndef GEL_CONFIG_H
#define GEL_CONFIG_H

#include <stddef.h>

#include "gel_error.h"

typedef struct {
    double gamma;     /* bound-copper stress modulus */
    double chi;       /* bound-acid (COOH) stress modulus */
    double nu;        /* diffusio-phoretic mobility nu_DP = K eta_DP */
    double K;         /* k_B T / (v_c pbar) */
    double phi_p;     /* polymer volume fraction */
    double phi_star;  /* COO- site volume fraction; initial b = phi_star/2 */
    double r;         /* reaction rate constant */
    double xi_c, xi_a;         /* gel diffusivities of copper and acid (units of D) */
    double xi_c_sup, xi_a_sup; /* supernatant diffusivities */
    double alpha;     /* supernatant height / H */
    double Lambda;    /* periodic length / H (2D only) */
    double poisson;   /* Poisson ratio of the gel (2D only) */
    /* Model options (2D only; docs/model_effects.md): terms a scene may drop, or
       GEL_MODEL_AUTO: chosen at the start of a run by what it shows (model_choice.h) */
    int advection;          /* 1: copper and acid are advected by the flow; 0: not */
    int lateral_mechanics;  /* 1: full Biot mechanics per mode; 0: the reduced film (uniaxial
                               columns coupled by lateral transport and the flow) */
    int interface_pressure; /* pore pressure at the gel surface: 0 p'(1) = -nu c(1) (the paper's
                               jump P - p, P dropped); 1 p'(1) = 0 (docs/fig3_timing.md) */
    int mechanics;          /* GEL_MECH_LINEAR: small strain on the undeformed column (model.md);
                               GEL_MECH_FINITE: finite strain (docs/finite_strain.md), 1D only */
} gel_model;

enum { GEL_MECH_LINEAR = 0, GEL_MECH_FINITE = 1 };

#define GEL_MODEL_AUTO (-1)

typedef struct {
    double phi_i;  /* acid volume fraction far from the gel */
    double Gamma;  /* steepness of the tanh front, in zeta = 1 + (z-1)/alpha */
    double z0;     /* front position in zeta (2D: far from the dip) */
    double dip_depth;  /* 2D: the front is nearer the gel by this (in zeta) over x = Lambda/2 */
    double dip_width;  /* 2D: standard deviation of the Gaussian dip, as a fraction of Lambda */
    double zeta_length; /* H per unit of zeta in the initial profile, zeta = 1 + (z-1)/zeta_length;
                           0: alpha, the paper's supernatant scale (docs/fig3_timing.md) */
} gel_acid_front;

typedef struct {
    double time;   /* NaN: no event. At this time the supernatant acid is replaced */
    double phi_i;  /* by the front profile with this phi_i (same Gamma, z0) */
} gel_event;

typedef struct {
    int gel_cells;     /* finite volumes in the gel, 0 < z < 1 */
    double gel_ratio;  /* size of the bottom gel cell over the top one (1 = uniform) */
    int sup_cells;     /* finite volumes in the supernatant, 1 < z < 1 + alpha */
    double sup_first;  /* height of the supernatant cell touching the gel; the rest grow
                          geometrically to the lid */
    int nx;            /* 2D: points in x (a multiple of 4); nx/2 Fourier modes are kept */
} gel_grid_opts;

typedef struct {
    double rtol, atol;  /* local error tolerances of the adaptive integrator */
    double dt_init;     /* first step (0: chosen by the integrator) */
    double dt_max;      /* largest step (0: unlimited) */
    double dt_min;      /* floor below which the step counts as collapsed */
    double fixed_dt;    /* > 0: constant steps with no error control (for order and
                           stability studies); 0: adaptive */
    int method;         /* time integrator, an ode_method code (ode.h): 0 the adaptive
                           ESDIRK3(2); the others need fixed_dt > 0 */
    int flow_every_step; /* 2D: 1 computes the flow after every step even if advection is
                            off; 0 only when advection uses it (fields take it from the
                            dense output) */
    int mirror;          /* 2D: 1 keeps only the real part of each mode: the film's fields are
                            mirror-symmetric about its centre (the acid front's dip is centred),
                            so their imaginary parts vanish; 0 keeps both */
} gel_solver_opts;

typedef struct {
    double t_end;      /* end of the run, in tau */
    double output_dt;  /* interval between output rows, in tau */
} gel_run_opts;

/* Field codes for render.gel_field and render.sup_field. */
typedef enum {
    GEL_RFIELD_B, GEL_RFIELD_C, GEL_RFIELD_A, GEL_RFIELD_SPEED, GEL_RFIELD_PRESSURE,
    GEL_RFIELD_COUNT
} gel_render_field;

/* render.backend: the OpenGL behind the frames (src/render/fb.h). */
typedef enum { GEL_RBACKEND_AUTO, GEL_RBACKEND_OSMESA, GEL_RBACKEND_EGL } gel_render_backend;

/* Off-screen frames (driver settings, like run): see src/render/. */
typedef struct {
    int width, height;     /* frame size in pixels */
    double frame_every;    /* interval between frames, in tau */
    double exaggerate;     /* factor on the displacement u when drawing the mesh */
    int gel_field;         /* gel_render_field colouring the gel */
    int sup_field;         /* gel_render_field colouring the supernatant */
    double speed_min, speed_max;  /* range of the logarithmic speed scale, in U0 */
    double streamline_spacing;    /* between streamlines, as a fraction of the frame height */
    int supersample;       /* samples per pixel along each axis (anti-aliasing) */
    int backend;           /* gel_render_backend */
} gel_render_opts;

typedef struct {
    int dimension;     /* 1: the uniaxial column; 2: the periodic film */
    gel_model model;
    gel_acid_front front;
    gel_event event;
    gel_grid_opts grid;
    gel_solver_opts solver;
    gel_run_opts run;
    gel_render_opts render;
} gel_config;

/* The paper's strong-acid 1D scene at the default resolution. */
void gel_config_defaults(gel_config *cfg);

typedef enum { GEL_PARAM_DOUBLE, GEL_PARAM_INT } gel_param_type;

/* How a change mid-run takes effect (for the control panel). */
typedef enum {
    GEL_APPLY_LIVE,     /* from now on: the solver rebuilds what depends on it and continues */
    GEL_APPLY_RESTART   /* changes the initial state or the grid: needs a restart from t = 0 */
} gel_param_apply;

/* A named value of an enumerated key ("auto", "full"). */
typedef struct {
    const char *name;
    int value;
} gel_param_name;

typedef struct {
    const char *key;     /* "section.name", as in presets */
    const char *unit;    /* unit, for comments and the panel */
    const char *help;    /* one line: what it is */
    gel_param_type type;
    size_t offset;       /* into gel_config */
    double min, max;     /* allowed closed range ... */
    int min_exclusive;   /* ... unless the lower bound itself is excluded */
    gel_param_apply apply;
    int physical;        /* 1 for model parameters shown in the panel's parameter list */
    const gel_param_name *names; /* NULL, or its values' names ({NULL} ends the list): the
                                    preset writer writes them, readers take them or numbers */
} gel_param_desc;

/* A row of a module's table: GEL_PARAM(key, unit, help, DOUBLE or INT, gel_config field,
 * min, max, min_exclusive, LIVE or RESTART, physical, names). */
#define GEL_PARAM(key, unit, help, type, field, min, max, min_excl, apply, physical, names)    \
    { key, unit, help, GEL_PARAM_##type, offsetof(gel_config, field), min, max, min_excl,      \
      GEL_APPLY_##apply, physical, names },

/* The core modules' rows (physics, chemistry, geometry, solver, run: all but render), in the
 * registry's order, and the one with this key (NULL: none). */
const gel_param_desc *gel_core_param_table(size_t *count);
const gel_param_desc *gel_core_param_find(const char *key);
/* The key an old name stands for (scene.dimension: scene.geometry), else key itself. */
const char *gel_param_key_alias(const char *key);

double gel_param_get(const gel_config *cfg, const gel_param_desc *d);
/* The name of value v of an enumerated key, or NULL (no names, or none for v). */
const char *gel_param_value_name(const gel_param_desc *d, double v);
/* The value named `name` (exact match) into *v: 0, or -1 if d has no such name. */
int gel_param_name_value(const gel_param_desc *d, const char *name, double *v);
/* The names of d's values as "auto, reduced, full" into buf ("" if none). */
void gel_param_names_list(const gel_param_desc *d, char *buf, size_t size);
/* Range-checks v (and integrality for INT) before storing it; on error cfg is unchanged and
 * err->msg says what is wrong without naming a file. */
gel_status gel_param_set(gel_config *cfg, const gel_param_desc *d, double v, gel_error *err);

/* 1 if a and b agree on every GEL_APPLY_RESTART parameter of the core modules (render
 * settings never need a restart); else 0 and *key names one. */
int gel_config_restart_equal(const gel_config *a, const gel_config *b, const char **key);

/* The core modules' checks that span several keys (the event inside the run, the grid
 * fitting the supernatant, a fixed step for the fixed-step methods); the render layer checks
 * its own (src/io/settings.h: gel_settings_check runs both). On error, *bad_key (if
 * non-NULL) names the key to blame. */
gel_status gel_config_check(const gel_config *cfg, const char **bad_key, gel_error *err);

#endif
