/* The render module's settings: off-screen frames (src/render/), their rows of the parameter
 * table (gel_config.h) and their checks. The model never reads them; they are stored in
 * gel_config so that a preset holds a whole run. */
#ifndef SETTINGS_RENDER_H
#define SETTINGS_RENDER_H

#include "gel_config.h"

/* The named values of render.gel_field and render.sup_field (gel_render_field). */
extern const gel_param_name gel_render_field_names[];
/* The named values of render.backend (gel_render_backend). */
extern const gel_param_name gel_render_backend_names[];

#define GEL_SETTINGS_RENDER                                                                   \
    GEL_PARAM("render.width", "pixel", "frame width", INT, render.width, 16, 8192, 0, LIVE, 0, NULL) \
    GEL_PARAM("render.height", "pixel", "frame height", INT, render.height, 16, 8192, 0, LIVE, 0, NULL) \
    GEL_PARAM("render.frame_every", "tau", "interval between frames", DOUBLE, render.frame_every, 0, 1e6, 1, LIVE, 0, NULL) \
    GEL_PARAM("render.exaggerate", "-", "factor on the displacement u of the drawn mesh", DOUBLE, render.exaggerate, 0, 1e6, 0, LIVE, 0, NULL) \
    GEL_PARAM("render.gel_field", "-", "the field colouring the gel", INT, render.gel_field, 0, GEL_RFIELD_COUNT - 1, 0, LIVE, 0, gel_render_field_names) \
    GEL_PARAM("render.sup_field", "-", "the field colouring the supernatant", INT, render.sup_field, 0, GEL_RFIELD_COUNT - 1, 0, LIVE, 0, gel_render_field_names) \
    GEL_PARAM("render.speed_min", "U0", "low end of the logarithmic speed scale", DOUBLE, render.speed_min, 0, 1e6, 1, LIVE, 0, NULL) \
    GEL_PARAM("render.speed_max", "U0", "high end of the logarithmic speed scale", DOUBLE, render.speed_max, 0, 1e6, 1, LIVE, 0, NULL) \
    GEL_PARAM("render.streamline_spacing", "frame height", "distance between streamlines", DOUBLE, render.streamline_spacing, 0.005, 1, 0, LIVE, 0, NULL) \
    GEL_PARAM("render.supersample", "-", "samples per pixel along each axis (anti-aliasing)", INT, render.supersample, 1, 4, 0, LIVE, 0, NULL) \
    GEL_PARAM("render.backend", "-", "OpenGL of the frames: osmesa (1), egl (2: Mesa's surfaceless EGL), auto (0): OSMesa where built with it, else EGL", INT, render.backend, 0, 2, 0, LIVE, 0, gel_render_backend_names)

/* The render settings' checks across keys (the speed scale's ends in order); on error
 * *bad_key (if non-NULL) names the key to blame. */
gel_status render_settings_check(const gel_config *cfg, const char **bad_key, gel_error *err);

#endif
