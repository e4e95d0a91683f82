/* The run module's settings: where the run ends and how often it writes a row. Rows of the
 * parameter table (gel_config.h). */
#ifndef SETTINGS_RUN_H
#define SETTINGS_RUN_H

#include "gel_config.h"

#define GEL_SETTINGS_RUN                                                                      \
    GEL_PARAM("run.t_end", "tau", "end of the run", DOUBLE, run.t_end, 0, 1e6, 1, LIVE, 0, NULL) \
    GEL_PARAM("run.output_dt", "tau", "interval between output rows", DOUBLE, run.output_dt, 0, 1e6, 1, LIVE, 0, NULL)

#endif
