#include "species.h"

#include <math.h>
#include <string.h>

/* The copper/acid exchange of model.md. R_cu releases copper (b -> c) as acid binds and
 * re-binds free copper to the sites left (phi* - 2b - beta); R_a binds acid to free sites. */
static void copper_acid(const gel_chemistry *ch, const gel_model *m, const double *v, double *R,
                        double *dR)
{
    (void)ch;
    double r = m->r, c = v[GEL_SP_C], a = v[GEL_SP_A], b = v[GEL_SP_B], be = v[GEL_SP_BETA];
    double Rcu = r * (a * b - c * (m->phi_star - 2 * b - be));
    double Ra = r * a * (m->phi_star - be);
    R[GEL_SP_C] = Rcu;
    R[GEL_SP_B] = -Rcu;
    R[GEL_SP_A] = -Ra;
    R[GEL_SP_BETA] = Ra;
    if (!dR)
        return;
    enum { N = GEL_SP_DEFAULT_COUNT };
    /* dR_cu / d(c, a, b, beta) and dR_a / d(c, a, b, beta), stored directly: staging them
     * in local arrays made the compiler build 16-byte pairs from 8-byte stack stores, a
     * store-forwarding stall at every point of the film's Jacobian pass. */
    double dcu_c = -r * (m->phi_star - 2 * b - be), dcu_a = r * b, dcu_b = r * (a + 2 * c),
           dcu_be = r * c, da_a = r * (m->phi_star - be), da_be = -r * a;
    double *cu = dR + GEL_SP_C * N, *nb = dR + GEL_SP_B * N, *na = dR + GEL_SP_A * N,
           *nbe = dR + GEL_SP_BETA * N;
    cu[GEL_SP_C] = dcu_c, cu[GEL_SP_A] = dcu_a, cu[GEL_SP_B] = dcu_b, cu[GEL_SP_BETA] = dcu_be;
    nb[GEL_SP_C] = -dcu_c, nb[GEL_SP_A] = -dcu_a, nb[GEL_SP_B] = -dcu_b, nb[GEL_SP_BETA] = -dcu_be;
    na[GEL_SP_C] = -0.0, na[GEL_SP_A] = -da_a, na[GEL_SP_B] = -0.0, na[GEL_SP_BETA] = -da_be;
    nbe[GEL_SP_C] = 0.0, nbe[GEL_SP_A] = da_a, nbe[GEL_SP_B] = 0.0, nbe[GEL_SP_BETA] = da_be;
}

/* R_cu depends on every species, R_a on a and beta only. */
#define ALL (GEL_SP_BIT(GEL_SP_C) | GEL_SP_BIT(GEL_SP_A) | GEL_SP_BIT(GEL_SP_B) | GEL_SP_BIT(GEL_SP_BETA))
#define ACID_SITES (GEL_SP_BIT(GEL_SP_A) | GEL_SP_BIT(GEL_SP_BETA))

_Static_assert(GEL_SP_C < 2 && GEL_SP_A < 2 && GEL_SP_B >= 2 && GEL_SP_BETA >= 2,
               "the default's mobile species (c, a) come first");

static const gel_chemistry copper_acid_chemistry = {
    .n = GEL_SP_DEFAULT_COUNT,
    .n_mobile = 2,
    .sp = {
        [GEL_SP_C] = { "c", "free copper", "volume fraction", 1, "model.xi_c", "model.xi_c_sup",
                       "model.nu", -1.0, ALL, NULL },
        [GEL_SP_A] = { "a", "free acid", "volume fraction", 1, "model.xi_a", "model.xi_a_sup",
                       NULL, 0.0, ACID_SITES, NULL },
        [GEL_SP_B] = { "b", "bound copper", "volume fraction", 0, NULL, NULL, "model.gamma", 1.0,
                       ALL, "c" },
        [GEL_SP_BETA] = { "beta", "bound acid (COOH)", "volume fraction", 0, NULL, NULL,
                          "model.chi", 1.0, ACID_SITES, "a" },
    },
    .react = copper_acid,
};

const gel_chemistry *gel_chemistry_default(void) { return &copper_acid_chemistry; }

static int is_model_key(const char *key)
{
    const gel_param_desc *d = key ? gel_core_param_find(key) : NULL;
    return d && d->type == GEL_PARAM_DOUBLE && strncmp(key, "model.", 6) == 0;
}

