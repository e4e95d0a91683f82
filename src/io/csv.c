#include "csv.h"

const char csv_header[] =
    "t,h,bound_cu,cu_total,acid_total,p_avg,bound_acid,c_interface,steps,dt";

static int flushed(FILE *f)
{
    return fflush(f) == 0 && !ferror(f) ? 0 : -1;
}

int csv_write_header(FILE *f)
{
    fprintf(f, "%s\n", csv_header);
    return flushed(f);
}

/* %.12g keeps h and the profiles' integrals well past their accuracy; the conserved totals
 * get %.12e so that drifts of 1e-10 relative stay visible in every row. */
int csv_write_row(FILE *f, const gel_outputs *o, const gel_stats *st)
{
    fprintf(f, "%.12g,%.12g,%.12g,%.12e,%.12e,%.12g,%.12g,%.12g,%ld,%.6e\n",
            o->t, o->h, o->bound_cu, o->cu_total, o->acid_total, o->p_avg, o->bound_acid,
            o->c_interface, st->steps, st->dt);
    return flushed(f);
}
