#include "settings.h"

#include <string.h>

#include "settings_chemistry.h"
#include "settings_geometry.h"
#include "settings_physics.h"
#include "settings_render.h"
#include "settings_run.h"
#include "settings_solver.h"

static const gel_param_desc table[] = {
    GEL_SETTINGS_PHYSICS GEL_SETTINGS_CHEMISTRY GEL_SETTINGS_GEOMETRY GEL_SETTINGS_SOLVER
    GEL_SETTINGS_RUN GEL_SETTINGS_RENDER
};

const gel_param_desc *gel_param_table(size_t *count)
{
    *count = sizeof table / sizeof table[0];
    return table;
}

const gel_param_desc *gel_param_find(const char *key)
{
    key = gel_param_key_alias(key);
    for (size_t i = 0; i < sizeof table / sizeof table[0]; i++)
        if (strcmp(table[i].key, key) == 0)
            return &table[i];
    return NULL;
}

gel_status gel_settings_check(const gel_config *cfg, const char **bad_key, gel_error *err)
{
    gel_status st = gel_config_check(cfg, bad_key, err);
    return st != GEL_OK ? st : render_settings_check(cfg, bad_key, err);
}
