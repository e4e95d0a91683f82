#include "gel_config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void gel_config_defaults(gel_config *cfg)
{
    memset(cfg, 0, sizeof *cfg);
    cfg->dimension = 1;
    cfg->model = (gel_model){
        .gamma = 5.2389, .chi = 2.6194, .nu = 225.0, .K = 1000.0, .phi_p = 0.04,
        .phi_star = 0.036, .r = 1.25e4, .xi_c = 15.0, .xi_a = 750.0,
        .xi_c_sup = 25.0, .xi_a_sup = 750.0, .alpha = 770.0, .Lambda = 2500.0,
        .poisson = 0.25, .advection = 1, .lateral_mechanics = 1,
    };
    cfg->front = (gel_acid_front){ .phi_i = 0.006, .Gamma = 125.0, .z0 = 1.04,
                                   .dip_depth = 0.0, .dip_width = 0.02 };
    cfg->event = (gel_event){ .time = NAN, .phi_i = 3e-4 };
    cfg->grid = (gel_grid_opts){
        .gel_cells = 36, .gel_ratio = 1.0, .sup_cells = 90, .sup_first = 0.2,
        .nx = 128,
    };
    cfg->solver = (gel_solver_opts){
        .rtol = 1e-4, .atol = 1e-8, .dt_init = 0.0, .dt_max = 0.0, .dt_min = 1e-12,
        .fixed_dt = 0.0, .method = 0, .flow_every_step = 0,
    };
    cfg->run = (gel_run_opts){ .t_end = 12.0, .output_dt = 0.01 };
    cfg->render = (gel_render_opts){
        .width = 1280, .height = 512, .frame_every = 0.05, .exaggerate = 1.0,
        .gel_field = GEL_RFIELD_B, .sup_field = GEL_RFIELD_SPEED,
        .speed_min = 1e-4, .speed_max = 0.1, .streamline_spacing = 0.05, .supersample = 2,
    };
}

#define OFF(f) offsetof(gel_config, f)
#define D GEL_PARAM_DOUBLE
#define I GEL_PARAM_INT
#define LIVE GEL_APPLY_LIVE
#define RESTART GEL_APPLY_RESTART

static const gel_param_name ADVECTION_NAMES[] = {
    { "auto", GEL_MODEL_AUTO }, { "off", 0 }, { "on", 1 }, { NULL, 0 }
};
static const gel_param_name LATERAL_NAMES[] = {
    { "auto", GEL_MODEL_AUTO }, { "reduced", 0 }, { "full", 1 }, { NULL, 0 }
};
static const gel_param_name BACKEND_NAMES[] = {
    { "auto", GEL_RBACKEND_AUTO }, { "osmesa", GEL_RBACKEND_OSMESA }, { "egl", GEL_RBACKEND_EGL }, { NULL, 0 }
};

