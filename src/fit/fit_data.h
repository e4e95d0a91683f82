/* A measured curve for gelview fit: CSV with a header naming its columns, any order,
 *
 *     t, h [, sigma_h] [, bound_cu, sigma_bound_cu]
 *
 * (tau; H; H; volume fraction x H, as the --csv columns); '#' lines are comments. t must
 * increase; a sigma must be > 0. Errors name the data file's line: "FILE:LINE: message". */
#ifndef FIT_DATA_H
#define FIT_DATA_H

#include "io_error.h"

enum { FIT_H, FIT_BOUND_CU, FIT_SERIES };

typedef struct {
    long n;
    double *t;
    long *line;                   /* each row's line in the file */
    int have[FIT_SERIES];         /* the series the file has */
    int weighted[FIT_SERIES];     /* with its sigma column */
    double *y[FIT_SERIES], *sigma[FIT_SERIES];  /* sigma 1 where unweighted */
} fit_data;

io_status fit_data_load(fit_data *d, const char *path, io_error *err);
void fit_data_free(fit_data *d);
/* Residuals the data have: one per point and series present. */
long fit_data_residuals(const fit_data *d);

#endif
