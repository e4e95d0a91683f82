/* The registry of settings: every module's rows of the parameter table (gel_config.h), joined
 * in the order presets, --help-keys and the panel show them (physics, chemistry, geometry,
 * solver, run, render), and every module's checks. */
#ifndef SETTINGS_H
#define SETTINGS_H

#include <stddef.h>

#include "gel_config.h"

const gel_param_desc *gel_param_table(size_t *count);
/* The row with this key, or NULL. */
const gel_param_desc *gel_param_find(const char *key);
/* The module that registers row d of the table ("physics", "chemistry", "geometry",
 * "solver", "run", "render"). */
const char *gel_param_layer(const gel_param_desc *d);

/* The core modules' checks (gel_config_check), then the render layer's; on error *bad_key
 * (if non-NULL) names the key to blame. */
gel_status gel_settings_check(const gel_config *cfg, const char **bad_key, gel_error *err);

#endif