static const gel_param_desc table[] = {
    { "scene.dimension", "-", "1: uniaxial column, 2: periodic film", I, OFF(dimension), 1, 2, 0, RESTART, 0, NULL },

    { "model.gamma", "pbar", "bound-copper stress modulus", D, OFF(model.gamma), 0, 1e3, 0, LIVE, 1, NULL },
    { "model.chi", "pbar", "bound-acid (COOH) stress modulus", D, OFF(model.chi), 0, 1e3, 0, LIVE, 1, NULL },
    { "model.nu", "pbar", "diffusio-phoretic mobility K*eta_DP", D, OFF(model.nu), 0, 1e6, 0, LIVE, 1, NULL },
    { "model.K", "pbar", "k_B T / (v_c pbar)", D, OFF(model.K), 0, 1e9, 1, LIVE, 1, NULL },
    { "model.phi_p", "volume fraction", "polymer volume fraction", D, OFF(model.phi_p), 0, 1, 0, LIVE, 1, NULL },
    { "model.phi_star", "volume fraction", "COO- sites; initial bound copper is half of it", D, OFF(model.phi_star), 0, 1, 1, RESTART, 1, NULL },
    { "model.r", "1/(tau * volume fraction)", "reaction rate constant", D, OFF(model.r), 0, 1e9, 0, LIVE, 1, NULL },
    { "model.xi_c", "D", "copper diffusivity in the gel", D, OFF(model.xi_c), 0, 1e6, 1, LIVE, 1, NULL },
    { "model.xi_a", "D", "acid diffusivity in the gel", D, OFF(model.xi_a), 0, 1e6, 1, LIVE, 1, NULL },
    { "model.xi_c_sup", "D", "copper diffusivity in the supernatant", D, OFF(model.xi_c_sup), 0, 1e6, 1, LIVE, 1, NULL },
    { "model.xi_a_sup", "D", "acid diffusivity in the supernatant", D, OFF(model.xi_a_sup), 0, 1e6, 1, LIVE, 1, NULL },
    { "model.alpha", "H", "supernatant height", D, OFF(model.alpha), 0, 1e6, 1, RESTART, 1, NULL },
    { "model.Lambda", "H", "periodic length (2D only)", D, OFF(model.Lambda), 0, 1e7, 1, RESTART, 1, NULL },
    { "model.poisson", "-", "Poisson ratio of the gel (2D only)", D, OFF(model.poisson), 0, 0.499, 0, LIVE, 1, NULL },
    { "model.advection", "-", "2D: on (1): copper and acid advected by the flow, off (0) not, auto (-1): as the outputs need", I, OFF(model.advection), -1, 1, 0, LIVE, 0, ADVECTION_NAMES },
    { "model.lateral_mechanics", "-", "2D: full (1) Biot mechanics, reduced (0) film of uniaxial columns, auto (-1): as the outputs need", I, OFF(model.lateral_mechanics), -1, 1, 0, RESTART, 0, LATERAL_NAMES },
    { "model.interface_pressure", "-", "pore pressure at the gel surface: 0 p' = -nu c (the paper's jump), 1 p' = 0", I, OFF(model.interface_pressure), 0, 1, 0, RESTART, 0, NULL },

    { "acid.phi_i", "volume fraction", "acid far from the gel at t = 0 (1 M = 0.006)", D, OFF(front.phi_i), 0, 1, 0, RESTART, 1, NULL },
    { "acid.Gamma", "1/zeta", "steepness of the initial tanh front", D, OFF(front.Gamma), 0, 1e7, 1, RESTART, 0, NULL },
    { "acid.z0", "zeta", "initial front position, zeta = 1 + (z-1)/alpha", D, OFF(front.z0), 1, 2, 0, RESTART, 0, NULL },

    { "acid.dip_depth", "zeta", "2D: how much nearer the gel the front is over the centre", D, OFF(front.dip_depth), 0, 1, 0, RESTART, 0, NULL },
    { "acid.dip_width", "Lambda", "2D: standard deviation of the front's Gaussian dip", D, OFF(front.dip_width), 0, 1, 1, RESTART, 0, NULL },
    { "acid.zeta_length", "H", "length one unit of zeta spans in the initial acid profile (0: model.alpha)", D, OFF(front.zeta_length), 0, 1e7, 0, RESTART, 0, NULL },

    { "event.time", "tau", "supernatant acid replaced at this time", D, OFF(event.time), 0, 1e6, 0, RESTART, 0, NULL },
    { "event.phi_i", "volume fraction", "acid of the replacement front", D, OFF(event.phi_i), 0, 1, 0, LIVE, 0, NULL },

    { "grid.gel_cells", "-", "finite volumes in the gel", I, OFF(grid.gel_cells), 4, 100000, 0, RESTART, 0, NULL },
    { "grid.gel_ratio", "-", "bottom over top gel cell size (1 = uniform)", D, OFF(grid.gel_ratio), 0.01, 100, 0, RESTART, 0, NULL },
    { "grid.sup_cells", "-", "finite volumes in the supernatant", I, OFF(grid.sup_cells), 4, 100000, 0, RESTART, 0, NULL },
    { "grid.sup_first", "H", "height of the supernatant cell at the gel", D, OFF(grid.sup_first), 0, 1e6, 1, RESTART, 0, NULL },

    { "grid.nx", "-", "2D: points in x, a multiple of 4 (nx/2 Fourier modes)", I, OFF(grid.nx), 8, 65536, 0, RESTART, 0, NULL },

    { "solver.rtol", "-", "relative local error tolerance", D, OFF(solver.rtol), 0, 0.1, 1, LIVE, 0, NULL },
    { "solver.atol", "volume fraction, H", "absolute local error tolerance", D, OFF(solver.atol), 0, 1, 1, LIVE, 0, NULL },
    { "solver.dt_init", "tau", "first step (0: automatic)", D, OFF(solver.dt_init), 0, 1e3, 0, LIVE, 0, NULL },
    { "solver.dt_max", "tau", "largest step (0: unlimited)", D, OFF(solver.dt_max), 0, 1e6, 0, LIVE, 0, NULL },
    { "solver.dt_min", "tau", "step floor: a smaller step is a failure", D, OFF(solver.dt_min), 0, 1, 1, LIVE, 0, NULL },

    { "solver.fixed_dt", "tau", "constant step without error control (0: adaptive)", D, OFF(solver.fixed_dt), 0, 1e3, 0, LIVE, 0, NULL },
    { "solver.method", "-", "time integrator: 0 esdirk32, 1 bdf1, 2 bdf2, 3 cn, 4 imex, 5 strang, 6 euler (1-6: fixed_dt > 0)", I, OFF(solver.method), 0, 6, 0, RESTART, 0, NULL },
    { "solver.flow_every_step", "-", "2D: 1 flow computed after every step, 0 only when advection needs it", I, OFF(solver.flow_every_step), 0, 1, 0, LIVE, 0, NULL },

    { "run.t_end", "tau", "end of the run", D, OFF(run.t_end), 0, 1e6, 1, LIVE, 0, NULL },
    { "run.output_dt", "tau", "interval between output rows", D, OFF(run.output_dt), 0, 1e6, 1, LIVE, 0, NULL },

    { "render.width", "pixel", "frame width", I, OFF(render.width), 16, 8192, 0, LIVE, 0, NULL },
    { "render.height", "pixel", "frame height", I, OFF(render.height), 16, 8192, 0, LIVE, 0, NULL },
    { "render.frame_every", "tau", "interval between frames", D, OFF(render.frame_every), 0, 1e6, 1, LIVE, 0, NULL },
    { "render.exaggerate", "-", "factor on the displacement u of the drawn mesh", D, OFF(render.exaggerate), 0, 1e6, 0, LIVE, 0, NULL },
    { "render.gel_field", "-", "colours the gel: 0 b, 1 c, 2 a, 3 speed, 4 pressure", I, OFF(render.gel_field), 0, 4, 0, LIVE, 0, NULL },
    { "render.sup_field", "-", "colours the supernatant: 0 b, 1 c, 2 a, 3 speed, 4 pressure", I, OFF(render.sup_field), 0, 4, 0, LIVE, 0, NULL },
    { "render.speed_min", "U0", "low end of the logarithmic speed scale", D, OFF(render.speed_min), 0, 1e6, 1, LIVE, 0, NULL },
    { "render.speed_max", "U0", "high end of the logarithmic speed scale", D, OFF(render.speed_max), 0, 1e6, 1, LIVE, 0, NULL },
    { "render.streamline_spacing", "frame height", "distance between streamlines", D, OFF(render.streamline_spacing), 0.005, 1, 0, LIVE, 0, NULL },
    { "render.supersample", "-", "samples per pixel along each axis (anti-aliasing)", I, OFF(render.supersample), 1, 4, 0, LIVE, 0, NULL },
    { "render.backend", "-", "OpenGL of the frames: osmesa (1), egl (2: Mesa's surfaceless EGL), auto (0): OSMesa where built with it, else EGL", I, OFF(render.backend), 0, 2, 0, LIVE, 0, BACKEND_NAMES },
};

