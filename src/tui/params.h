/* The parameter panel's model: which table entries it lists, how they are shown, nudged and
 * validated. Pure functions of the parameter table (src/io/settings.h); no terminal, no solver. */
#ifndef TUI_PARAMS_H
#define TUI_PARAMS_H

#include <stddef.h>

#include "gel_config.h"
#include "settings.h"

enum { TUI_PARAMS_MAX = 64 };

typedef struct {
    const gel_param_desc *d[TUI_PARAMS_MAX];
    int n;
} tui_param_list;

/* The entries with physical = 1, in table order. */
void tui_params_list(tui_param_list *l);

/* The key without its section ("model.gamma" -> "gamma"), for narrow columns. */
const char *tui_param_name(const gel_param_desc *d);
/* A short form of the table's unit for a narrow column ("volume fraction" -> "φ"),
 * in ASCII when utf8 is 0; "" for dimensionless. */
const char *tui_unit_short(const char *unit, int utf8);
/* 1 if the parameter matters only for the 2D film (its help says so). */
int tui_param_2d_only(const gel_param_desc *d);

/* Compact value text: 6 significant digits. */
void tui_format_value(double v, char *buf, size_t size);
/* d's value v as the panel shows it: its name for an enumerated key ("esdirk32"), else
 * tui_format_value's text. */
void tui_format_param(const gel_param_desc *d, double v, char *buf, size_t size);
/* What d accepts, for the detail line: "one of b, c, a, speed, pressure" for an enumerated
 * key, else its range "[0, 1000]". */
void tui_format_range(const gel_param_desc *d, char *buf, size_t size);

/* The value one nudge from v (dir > 0: up, else down): x/÷ 1.1 for doubles away from zero,
 * +/-1 for integers, a step of a thousandth of the range from zero; clamped to the range.
 * Returns 0, or -1 if v is already at the limit in that direction. */
int tui_param_nudge(const gel_param_desc *d, double v, int dir, double *out);

/* cfg with d set to v, if the table's range check (gel_param_set) and the cross-key checks
 * (gel_config_check) accept it; otherwise -1 with the reason in msg and *out untouched. */
int tui_param_try(const gel_config *cfg, const gel_param_desc *d, double v, gel_config *out,
                  char *msg, size_t size);

/* Copies into dst the value of every GEL_APPLY_LIVE parameter of src (the others stay). */
void tui_params_take_live(gel_config *dst, const gel_config *src);

/* "model.gamma = 5.7628 p̄" (or "solver.method = bdf2") for the first table key whose value differs between a and b
 * (its short unit), plus " and N more" if there are others. Returns the number of keys. */
int tui_params_diff(const gel_config *a, const gel_config *b, int utf8, char *buf,
                    size_t size);

#endif