/* s's rate_negates names a species with a rate of its own and the same dR pattern. */
static int negates_an_own_rate(const gel_chemistry *ch, const gel_species *s)
{
    int j = gel_chemistry_find(ch, s->rate_negates);
    return j >= 0 && !ch->sp[j].rate_negates && ch->sp[j].depends == s->depends && s->depends;
}

gel_status gel_chemistry_check(const gel_chemistry *ch, gel_error *err)
{
    if (ch->n < 1 || ch->n > GEL_SPECIES_MAX || ch->n_mobile < 0 || ch->n_mobile > ch->n)
        return gel_fail(err, GEL_EINVAL, NAN, "chemistry: %d species, %d mobile", ch->n, ch->n_mobile);
    if (!ch->react)
        return gel_fail(err, GEL_EINVAL, NAN, "chemistry: no reaction function");
    for (int i = 0; i < ch->n; i++) {
        const gel_species *s = &ch->sp[i];
        if (!s->name || s->mobile != (i < ch->n_mobile))
            return gel_fail(err, GEL_EINVAL, NAN, "chemistry: species %d: mobile ones come first", i);
        if (s->mobile && (!is_model_key(s->xi_gel_key) || !is_model_key(s->xi_sup_key)))
            return gel_fail(err, GEL_EINVAL, NAN, "chemistry: %s: no diffusivity keys", s->name);
        if (ch->n < GEL_SPECIES_MAX && (s->depends >> ch->n) != 0)
            return gel_fail(err, GEL_EINVAL, NAN, "chemistry: %s depends on unknown species", s->name);
        if (s->stress_key && !is_model_key(s->stress_key))
            return gel_fail(err, GEL_EINVAL, NAN, "chemistry: %s: unknown key %s", s->name,
                            s->stress_key);
        if (s->rate_negates && !negates_an_own_rate(ch, s))
            return gel_fail(err, GEL_EINVAL, NAN, "chemistry: %s negates %s: not a species with "
                            "its own rate and the same dependencies", s->name, s->rate_negates);
    }
    return GEL_OK;
}

static double param(const gel_config *cfg, const char *key)
{
    return gel_param_get(cfg, gel_core_param_find(key)); /* keys checked by gel_chemistry_check */
}

static void add_stress(const gel_chemistry *ch, const gel_config *cfg, int i, gel_chem_coefs *co)
{
    const gel_species *sp = &ch->sp[i];
    if (!sp->stress_key)
        return;
    co->stress_sp[co->n_stress] = i;
    co->stress_coef[co->n_stress++] = sp->stress_sign * param(cfg, sp->stress_key);
}

void gel_chemistry_resolve(const gel_chemistry *ch, const gel_config *cfg, gel_chem_coefs *co)
{
    *co = (gel_chem_coefs){ 0 };
    for (int i = 0; i < ch->n_mobile; i++) {
        co->xi_gel[i] = param(cfg, ch->sp[i].xi_gel_key);
        co->xi_sup[i] = param(cfg, ch->sp[i].xi_sup_key);
    }
    for (int i = ch->n_mobile; i < ch->n; i++)
        add_stress(ch, cfg, i, co);
    for (int i = 0; i < ch->n_mobile; i++)
        add_stress(ch, cfg, i, co);
}

gel_status gel_chemistry_roles(const gel_chemistry *ch, int idx[GEL_SP_DEFAULT_COUNT], gel_error *err)
{
    const gel_chemistry *def = gel_chemistry_default();
    for (int k = 0; k < GEL_SP_DEFAULT_COUNT; k++) {
        idx[k] = gel_chemistry_find(ch, def->sp[k].name);
        if (idx[k] < 0 || ch->sp[idx[k]].mobile != def->sp[k].mobile)
            return gel_fail(err, GEL_EINVAL, NAN, "chemistry: needs %s %s", def->sp[k].mobile ? "mobile" : "bound",
                            def->sp[k].name);
    }
    return GEL_OK;
}

int gel_chemistry_find(const gel_chemistry *ch, const char *name)
{
    for (int i = 0; i < ch->n; i++)
        if (strcmp(ch->sp[i].name, name) == 0)
            return i;
    return -1;
}
