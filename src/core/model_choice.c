#include "model_choice.h"

#include <stdio.h>
#include <string.h>

/* The kinds, in gel_shows_kind's bit order. */
enum { K_H, K_B, K_SPECIES, K_P, K_FLOW, K_U, N_KINDS };

/* What the defaults promise (docs/validation.md "The 2D film"): h and b to 1e-4 (b relative to its
 * initial phi* / 2, like h to its unit height), fields and flow to 5 % of their peak, times to
 * 0.01 tau. */
static const double TOL_VALUE[N_KINDS] = { 1e-4, 1e-4, 0.05, 0.05, 0.05, 0.05 };
static const double TOL_TIME = 0.01;

static const char *const KIND_TEXT[N_KINDS] = {
    "the height", "the bound copper", "the free copper and acid", "the gel pressure",
    "the flow (q_z at the surface, its reversal, the fluid velocity)",
    "the displacement field (the drawn mesh)",
};
/* How a value error is quoted: absolute in H, or in % of phi* / 2 or of the peak. */
static const char *const KIND_UNIT[N_KINDS] = { " H", " % of phi* / 2", " % of its peak",
                                                " % of its peak", " % of its peak", " % of its peak" };

/* One model of the film and its measured error against the full model (full Biot mechanics
 * and advection), the worst over the shipped films (strong_acid over t <= 12, weak_acid over
 * its run): value errors as TOL_VALUE counts them, time errors in tau (the break-up time for
 * h, the flow reversal for the flow; 0 where the kind has no time). cost: run time over the
 * full model's. docs/model_effects.md has the measurements, per scene and output. */
typedef struct {
    int lateral, advection;
    const char *name, *short_name;
    double cost;
    double value[N_KINDS], time[N_KINDS];
} model_row;

static const model_row MODELS[] = {
    { 0, 0, "reduced film, no advection", "reduced film", 0.84,
      { 3.4e-5, 5.7e-6, 4.1e-5, 4.0e-5, 0.86, 1.0 }, { 1.4e-3, 0, 0, 0, 0.070, 0 } },
    { 1, 0, "full Biot film, no advection", "full film", 0.91,
      { 1.7e-6, 5.4e-6, 4.1e-5, 4.4e-5, 1.5e-3, 4.3e-5 }, { 9.0e-5, 0, 0, 0, 2.6e-3, 0 } },
    { 0, 1, "reduced film with advection", "reduced film+adv", 0.97,
      { 3.3e-5, 1.3e-5, 2.0e-5, 2.9e-5, 0.86, 1.0 }, { 1.5e-3, 0, 0, 0, 0.070, 0 } },
    { 1, 1, "full Biot film with advection", "full film+adv", 1.0,
      { 0, 0, 0, 0, 0, 0 }, { 0, 0, 0, 0, 0, 0 } },
};
enum { N_MODELS = sizeof MODELS / sizeof MODELS[0] };

static int holds(const model_row *m, int kind)
{
    return m->value[kind] <= TOL_VALUE[kind] && m->time[kind] <= TOL_TIME;
}

/* The kinds of `kinds` that m does not hold. */
static unsigned missed(const model_row *m, unsigned kinds)
{
    unsigned out = 0;
    for (int k = 0; k < N_KINDS; k++)
        if ((kinds >> k & 1u) && !holds(m, k))
            out |= 1u << k;
    return out;
}

static int allowed(const model_row *m, const gel_model *model)
{
    return (model->lateral_mechanics == GEL_MODEL_AUTO || model->lateral_mechanics == m->lateral) &&
           (model->advection == GEL_MODEL_AUTO || model->advection == m->advection);
}

static const model_row *row_of(const gel_model *model)
{
    for (int i = 0; i < N_MODELS; i++)
        if (MODELS[i].lateral == model->lateral_mechanics && MODELS[i].advection == model->advection)
            return &MODELS[i];
    return &MODELS[N_MODELS - 1];
}

static void append(char *buf, size_t n, const char *sep, const char *a, const char *b)
{
    size_t len = strlen(buf);
    if (len < n)
        snprintf(buf + len, n - len, "%s%s%s", len ? sep : "", a, b);
}

/* Which of the outputs show kind k that m misses, as "--csv, --summary" (0: none). */
static int showing(const model_row *m, int k, const gel_shown *shown, int n, char *buf,
                   size_t size)
{
    buf[0] = '\0';
    for (int i = 0; i < n; i++)
        if (missed(m, shown[i].kinds) >> k & 1u)
            append(buf, size, ", ", shown[i].name, "");
    return buf[0] != '\0';
}

/* "--csv, --summary show the flow (...), which the reduced film holds only to 0.43 of its
 * peak and 0.07 tau in time". */
