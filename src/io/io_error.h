/* Status codes and error reports of the io layer (presets, CSV, VTK, checkpoints, the run
 * loop's hooks) and the control panel, in the core's convention (gel_error.h): a function
 * returns an io_status (0 on success, negative on error) and, on error, fills a caller's
 * io_error with one line saying what went wrong. Nothing here prints or
 * exits; main.c maps the statuses to exit codes, in one function. */
#ifndef IO_ERROR_H
#define IO_ERROR_H

#include <stddef.h>

#include "gel_error.h"

typedef enum {
    IO_OK = 0,
    IO_EINPUT = -1,   /* bad usage or input (preset, option, checkpoint): refused before
                         anything was written */
    IO_EFAIL = -2,    /* the run or a write failed; what was written so far stays */
    IO_ESIGINT = -3,  /* stopped by SIGINT, the checkpoint written */
    IO_ESIGTERM = -4  /* stopped by SIGTERM, the checkpoint written */
} io_status;

enum { IO_MSG_MAX = 768 };

typedef struct {
    char msg[IO_MSG_MAX];  /* one line, no trailing newline */
} io_error;

/* Rewrites msg (size bytes) as one line of printable text: newline, CR and tab as \n, \r, \t,
 * other control characters (ESC ...) as \xHH; other bytes (UTF-8 text) are kept. */
void io_escape(char *msg, size_t size);

/* Fills err->msg (if err is non-NULL) and returns status. printf-style message; control
 * characters in the arguments (a file name, an option) come out escaped (io_escape). */
io_status io_fail(io_error *err, io_status status, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* A core error as an io error of the given status, with the core's message (or its
 * status name if it left none). */
io_status io_from_gel(io_error *err, io_status status, const gel_error *gerr);

#endif
