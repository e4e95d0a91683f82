/* gelview fit FITFILE and gelview optimize OPTFILE (docs/fit.md): their command lines, which
 * print the messages and return the exit status: 0 done, 1 a run or a write failed, 2 bad
 * usage or a bad file (FILE:LINE, nothing written). */
#ifndef FIT_CLI_H
#define FIT_CLI_H

/* argv[0] is "fit" or "optimize". */
int fit_cli_main(int argc, char **argv);

#endif
