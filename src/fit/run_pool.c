#include "run_pool.h"

#include <pthread.h>
#include <stdlib.h>
#include <unistd.h>

#include <fftw3.h>
#ifdef _OPENMP
#include <omp.h>
#endif

typedef struct {
    const run_pool_jobs *jobs;
    long n, next;
    pthread_mutex_t mu;
} pool;

static long take(pool *q)
{
    pthread_mutex_lock(&q->mu);
    int stopped = q->jobs->stop && q->jobs->stop(q->jobs->ctx);
    long i = stopped || q->next == q->n ? -1 : q->next++;
    pthread_mutex_unlock(&q->mu);
    return i;
}

static void *worker(void *arg)
{
    pool *q = arg;
#ifdef _OPENMP
    omp_set_num_threads(1);  /* this thread's 2D solver: one core per run */
#endif
    for (long i; (i = take(q)) >= 0;)
        if (q->jobs->run(q->jobs->ctx, i))
            break;
    return NULL;
}

int run_pool_threads(long n, int threads)
{
    long t = threads > 0 ? threads : sysconf(_SC_NPROCESSORS_ONLN);
    if (t > n)
        t = n;
    return t < 1 ? 1 : (int)t;
}

void run_pool(const run_pool_jobs *jobs, long n, int threads)
{
    pool q = { .jobs = jobs, .n = n };
    int want = run_pool_threads(n, threads), started = 0;
    pthread_t *tid = want > 1 ? calloc((size_t)want, sizeof *tid) : NULL;
    pthread_mutex_init(&q.mu, NULL);
    fftw_make_planner_thread_safe();  /* 2D solvers plan their transforms concurrently */
    while (tid && started < want - 1 && pthread_create(&tid[started], NULL, worker, &q) == 0)
        started++;
    worker(&q);
    for (int k = 0; k < started; k++)
        pthread_join(tid[k], NULL);
    free(tid);
    pthread_mutex_destroy(&q.mu);
}