const gel_param_desc *gel_param_table(size_t *count)
{
    *count = sizeof table / sizeof table[0];
    return table;
}

const gel_param_desc *gel_param_find(const char *key)
{
    for (size_t i = 0; i < sizeof table / sizeof table[0]; i++)
        if (strcmp(table[i].key, key) == 0)
            return &table[i];
    return NULL;
}

double gel_param_get(const gel_config *cfg, const gel_param_desc *d)
{
    const char *base = (const char *)cfg + d->offset;
    if (d->type == GEL_PARAM_INT)
        return *(const int *)(const void *)base;
    return *(const double *)(const void *)base;
}

const char *gel_param_value_name(const gel_param_desc *d, double v)
{
    for (const gel_param_name *n = d->names; n && n->name; n++)
        if (n->value == v)
            return n->name;
    return NULL;
}

int gel_param_name_value(const gel_param_desc *d, const char *name, double *v)
{
    for (const gel_param_name *n = d->names; n && n->name; n++)
        if (strcmp(n->name, name) == 0) {
            *v = n->value;
            return 0;
        }
    return -1;
}

void gel_param_names_list(const gel_param_desc *d, char *buf, size_t size)
{
    size_t len = 0;
    buf[0] = '\0';
    for (const gel_param_name *n = d->names; n && n->name && len < size; n++)
        len += (size_t)snprintf(buf + len, size - len, "%s%s", len ? ", " : "", n->name);
}

