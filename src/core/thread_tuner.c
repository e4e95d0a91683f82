#include "thread_tuner.h"

#ifdef _OPENMP
#include <omp.h>
#endif

enum {
    PERIOD_MIN = 256,  /* units between measurements after a change of choice */
    PERIOD_MAX = 4096, /* at most (a measurement spends half its units on the slower count) */
    DRIFT_MIN = 16,    /* units of the threaded choice before its drift counts */
};
static const double DRIFT = 2.0;  /* re-measure when the threaded choice got this much slower */
static const double CLEAR = 2.0;  /* a ratio of mean costs that ends a measurement early */
static const double RECENT = 0.1; /* weight of the newest unit in the running mean */

static void start_probe(thread_tuner *t)
{
    t->sum[0] = t->sum[1] = t->work[0] = t->work[1] = 0;
    t->probing = 2 * TUNER_SAMPLES;
    t->threads = 1; /* one thread first, so the first threaded unit has a cost to beat */
}

void thread_tuner_init(thread_tuner *t, int max)
{
#ifdef _OPENMP
    if (max < 1)
        max = omp_get_max_threads();
#endif
    *t = (thread_tuner){ .max = max > 1 ? max : 1, .threads = 1, .period = PERIOD_MIN };
    if (t->max > 1)
        start_probe(t);
}

/* After two units of each, a factor of two settles it: the slower count's units are the
 * measurement's cost, and under load they are ~10x the faster one's. */
static int clear_winner(const thread_tuner *t)
{
    if (t->work[0] < 2 || t->work[1] < 2)
        return 0;
    double ratio = (t->sum[1] / t->work[1]) / (t->sum[0] / t->work[0]);
    return ratio > CLEAR || ratio < 1.0 / CLEAR;
}

/* One threaded unit that costs CLEAR times one thread's mean settles it at once: under load
 * each such unit waits for a preempted thread (many times the cost), so a probe that went on
 * to its second threaded unit doubled its price. */
static int threaded_lost(const thread_tuner *t, int slot, double cost)
{
    return slot == 1 && t->work[0] > 0 && cost > CLEAR * t->sum[0] / t->work[0];
}

/* Means, not medians: a preempted thread stalls a few units badly, and that is the cost. */
static void finish_probe(thread_tuner *t)
{
    double one = t->sum[0] / t->work[0], all = t->sum[1] / t->work[1];
    int threads = all < one ? t->max : 1;
    if (threads == t->choice)
        t->period = t->period * 2 < PERIOD_MAX ? t->period * 2 : PERIOD_MAX;
    else
        t->period = PERIOD_MIN;
    t->choice = t->threads = threads;
    t->kept_cost = t->recent = all < one ? all : one;
    t->kept = 0;
    t->probing = 0;
}

void thread_tuner_record(thread_tuner *t, double seconds, double work)
{
    if (t->max == 1 || !(work > 0))
        return;
    if (t->probing > 0) {
        int slot = t->threads == 1 ? 0 : 1;
        t->sum[slot] += seconds;
        t->work[slot] += work;
        t->threads = t->threads == 1 ? t->max : 1; /* alternate: both see the same load */
        if (--t->probing == 0 || clear_winner(t) || threaded_lost(t, slot, seconds / work))
            finish_probe(t);
        return;
    }
    t->recent += RECENT * (seconds / work - t->recent);
    /* Only the threaded choice watches its cost: load arriving slows it down many times,
     * while one thread's cost under load says nothing about the threaded one's. */
    int drifted = t->threads > 1 && t->kept >= DRIFT_MIN && t->recent > DRIFT * t->kept_cost;
    if (++t->kept >= t->period || drifted)
        start_probe(t);
}
