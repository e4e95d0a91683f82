/* gelview sweep: the command line of sweeps (docs/user_guide.md "Sweeps"). Prints its messages and
 * returns the exit status: 0 done, 1 a write failed (or --collect found points missing),
 * 2 bad usage or a bad sweep file (nothing written), 130/143 stopped by SIGINT/SIGTERM. */
#ifndef SWEEP_CLI_H
#define SWEEP_CLI_H

/* argv[0] is "sweep". */
int sweep_main(int argc, char **argv);

#endif
