#include "gel_config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ode.h"
#include "settings_chemistry.h"
#include "settings_geometry.h"
#include "settings_physics.h"
#include "settings_run.h"
#include "settings_solver.h"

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
        .fixed_dt = 0.0, .method = 0, .flow_every_step = 0, .mirror = 1,
    };
    cfg->run = (gel_run_opts){ .t_end = 12.0, .output_dt = 0.01 };
    cfg->render = (gel_render_opts){
        .width = 1280, .height = 512, .frame_every = 0.05, .exaggerate = 1.0,
        .gel_field = GEL_RFIELD_B, .sup_field = GEL_RFIELD_SPEED,
        .speed_min = 1e-4, .speed_max = 0.1, .streamline_spacing = 0.05, .supersample = 2,
    };
}

const gel_param_name gel_geometry_names[] = {
    { "column", 1 }, { "film", 2 }, { NULL, 0 }
};
const gel_param_name gel_advection_names[] = {
    { "auto", GEL_MODEL_AUTO }, { "off", 0 }, { "on", 1 }, { NULL, 0 }
};
const gel_param_name gel_lateral_names[] = {
    { "auto", GEL_MODEL_AUTO }, { "reduced", 0 }, { "full", 1 }, { NULL, 0 }
};

const gel_param_name gel_mechanics_names[] = {
    { "linear", GEL_MECH_LINEAR }, { "finite", GEL_MECH_FINITE }, { NULL, 0 }
};

/* The core modules' rows, in the registry's order (src/io/settings.c adds render's). */
static const gel_param_desc table[] = {
    GEL_SETTINGS_PHYSICS GEL_SETTINGS_CHEMISTRY GEL_SETTINGS_GEOMETRY GEL_SETTINGS_SOLVER
    GEL_SETTINGS_RUN
};

const gel_param_desc *gel_core_param_table(size_t *count)
{
    *count = sizeof table / sizeof table[0];
    return table;
}

const char *gel_param_key_alias(const char *key)
{
    return strcmp(key, "scene.dimension") == 0 ? "scene.geometry" : key;
}

const gel_param_desc *gel_core_param_find(const char *key)
{
    key = gel_param_key_alias(key);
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
    } else if (!ode_method_adaptive(cfg->solver.method) && !(cfg->solver.fixed_dt > 0)) {
        key = "solver.fixed_dt";
        st = gel_fail(err, GEL_EINVAL, NAN,
                      "solver.method = %s is a fixed-step method: set solver.fixed_dt > 0",
                      ode_method_name(cfg->solver.method) ? ode_method_name(cfg->solver.method) : "?");
    } else if (cfg->dimension == 2 && cfg->grid.nx % 4 != 0) {  /* gel2d's, before any run */
        key = "grid.nx";
        st = gel_fail(err, GEL_EINVAL, NAN, "grid.nx = %d must be a multiple of 4 (3/2-rule "
                      "padding)", cfg->grid.nx);
    } else if (cfg->dimension == 2 && cfg->solver.method == ODE_EULER) {  /* ode_create's */
        key = "solver.method";
        st = gel_fail(err, GEL_EINVAL, NAN, "solver.method = euler needs M = I: the 2D film "
                      "has algebraic rows");
    } else if (cfg->dimension != 1 && cfg->model.mechanics == GEL_MECH_FINITE) {
        key = "model.mechanics";
        st = gel_fail(err, GEL_EINVAL, NAN, "model.mechanics = finite is the column's only "
                      "(scene.geometry = column); the film is linear");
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
