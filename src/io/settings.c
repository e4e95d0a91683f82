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

/* Each module's row count (its rows as a compound literal, only measured): the layers follow
 * in the table's order. */
#define ROWS(module) (sizeof((gel_param_desc[]){ module }) / sizeof(gel_param_desc))
static const struct {
    const char *name;
    size_t rows;
} LAYERS[] = { { "physics", ROWS(GEL_SETTINGS_PHYSICS) },
               { "chemistry", ROWS(GEL_SETTINGS_CHEMISTRY) },
               { "geometry", ROWS(GEL_SETTINGS_GEOMETRY) },
               { "solver", ROWS(GEL_SETTINGS_SOLVER) },
               { "run", ROWS(GEL_SETTINGS_RUN) },
               { "render", ROWS(GEL_SETTINGS_RENDER) } };
#undef ROWS

const char *gel_param_layer(const gel_param_desc *d)
{
    size_t i = (size_t)(d - table);
    for (size_t k = 0; k < sizeof LAYERS / sizeof LAYERS[0]; i -= LAYERS[k++].rows)
        if (i < LAYERS[k].rows)
            return LAYERS[k].name;
    return "";
}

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
