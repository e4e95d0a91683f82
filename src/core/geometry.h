/* A discretization of the scene (the column, the film) behind one table of operations:
 * everything gel_sim calls, so that gel_sim never asks which one it has. Each geometry runs
 * on the shared run driver (driver.h), which it embeds. Adding a geometry is one more table
 * (docs/architecture.md "Add a geometry"); tests may pass a table of their own to
 * gel_sim_create_with (sim.h). */
#ifndef GEOMETRY_H
#define GEOMETRY_H

#include "driver.h"
#include "explicit_limits.h"
#include "gel_config.h"
#include "gel_error.h"
#include "gel_fields.h"
#include "gel_outputs.h"
#include "gel_probe.h"
#include "species.h"

typedef struct {
    const char *name;    /* "column", "film" */
    int dimension;       /* scene.dimension of the configurations it takes */
    gel_status (*create)(const gel_config *cfg, const gel_chemistry *ch, void **out,
                         gel_error *err);
    void (*free)(void **disc);
    gel_driver *(*driver)(void *disc);  /* its run: time, state, stop flag, hook, snapshots */
    const gel_config *(*config)(const void *disc);
    void (*outputs)(const void *disc, gel_outputs *o);  /* at the driver's output time */
    /* The surface height 1 + u_z(x, 1) at each of the nx points (the column: its one). */
    void (*heights)(const void *disc, double *h);
    /* The fields at the output time into f (allocated here; free with gel_fields_free). */
    gel_status (*fields)(const void *disc, gel_fields *f, gel_error *err);
    /* The CSV's values at any t inside the last step (gel_probe.h). */
    void (*probe)(void *disc, double t, gel_probe *p);
    void (*explicit_limits)(const void *disc, gel_explicit_limits *lim);
    /* Applies cfg's live parameters from the output time on (a restart of the integrator). */
    gel_status (*reconfigure)(void *disc, const gel_config *cfg, gel_error *err);
} gel_geometry;

extern const gel_geometry gel_geometry_column; /* the uniaxial column (gel1d.h) */
extern const gel_geometry gel_geometry_film;   /* the periodic film (gel2d.h) */

/* The built-in geometry of cfg (by scene.dimension), or NULL. */
const gel_geometry *gel_geometry_for(const gel_config *cfg);

#endif
