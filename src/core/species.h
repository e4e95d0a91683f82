/* The model's chemistry as data: which fields it has (mobile or bound, where they live, which
 * parameters set their diffusivities and their share of the gel stress) and one point-wise
 * reaction law with its derivatives. The 1D column and the 2D film walk this description for
 * transport, reactions, the stress and the layout of their unknowns, in the spirit of
 * Basilisk's tracer lists: a new species is one more entry, not fifteen edited files.
 *
 * Order matters: mobile species come first, then bound ones, and the unknowns of a gel cell
 * follow this order (then the mechanics), so the default description reproduces the layout
 * [c, a, b, beta, ...] the solvers have always used. docs/adding_a_species.md walks through
 * an example. */
#ifndef SPECIES_H
#define SPECIES_H

#include "gel_config.h"
#include "gel_error.h"

enum { GEL_SPECIES_MAX = 8 };

/* The default model's species, in the description's order. */
typedef enum { GEL_SP_C, GEL_SP_A, GEL_SP_B, GEL_SP_BETA, GEL_SP_DEFAULT_COUNT } gel_species_id;

typedef struct {
    const char *name;      /* short name: CSV/VTK column stems ("c", "a", "b", "beta") */
    const char *meaning;   /* one line for help texts ("free copper") */
    const char *unit;      /* "volume fraction" */
    int mobile;            /* 1: diffuses (and is advected) in gel and supernatant; 0: bound to
                              the gel network, lives in gel cells only */
    const char *xi_gel_key;  /* mobile only: parameter keys (gel_param_find) of the */
    const char *xi_sup_key;  /* diffusivities in the gel and in the supernatant */
    const char *stress_key;  /* NULL or the key of its modulus in the isotropic stress */
    double stress_sign;      /* s = sum of sign * modulus * value: +gamma b + chi beta - nu c */
} gel_species;

typedef struct gel_chemistry gel_chemistry;
/* Point-wise reactions at one point: v[n] the species' values, R[n] their rates of change
 * from reactions, dR[n * n] (row-major, dR[i * n + j] = dR_i / dv_j; NULL: not wanted). */
typedef void (*gel_reaction_fn)(const gel_chemistry *ch, const gel_model *m, const double *v,
                                double *R, double *dR);

struct gel_chemistry {
    int n;                          /* species */
    int n_mobile;                   /* the first n_mobile are mobile */
    gel_species sp[GEL_SPECIES_MAX];
    gel_reaction_fn react;
};

/* The paper's copper/acid exchange (model.md): c, a mobile; b, beta bound;
 * R_cu = r a b - r c (phi* - 2b - beta), R_a = r a (phi* - beta),
 * dc/dt = R_cu, db/dt = -R_cu, da/dt = -R_a, dbeta/dt = R_a. */
const gel_chemistry *gel_chemistry_default(void);

/* Checks a description (mobile first, keys that exist, n within bounds). */
gel_status gel_chemistry_check(const gel_chemistry *ch, gel_error *err);

/* Index of the species called name, or -1. */
int gel_chemistry_find(const gel_chemistry *ch, const char *name);

#endif
