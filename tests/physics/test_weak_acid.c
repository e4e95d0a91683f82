/* Weak acid, 1D (model.md, paper Fig. 2c): 0.01 M at t = 0, the supernatant acid replaced
 * by 0.05 M at t = 8.4. Checks the two small swellings, that acid is conserved between the
 * events and jumps at the event by exactly the replaced amount, and copper conservation. */
#include <math.h>
#include <stdio.h>

#include "support.h"

static const double T_EVENT = 8.4;

static void check_swelling(const series *s, int k_event)
{
    double h0 = s->row[0].h, he = s->row[k_event].h, max1 = h0, max2 = he;
    for (int k = 0; k < k_event; k++)
        max1 = fmax(max1, s->row[k].h);
    for (int k = k_event; k < s->n; k++)
        max2 = fmax(max2, s->row[k].h);
    double rise1 = 100.0 * (max1 - h0), rise2 = 100.0 * (max2 - he);
    check(rise1 >= 0.10 && rise1 <= 0.15, "rise before 8.4 (% of H)", rise1, "0.10..0.15");
    check(rise2 >= 0.50 && rise2 <= 0.65, "rise after 8.4 over h(8.4) (% of H)", rise2, "0.50..0.65");
}

static void check_acid(const series *s, int k_event, double jump)
{
    double before = 0, after = 0, a0 = s->row[0].acid_total, ae = s->row[k_event].acid_total;
    for (int k = 0; k < k_event; k++)
        before = fmax(before, fabs(s->row[k].acid_total - a0) / a0);
    for (int k = k_event; k < s->n; k++)
        after = fmax(after, fabs(s->row[k].acid_total - ae) / ae);
    check(before <= 1e-10, "acid drift before the event (relative)", before, "<= 1e-10");
    check(after <= 1e-10, "acid drift after the event (relative)", after, "<= 1e-10");
    double got = ae - s->row[k_event - 1].acid_total;
    check(fabs(got - jump) <= 1e-10 * ae, "acid added at the event", got, "replaced amount");
}

static void check_copper(const series *s)
{
    double cu0 = s->row[0].cu_total, d = 0;
    for (int k = 0; k < s->n; k++)
        d = fmax(d, fabs(s->row[k].cu_total - cu0) / cu0);
    check(d <= 1e-10, "copper drift (relative)", d, "<= 1e-10");
}

/* Supernatant acid just before the event, and what the replacement profile holds. */
static double replaced_amount(const gel_config *cfg)
{
    gel1d *s;
    gel_error err;
    double before = 0, after = 0;
    gel_config at_event = *cfg;
    at_event.front.phi_i = cfg->event.phi_i;
    at_event.event.time = NAN;
    for (int pass = 0; pass < 2; pass++) {
        if (gel1d_create(pass ? &at_event : cfg, &s, &err) != GEL_OK)
            return NAN;
        if (pass == 0 && gel1d_advance(s, T_EVENT - 1e-9, &err) != GEL_OK)
            return NAN;
        const gel_grid1d *g = gel1d_grid(s);
        double a[g->n];
        gel1d_field_get(s, GEL_FIELD_A, a);
        double sum = 0;
        for (int j = g->n_gel; j < g->n; j++)
            sum += g->width[j] * a[j];
        *(pass ? &after : &before) = sum;
        gel1d_free(&s);
    }
    return after - before;
}

int main(void)
{
    gel_config cfg;
    gel_config_defaults(&cfg);
    cfg.front.phi_i = 6e-5;
    cfg.event.time = T_EVENT;
    cfg.event.phi_i = 3e-4;
    series s;
    run_series(&cfg, 24.0, 0.01, &s);
    int k_event = (int)llround(T_EVENT / 0.01);
    check(fabs(s.row[k_event].t - T_EVENT) < 1e-12, "row of the event", s.row[k_event].t, "8.4");
    check_swelling(&s, k_event);
    check_acid(&s, k_event, replaced_amount(&cfg));
    check_copper(&s);
    series_free(&s);
    return checks_result();
}
