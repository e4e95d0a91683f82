#include "settings_render.h"

#include <math.h>

const gel_param_name gel_render_backend_names[] = {
    { "auto", GEL_RBACKEND_AUTO }, { "osmesa", GEL_RBACKEND_OSMESA }, { "egl", GEL_RBACKEND_EGL },
    { NULL, 0 }
};

const gel_param_name gel_render_field_names[] = {
    { "b", GEL_RFIELD_B }, { "c", GEL_RFIELD_C }, { "a", GEL_RFIELD_A },
    { "speed", GEL_RFIELD_SPEED }, { "pressure", GEL_RFIELD_PRESSURE }, { NULL, 0 }
};

gel_status render_settings_check(const gel_config *cfg, const char **bad_key, gel_error *err)
{
    const gel_render_opts *r = &cfg->render;
    if (bad_key)
        *bad_key = NULL;
    if (r->speed_min < r->speed_max)
        return GEL_OK;
    if (bad_key)
        *bad_key = "render.speed_min";
    return gel_fail(err, GEL_EINVAL, NAN,
                    "render.speed_min = %g is not below render.speed_max = %g", r->speed_min,
                    r->speed_max);
}
