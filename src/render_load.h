/* Finds and loads the renderer module (src/render/render_api.h) on first use. */
#ifndef RENDER_LOAD_H
#define RENDER_LOAD_H

#include "render_api.h"

/* The module's functions, or NULL with err naming every path tried and why it failed. Only
 * $GELVIEW_RENDER_MODULE if set (a module asked for by name is not silently replaced), else
 * beside the executable (the build directory), then in the install directory. A module is
 * refused unless its stamp (render_api.h) equals this executable's. Loaded once; later calls
 * return the same table. */
const gv_render_api *render_load(gel_error *err);

#endif
