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

/* Each module's rows on their own, for their counts: the layers follow in the table's order. */
static const gel_param_desc physics[] = { GEL_SETTINGS_PHYSICS }, chemistry[] = { GEL_SETTINGS_CHEMISTRY },
                            geometry[] = { GEL_SETTINGS_GEOMETRY }, solver[] = { GEL_SETTINGS_SOLVER },
                            run[] = { GEL_SETTINGS_RUN }, render[] = { GEL_SETTINGS_RENDER };
#define LAYER(rows) { #rows, sizeof rows / sizeof rows[0] }
static const struct {
    const char *name;
    size_t rows;
} LAYERS[] = { LAYER(physics), LAYER(chemistry), LAYER(geometry), LAYER(solver), LAYER(run),
               LAYER(render) };
#undef LAYER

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
