/* A running simulation of either scene, as the drivers (command line, control panel,
 * renderer) see it: a geometry (geometry.h: the 1D column or the 2D film, chosen by
 * scene.dimension) behind one interface. The caller owns the run loop: advance to an output time, read, repeat;
 * parameters that apply live may be changed between calls. */
#ifndef SIM_H
#define SIM_H

#include <signal.h>

#include "derived.h"
#include "explicit_limits.h"
#include "gel_config.h"
#include "gel_error.h"
#include "gel_fields.h"
#include "gel_outputs.h"
#include "gel_stats.h"
#include "geometry.h"

typedef struct gel_sim gel_sim;

/* The built-in geometry of cfg (geometry.h: by scene.dimension) with the default chemistry;
 * _chem with another chemistry (species.h); _with a geometry of the caller's. */
gel_status gel_sim_create(const gel_config *cfg, gel_sim **out, gel_error *err);
gel_status gel_sim_create_chem(const gel_config *cfg, const gel_chemistry *ch, gel_sim **out,
                               gel_error *err);
gel_status gel_sim_create_with(const gel_geometry *geo, const gel_config *cfg,
                               const gel_chemistry *ch, gel_sim **out, gel_error *err);
void gel_sim_free(gel_sim **s);

/* Creating ends with gel_sim_check and advancing with its check of the outputs (every step
 * has passed the solver's check of its state): a state that fails is an error (the
 * simulation keeps that state, so the caller can still show it). */
gel_status gel_sim_advance(gel_sim *s, double t_out, gel_error *err);
/* A flag the driver owns (set by a signal handler): while it is set, an advance stops
 * between two steps with GEL_EINTR, the output time moved to the integrator's time (a state
 * that checkpoints and continues like any other). NULL: never stop early. */
void gel_sim_set_stop_flag(gel_sim *s, const volatile sig_atomic_t *flag);

/* Feeds d (derived.h) the current state and then every accepted step, read from the dense
 * output (NULL: stop). The sim does not own d. A failure of d (out of memory) is returned
 * by the next advance. */
gel_status gel_sim_track(gel_sim *s, gel_derived *d, gel_error *err);

/* fn(ctx, t0, t1) after every accepted step, after the tracking (NULL: none); and the
 * step ends to land on instead (ode_set_step_times; NULL: adaptive): together they record
 * a run's steps and replay them at other parameters. */
void gel_sim_on_step(gel_sim *s, gel_step_hook fn, void *ctx);
void gel_sim_set_step_times(gel_sim *s, const double *t, size_t n);

/* Whether the current state is one of the model's: every output and field finite (GEL_ENAN),
 * the gel height h > 0 and no volume fraction below -1e-3 (2D: averaged over x) (GEL_EHEIGHT, GEL_ENEGATIVE); err names the value,
 * the cell and the time. */
gel_status gel_sim_check(const gel_sim *s, gel_error *err);
double gel_sim_time(const gel_sim *s);
void gel_sim_outputs(const gel_sim *s, gel_outputs *out);
const gel_stats *gel_sim_stats(const gel_sim *s);
const gel_config *gel_sim_config(const gel_sim *s);
int gel_sim_dimension(const gel_sim *s);
const gel_geometry *gel_sim_geometry(const gel_sim *s);
/* The surface height at each x point (the column: one value; the film: grid.nx). */
void gel_sim_heights(const gel_sim *s, double *h);
/* The size of the state vector the integrator advances. */
int gel_sim_unknowns(const gel_sim *s);

/* The step sizes beyond which explicit diffusion and explicit reactions are unstable on
 * this scene's grid, the reactions' at the current state (explicit_limits.h). */
void gel_sim_explicit_limits(const gel_sim *s, gel_explicit_limits *lim);

/* Applies the GEL_APPLY_LIVE parameters of cfg from the current time on; refuses changes to
 * GEL_APPLY_RESTART parameters (recreate the simulation for those). */
gel_status gel_sim_reconfigure(gel_sim *s, const gel_config *cfg, gel_error *err);

/* Checkpoints: the whole state at the current output time as a flat array of doubles
 * (the configuration is not in it: the caller stores and compares that). Saving makes the
 * solver rebuild its Jacobian at the next step, so a run that saved continues exactly like
 * one loaded from the snapshot. Loading needs a simulation created from the same config. */
size_t gel_sim_snapshot_size(const gel_sim *s);
void gel_sim_snapshot_save(gel_sim *s, double *buf);
void gel_sim_snapshot_load(gel_sim *s, const double *buf);

/* The fields at the current time into f (allocated by the callee; free with gel_fields_free),
 * for either scene: the 1D column as one x-point of unit width (Lambda = 1), without flow. */
gel_status gel_sim_fields(const gel_sim *s, gel_fields *f, gel_error *err);

#endif