static void miss_line(const model_row *m, int k, const char *names, char *buf, size_t size)
{
    double v = k == K_H ? m->value[k] : 100 * m->value[k];
    int len = snprintf(buf, size, "%s show%s %s, which the %s holds only to %.2g%s", names,
                       strchr(names, ',') ? "" : "s", KIND_TEXT[k], m->name, v, KIND_UNIT[k]);
    if (m->time[k] > TOL_TIME && len > 0 && (size_t)len < size)
        snprintf(buf + len, size - (size_t)len, " and %.2g tau in time", m->time[k]);
}

/* Why the cheaper model m was not taken: its first missed kind. */
static void explain(const model_row *m, const gel_shown *shown, int n, char *buf, size_t size)
{
    char names[GEL_MODEL_TEXT_MAX];
    buf[0] = '\0';
    for (int k = 0; k < N_KINDS; k++)
        if (showing(m, k, shown, n, names, sizeof names)) {
            miss_line(m, k, names, buf, size);
            return;
        }
}

/* One line per kind the chosen model does not hold. */
static void warn(const model_row *m, const gel_shown *shown, int n, gel_model_choice *c)
{
    char names[GEL_MODEL_TEXT_MAX];
    for (int k = 0; k < N_KINDS && c->n_warnings < GEL_MODEL_WARN_MAX; k++)
        if (showing(m, k, shown, n, names, sizeof names))
            miss_line(m, k, names, c->warning[c->n_warnings++], GEL_MODEL_TEXT_MAX);
}

void gel_model_keep(gel_config *cfg, const gel_config *running)
{
    if (cfg->model.lateral_mechanics == GEL_MODEL_AUTO)
        cfg->model.lateral_mechanics = running->model.lateral_mechanics;
    if (cfg->model.advection == GEL_MODEL_AUTO)
        cfg->model.advection = running->model.advection;
}

int gel_model_has_auto(const gel_config *cfg)
{
    return cfg->dimension == 2 && (cfg->model.lateral_mechanics == GEL_MODEL_AUTO ||
                                   cfg->model.advection == GEL_MODEL_AUTO);
}

void gel_model_resolve(gel_config *cfg, const gel_shown *shown, int n, gel_model_choice *choice)
{
    gel_model_choice local;
    gel_model_choice *c = choice ? choice : &local;
    const gel_shown everything = { "every output", GEL_SHOWS_ALL };
    memset(c, 0, sizeof *c);
    if (cfg->dimension != 2)
        return; /* the column: nothing to choose */
    if (!shown) {
        shown = &everything;
        n = 1;
    }
    unsigned kinds = 0;
    for (int i = 0; i < n; i++)
        kinds |= shown[i].kinds;
    c->was_auto[0] = cfg->model.lateral_mechanics == GEL_MODEL_AUTO;
    c->was_auto[1] = cfg->model.advection == GEL_MODEL_AUTO;
    /* the allowed model that misses the fewest kinds shown (none, if any can), the cheapest
     * of those */
    const model_row *cheapest = NULL, *pick = NULL;
    int fewest = N_KINDS + 1;
    for (int i = 0; i < N_MODELS; i++) {
        const model_row *m = &MODELS[i];
        if (!allowed(m, &cfg->model))
            continue;
        if (!cheapest || m->cost < cheapest->cost)
            cheapest = m;
        int misses = __builtin_popcount(missed(m, kinds));
        if (misses < fewest || (misses == fewest && m->cost < pick->cost)) {
            fewest = misses;
            pick = m;
        }
    }
    if (pick != cheapest && (c->was_auto[0] || c->was_auto[1]))
        explain(cheapest, shown, n, c->because, sizeof c->because);
    cfg->model.lateral_mechanics = pick->lateral;
    cfg->model.advection = pick->advection;
    warn(pick, shown, n, c);
}

const char *gel_model_name(const gel_config *cfg)
{
    if (cfg->dimension != 2)
        return cfg->model.mechanics == GEL_MECH_FINITE ? "finite-strain column" : "column";
    if (gel_model_has_auto(cfg))
        return "film, model chosen by the outputs (auto)";
    return row_of(&cfg->model)->name;
}

const char *gel_model_short(const gel_config *cfg)
{
    if (cfg->dimension != 2)
        return cfg->model.mechanics == GEL_MECH_FINITE ? "finite column" : "column";
    return gel_model_has_auto(cfg) ? "film (auto)" : row_of(&cfg->model)->short_name;
}

void gel_model_describe(const gel_config *cfg, const gel_model_choice *c, char *buf, size_t n)
{
    const char *name = gel_model_name(cfg);
    int any_auto = c && (c->was_auto[0] || c->was_auto[1]);
    if (!any_auto || cfg->dimension != 2)
        snprintf(buf, n, "%s", name);
    else if (c->because[0])
        snprintf(buf, n, "%s (auto: %s)", name, c->because);
    else
        snprintf(buf, n, "%s (auto: the cheapest model that holds what the run shows)", name);
}
