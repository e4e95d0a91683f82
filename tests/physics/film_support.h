/* Helpers of the 2D film tests: the paper's scenes at test resolution. */
#ifndef FILM_SUPPORT_H
#define FILM_SUPPORT_H

#include "gel2d.h"

/* The strong-acid 2D scene of model.md (Gaussian dip, Gamma = 8000) with nx points. */
gel_config film_strong(int nx);
/* The weak-acid 2D scene: 6e-5, replaced by 3e-4 at t = 8.4. */
gel_config film_weak(int nx);

gel2d *film_create_or_die(const gel_config *cfg);
void film_advance_or_die(gel2d *s, double t);
/* max - min over x of the gel height, and the x/Lambda of the maximum nearest x = 0.5+. */
double film_spread(const gel2d *s, double *x_max);

#endif
