/* The ingredients of the 2D film's Newton solves at a mid-front state (strong acid, t = 0.05,
 * nx = 16, a coarse column): the Jacobian-vector product GMRES uses against centred
 * differences of the right-hand side, and the preconditioner's x-averaged reaction block
 * against differences of the reaction function at the mean fields. Either check fails on a
 * wrong derivative, a missing pattern entry or a misplaced unknown. Then the preconditioner as
 * a whole: on through the front (t = 0.4), at most 3 Krylov iterations per Newton step (the
 * x-mean reaction alone took 5.1; a wrong column block or link takes more or fails). */
#include <stdio.h>

#include "film_support.h"
#include "support.h"

int main(void)
{
    gel_config cfg = film_strong(16);
    cfg.grid.gel_cells = 8;
    cfg.grid.sup_cells = 20;
    gel2d *s = film_create_or_die(&cfg);
    film_advance_or_die(s, 0.05);
    gel_outputs o;
    gel2d_outputs_get(s, &o);
    /* the acid has reached the gel and released copper: the reactions are active */
    check(o.bound_cu < 0.99 * 0.018, "band bound copper at t = 0.05 (below its start)", o.bound_cu,
          "< 0.99 * 0.018");
    double jv = gel2d_jacobian_check(s);
    check(jv >= 0 && jv < 1e-8, "J v against centred differences (per kind of unknown)", jv, "< 1e-8");
    double pr = gel2d_prec_reaction_check(s);
    check(pr >= 0 && pr < 1e-8, "preconditioner reaction block against differences", pr, "< 1e-8");
    printf("J v mismatch %.3g, reaction block mismatch %.3g\n", jv, pr);
    film_advance_or_die(s, 0.4);
    const gel_stats *st = gel2d_stats(s);
    double per = (double)st->krylov_iters / (double)st->newton_iters;
    printf("to t = 0.4: %ld Newton, %ld Krylov iterations\n", st->newton_iters, st->krylov_iters);
    check(st->newton_iters > 0 && per <= 3.0, "Krylov iterations per Newton step to t = 0.4", per,
          "<= 3");
    gel2d_free(&s);
    return checks_result();
}
