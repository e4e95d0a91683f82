/* Synthetic 2D fields for the renderer's tests and benchmark, until the 2D solver fills
 * gel_fields: a swelling bump at x = Lambda/2 whose gel releases its bound copper from
 * the top down (faster at the centre), under a pair of counter-rotating vortices in the
 * supernatant that weaken with time. */
#ifndef SYNTH_H
#define SYNTH_H

#include "gel_fields.h"
#include "gel_config.h"

/* Fields at time t on nx x-points and cfg's z-grid (free with gel_fields_free). */
gel_status synth_fields(const gel_config *cfg, int nx, double t, gel_fields *f, gel_error *err);

#endif
