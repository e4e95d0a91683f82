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
    const char *xi_gel_key;  /* mobile only: parameter keys (gel_core_param_find) of the */
    const char *xi_sup_key;  /* diffusivities in the gel and in the supernatant */
    const char *stress_key;  /* NULL or the key of its modulus in the isotropic stress */
    double stress_sign;      /* s = sum of sign * modulus * value: +gamma b + chi beta - nu c */
    unsigned depends;        /* bit j (GEL_SP_BIT(j)) set if this species' reaction rate
                                depends on species j: the pattern of the rows of dR */
    const char *rate_negates; /* NULL or the species whose rate this one's is exactly minus
                                (a mass balance: R_b = -R_c, to the bit); the 2D film then
                                transforms one rate line for both */
} gel_species;

#define GEL_SP_BIT(j) (1u << (j))
_Static_assert((int)GEL_SP_DEFAULT_COUNT <= (int)GEL_SPECIES_MAX, "the default species fit the table");
_Static_assert(GEL_SPECIES_MAX <= 8 * sizeof(unsigned), "a species' dependencies fit its bit mask");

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

/* A description's parameters resolved on one configuration (again after it changes). */
typedef struct {
    double xi_gel[GEL_SPECIES_MAX], xi_sup[GEL_SPECIES_MAX]; /* mobile species only */
    /* The isotropic stress s = sum over q < n_stress of coef[q] * v[sp[q]]. Bound species come
     * first, then mobile ones: the order the sum gamma b + chi beta - nu c has always been
     * formed in, so results stay the same to the last bit. */
    int n_stress;
    int stress_sp[GEL_SPECIES_MAX];
    double stress_coef[GEL_SPECIES_MAX];
} gel_chem_coefs;

void gel_chemistry_resolve(const gel_chemistry *ch, const gel_config *cfg, gel_chem_coefs *co);

/* start + s at one point from the species' values v[n] (start: e.g. the strain, added first). */
static inline double gel_chem_stress(const gel_chem_coefs *co, double start, const double *v)
{
    double s = start;
    for (int q = 0; q < co->n_stress; q++)
        s += co->stress_coef[q] * v[co->stress_sp[q]];
    return s;
}

/* Indices in ch of the default model's species (GEL_SP_C .. GEL_SP_BETA), found by name:
 * the solvers' initial state, event and outputs are stated in terms of them. Fails unless
 * all four are there with c and a mobile. */
gel_status gel_chemistry_roles(const gel_chemistry *ch, int idx[GEL_SP_DEFAULT_COUNT], gel_error *err);

#endif
