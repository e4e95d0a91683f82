/* Seconds on the monotonic clock: for intervals (timings, the thread tuner, pacing, ETAs),
 * which a change of the wall clock must not disturb. */
#ifndef GEL_CLOCK_H
#define GEL_CLOCK_H

#include <time.h>

static inline double gel_clock(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

#endif
