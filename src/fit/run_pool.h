/* The in-process runner's threads, shared by gelview sweep, fit and optimize: n jobs over up
 * to `threads` threads (the caller's one of them), each taking the next index until none is
 * left or stop(ctx) says so; each thread's 2D solver gets one OpenMP thread (one core per
 * run) and FFTW's planner is made thread-safe. The threads share nothing but the index. */
#ifndef RUN_POOL_H
#define RUN_POOL_H

typedef struct {
    void *ctx;
    /* Runs job i; returns 0 to go on, nonzero to stop this thread. */
    int (*run)(void *ctx, long i);
    /* Checked before each job (NULL: never stop). */
    int (*stop)(void *ctx);
} run_pool_jobs;

/* threads <= 0: every core. Returns when every started job is done. */
void run_pool(const run_pool_jobs *jobs, long n, int threads);
/* The threads run_pool would use for n jobs. */
int run_pool_threads(long n, int threads);

#endif
