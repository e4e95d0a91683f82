#include "unit_check.h"

#include <stdio.h>

static int failures, checks; /* one test program's tally */

void check(int ok, const char *what)
{
    checks++;
    if (!ok) {
        failures++;
        printf("FAIL: %s\n", what);
    }
}

int checks_done(void)
{
    printf("%d of %d checks failed\n", failures, checks);
    return failures != 0;
}
