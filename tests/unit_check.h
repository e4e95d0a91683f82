/* The io tests' checks: record each, print the failed ones, and the exit status at the end. */
#ifndef UNIT_CHECK_H
#define UNIT_CHECK_H

/* Counts a check; prints "FAIL: what" when ok is 0. */
void check(int ok, const char *what);
/* Prints how many of the checks failed; 0 when none did, else 1 (main's exit status). */
int checks_done(void);

#endif
