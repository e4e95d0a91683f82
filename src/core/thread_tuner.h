/* Picks, at run time, the faster of one thread and all of them for a repeated parallel
 * workload, by timing it. Why: libgomp's threads spin-wait at every barrier (its wait policy
 * is read once, at load), so with a competing process on a core a preempted thread stalls
 * every region and two threads ran 1-6x slower than one. The tuner times short units of
 * work (e.g. one Krylov iteration) alternately with each count (one thread first; a threaded
 * unit twice as dear as one thread's ends the measurement at once), keeps the one
 * with the lower mean cost, and measures again after a while (the interval doubles while
 * the choice holds) or as soon as the threaded choice's cost per unit doubles, so it
 * follows a machine whose load changes. Choosing the count never changes results when the
 * work splits into independent pieces. Per-instance state, no globals. */
#ifndef THREAD_TUNER_H
#define THREAD_TUNER_H

enum { TUNER_SAMPLES = 16 };

typedef struct {
    int max;               /* the most threads to use (omp_get_max_threads at init) */
    int threads;           /* for the next unit */
    int choice;            /* the count kept after the last measurement (0: none yet) */
    int probing;           /* units left in the current measurement (alternating counts) */
    int kept;              /* units run with the kept count since the last measurement */
    int period;            /* units between measurements; doubles while the choice holds */
    double sum[2], work[2]; /* the measurement's seconds and work: [0] one thread, [1] max */
    double kept_cost;      /* the kept count's mean cost per unit when chosen */
    double recent;         /* the kept count's recent cost per unit (running mean) */
} thread_tuner;

/* max < 1: omp_get_max_threads() (1 without OpenMP). */
void thread_tuner_init(thread_tuner *t, int max);
/* Threads for the next unit of work. */
static inline int thread_tuner_threads(const thread_tuner *t) { return t->threads; }
/* Records the unit just run with thread_tuner_threads(): its wall time and its size in any
 * unit proportional to its work (> 0). */
void thread_tuner_record(thread_tuner *t, double seconds, double work);

#endif