gel_status gel_param_set(gel_config *cfg, const gel_param_desc *d, double v, gel_error *err)
{
    if (!isfinite(v))
        return gel_fail(err, GEL_EINVAL, NAN, "%s must be a finite number", d->key);
    int below = d->min_exclusive ? v <= d->min : v < d->min;
    if (d->names && !gel_param_value_name(d, v)) {
        char names[120];
        gel_param_names_list(d, names, sizeof names);
        return gel_fail(err, GEL_EINVAL, NAN, "%s = %g is not one of %s (or %g to %g)", d->key, v,
                        names, d->min, d->max);
    }
    if (below || v > d->max)
        return gel_fail(err, GEL_EINVAL, NAN, "%s = %g is out of range %s%g, %g]", d->key, v,
                        d->min_exclusive ? "(" : "[", d->min, d->max);
    char *base = (char *)cfg + d->offset;
    if (d->type == GEL_PARAM_INT) {
        if (v != floor(v))
            return gel_fail(err, GEL_EINVAL, NAN, "%s must be an integer, not %g", d->key, v);
        *(int *)(void *)base = (int)v;
    } else {
        *(double *)(void *)base = v;
    }
    return GEL_OK;
}

gel_status gel_config_check(const gel_config *cfg, const char **bad_key, gel_error *err)
{
    const char *key = NULL;
    gel_status st = GEL_OK;
    if (!isnan(cfg->event.time) && cfg->event.time > cfg->run.t_end) {
        key = "event.time";
        st = gel_fail(err, GEL_EINVAL, NAN, "event.time = %g is beyond run.t_end = %g",
                      cfg->event.time, cfg->run.t_end);
    } else if (cfg->run.output_dt > cfg->run.t_end) {
        key = "run.output_dt";
        st = gel_fail(err, GEL_EINVAL, NAN, "run.output_dt = %g exceeds run.t_end = %g",
                      cfg->run.output_dt, cfg->run.t_end);
    } else if (cfg->grid.sup_first * cfg->grid.sup_cells > cfg->model.alpha) {
        key = "grid.sup_first";
        st = gel_fail(err, GEL_EINVAL, NAN,
                      "grid.sup_first = %g times grid.sup_cells = %d exceeds model.alpha = %g",
                      cfg->grid.sup_first, cfg->grid.sup_cells, cfg->model.alpha);
    } else if (!(cfg->render.speed_min < cfg->render.speed_max)) {
        key = "render.speed_min";
        st = gel_fail(err, GEL_EINVAL, NAN, "render.speed_min = %g is not below render.speed_max = %g",
                      cfg->render.speed_min, cfg->render.speed_max);
    } else if (cfg->solver.method != 0 && !(cfg->solver.fixed_dt > 0)) {
        key = "solver.fixed_dt";
        st = gel_fail(err, GEL_EINVAL, NAN,
                      "solver.method = %d is a fixed-step method: set solver.fixed_dt > 0",
                      cfg->solver.method);
    } else if (cfg->solver.dt_max > 0 && cfg->solver.dt_min >= cfg->solver.dt_max) {
        key = "solver.dt_min";
        st = gel_fail(err, GEL_EINVAL, NAN, "solver.dt_min = %g is not below solver.dt_max = %g",
                      cfg->solver.dt_min, cfg->solver.dt_max);
    }
    if (bad_key)
        *bad_key = key;
    return st;
}

int gel_config_restart_equal(const gel_config *a, const gel_config *b, const char **key)
{
    for (size_t i = 0; i < sizeof table / sizeof table[0]; i++) {
        if (table[i].apply != GEL_APPLY_RESTART)
            continue;
        double va = gel_param_get(a, &table[i]), vb = gel_param_get(b, &table[i]);
        if (!(va == vb || (isnan(va) && isnan(vb)))) {
            *key = table[i].key;
            return 0;
        }
    }
    return 1;
}
