/* Which model a run needs, chosen by what the run shows (docs/model_effects.md).
 *
 * The film's model options (model.lateral_mechanics, model.advection) may be "auto". A driver
 * lists the outputs its run shows, each with the kinds of quantity it shows; the cheapest
 * model whose measured error holds every shown kind to the accuracy the defaults promise is
 * taken. An explicit setting is kept, and a shown kind it does not hold gets one warning that
 * names the output and the measured error. The column has no option to choose: auto means
 * the column. Pure computation on a gel_config; the measured errors are a table in the .c. */
#ifndef MODEL_CHOICE_H
#define MODEL_CHOICE_H

#include <stddef.h>

#include "gel_config.h"

/* The kinds of quantity an output can show. */
typedef enum {
    GEL_SHOWS_H = 1u << 0,       /* the height h(x, t), its maxima, the break-up time, fronts */
    GEL_SHOWS_B = 1u << 1,       /* bound copper and acid: b, beta, their integrals, release */
    GEL_SHOWS_SPECIES = 1u << 2, /* free copper and acid c, a */
    GEL_SHOWS_P = 1u << 3,       /* the gel pressure: p, p_avg, the hysteresis work */
    GEL_SHOWS_FLOW = 1u << 4,    /* q_z at the surface, its reversal, the fluid velocity */
    GEL_SHOWS_U = 1u << 5,       /* the displacement field u (u_x, u_z): the drawn mesh */
} gel_shows_kind;
#define GEL_SHOWS_ALL 63u

/* One output of a run: its name as the user asked for it ("--frames", "--summary") and what
 * it shows (gel_shows_kind bits). */
typedef struct {
    const char *name;
    unsigned kinds;
} gel_shown;

enum { GEL_MODEL_WARN_MAX = 6, GEL_MODEL_TEXT_MAX = 240 };

typedef struct {
    int was_auto[2];             /* model.lateral_mechanics, model.advection were auto */
    char because[GEL_MODEL_TEXT_MAX];  /* the outputs that ruled a cheaper model out ("" none) */
    int n_warnings;
    char warning[GEL_MODEL_WARN_MAX][GEL_MODEL_TEXT_MAX];
} gel_model_choice;

/* Resolves cfg's auto options for the outputs shown[0..n) (shown = NULL: every kind, the
 * safe choice for a caller that does not say). choice may be NULL. */
void gel_model_resolve(gel_config *cfg, const gel_shown *shown, int n, gel_model_choice *choice);

/* cfg's auto options take the values `running` has (a live change keeps the running model). */
void gel_model_keep(gel_config *cfg, const gel_config *running);

/* Whether cfg still has an auto option. */
int gel_model_has_auto(const gel_config *cfg);

/* The model cfg runs, in words: "column", "full Biot film, no advection", ... */
const char *gel_model_name(const gel_config *cfg);

/* The same in a few characters, for the panel's status line: "column", "full film", ... */
const char *gel_model_short(const gel_config *cfg);

/* One line for stderr and the provenance: the model and, for auto options, why.
 * e.g. "full Biot film, no advection (auto: --frames shows the flow)". */
void gel_model_describe(const gel_config *cfg, const gel_model_choice *c, char *buf, size_t n);

#endif
