/* What gelview fit and optimize write: RESULT.json (jansson) with the provenance, the fitted
 * or best preset (RESULT.preset, which gelview runs as it is), and for a fit the residuals
 * (RESULT.residuals.csv) and a gnuplot chart script (RESULT.gp: data, fit, residuals). */
#ifndef FIT_OUT_H
#define FIT_OUT_H

#include "fit_lm.h"
#include "fit_opt.h"

typedef struct {
    int argc;
    char **argv;                /* the command line after "gelview" */
    char stem[PATH_MAX];        /* RESULT without .json */
} fit_out_names;

io_status fit_write_fit(const fit_out_names *o, const fit_spec *s, const fit_data *d,
                        const fit_result *r, io_error *err);
io_status fit_write_optimum(const fit_out_names *o, const fit_spec *s, const opt_result *r,
                            io_error *err);

#endif
