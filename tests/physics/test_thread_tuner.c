/* The thread tuner's decisions on synthetic timings (no clocks): it keeps the cheaper count,
 * measures again when the threaded choice slows down, and gives up threads under load. */
#include <stdio.h>

#include "support.h"
#include "thread_tuner.h"

/* Feeds units costing one[] or all[] seconds (by the count the tuner asks for) n times. */
static void feed(thread_tuner *t, double one, double all, int n)
{
    for (int i = 0; i < n; i++)
        thread_tuner_record(t, thread_tuner_threads(t) == 1 ? one : all, 1.0);
}

int main(void)
{
    thread_tuner t;
    thread_tuner_init(&t, 1);
    feed(&t, 1.0, 1.0, 10);
    check(thread_tuner_threads(&t) == 1, "threads with max 1", thread_tuner_threads(&t), "1");

    /* a busy machine from the start: the first measurement runs one threaded unit */
    thread_tuner_init(&t, 2);
    int first = 0;
    for (int i = 0; i < 2 * TUNER_SAMPLES; i++) {
        first += thread_tuner_threads(&t) == 2;
        feed(&t, 1.5, 6.0, 1);
    }
    check(first == 1, "threaded units in a busy start", first, "1");
    check(thread_tuner_threads(&t) == 1, "busy start: threads", thread_tuner_threads(&t), "1");

    thread_tuner_init(&t, 2);
    feed(&t, 1.0, 0.6, 2 * TUNER_SAMPLES);
    check(thread_tuner_threads(&t) == 2, "idle machine: threads", thread_tuner_threads(&t), "2");
    feed(&t, 1.0, 0.6, 1000);
    check(thread_tuner_threads(&t) == 2, "still 2 after 1000 idle units", thread_tuner_threads(&t), "2");

    /* a busy process arrives: threaded units cost 10x, one thread's 1.5x */
    feed(&t, 1.5, 6.0, 200);
    check(thread_tuner_threads(&t) == 1, "busy machine: threads", thread_tuner_threads(&t), "1");
    int probes = 0;
    for (int i = 0; i < 4000; i++) {
        probes += thread_tuner_threads(&t) == 2;
        feed(&t, 1.5, 6.0, 1);
    }
    /* each re-measurement spends one threaded unit (the interval doubles: 256 .. 4096) */
    check(probes <= 5, "threaded units in 4000 busy units (re-measurements)", probes, "<= 5");

    /* the load leaves: a later measurement takes the threads back */
    feed(&t, 1.0, 0.6, 5000);
    check(thread_tuner_threads(&t) == 2, "idle again: threads", thread_tuner_threads(&t), "2");
    return checks_result();
}
