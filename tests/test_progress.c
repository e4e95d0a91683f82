/* The progress report (progress.h), driven by a made-up wall clock: silent for the first
 * seconds and under --quiet; not on a terminal, one plain line per tenth of the simulated
 * time; on a terminal, one line redrawn at most twice a second with percent, t, steps,
 * frames and ETA, ended by progress_end. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "progress.h"
#include "unit_check.h"

/* What was written to f so far (static buffer). */
static const char *contents(FILE *f)
{
    static char buf[16384];
    fflush(f);
    rewind(f);
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    buf[n] = '\0';
    return buf;
}

static int count(const char *s, const char *what)
{
    int n = 0;
    for (const char *p = s; (p = strstr(p, what)); p += strlen(what))
        n++;
    return n;
}

/* A run from t = 0 to 10 over 100 s of wall time, updated every 0.1 s of it. */
static void simulate(progress *p, double until_wall)
{
    for (double wall = 0; wall <= until_wall + 1e-9; wall += 0.1) {
        progress_state s = { .t = wall / 10, .steps = (long)(wall * 10), .frames = 7 };
        progress_update(p, &s, wall);
    }
}

static void not_a_terminal(void)
{
    FILE *f = tmpfile();
    progress p;
    progress_start(&p, f, 0, 0, 10, 0);
    simulate(&p, 1.9);
    check(contents(f)[0] == '\0', "pipe: nothing in the first seconds");
    simulate(&p, 100);
    const char *out = contents(f);
    check(count(out, "\n") == 10, "pipe: one line per tenth (10 lines)");
    check(count(out, "\r") == 0, "pipe: no carriage returns");
    check(strstr(out, "gelview:  10.0%") && strstr(out, "gelview: 100.0%"), "pipe: 10 % ... 100 %");
    check(strstr(out, "frames 7") && strstr(out, "ETA 0s") && strstr(out, "steps 50"),
          "pipe: frames, steps and ETA on the line");
    progress_state end = { .t = 10, .steps = 1000, .frames = 7 };
    progress_end(&p, &end, 100);
    check(count(contents(f), "\n") == 10, "pipe: progress_end adds nothing");
    fclose(f);
}

static void terminal(void)
{
    FILE *f = tmpfile();
    progress p;
    progress_start(&p, f, 1, 0, 10, 0);
    simulate(&p, 50);
    const char *out = contents(f);
    int draws = count(out, "\r");
    check(draws >= 90 && draws <= 97, "tty: redrawn twice a second from 2 s to 50 s");
    check(count(out, "\n") == 0, "tty: a single line until the end");
    check(strstr(out, " 50.0%  t = 5 ") && strstr(out, "ETA 50s"), "tty: at 50 s, 50 % and ETA 50 s");
    progress_state end = { .t = 5, .steps = 500, .frames = -1 };
    progress_end(&p, &end, 50);
    out = contents(f);
    check(out[strlen(out) - 1] == '\n', "tty: progress_end ends the line");
    check(strstr(strrchr(out, '\r'), "frames") == NULL, "tty: no frames shown for a run without");
    fclose(f);
}

static void quiet(void)
{
    progress p;
    progress_start(&p, NULL, 0, 0, 10, 0);
    simulate(&p, 100);  /* would crash writing to NULL */
    progress_state end = { .t = 10 };
    progress_end(&p, &end, 100);
    check(1, "quiet: nothing written");
}

/* A resumed run reports the share of its own span. */
static void resumed(void)
{
    FILE *f = tmpfile();
    progress p;
    progress_start(&p, f, 0, 5, 10, 0);
    progress_state s = { .t = 7.5, .steps = 1, .frames = -1 };
    progress_update(&p, &s, 3);
    check(strstr(contents(f), " 50.0%") != NULL, "resumed: percent of its own span");
    fclose(f);
}

int main(void)
{
    not_a_terminal();
    terminal();
    quiet();
    resumed();
    return checks_done();
}
