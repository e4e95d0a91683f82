/* Finds and loads the renderer module (src/render/render_api.h) on first use. */
#ifndef RENDER_LOAD_H
#define RENDER_LOAD_H

#include "render_api.h"

/* The module's functions, or NULL with err naming every path tried. Looked for in
 * $GELVIEW_RENDER_MODULE, beside the executable (the build directory), then in the install
 * directory. Loaded once; later calls return the same table. */
const gv_render_api *render_load(gel_error *err);

#endif
