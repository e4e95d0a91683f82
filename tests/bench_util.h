/* What the benchmarks share: a monotonic clock and the median of repeated timings. */
#ifndef BENCH_UTIL_H
#define BENCH_UTIL_H

double bench_seconds(void);          /* CLOCK_MONOTONIC, in seconds */
double bench_median(double *v, int n); /* sorts v */

#endif
