#include "io_error.h"

#include <stdarg.h>
#include <stdio.h>

io_status io_fail(io_error *err, io_status status, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err->msg, sizeof err->msg, fmt, ap);
        va_end(ap);
    }
    return status;
}

io_status io_from_gel(io_error *err, io_status status, const gel_error *gerr)
{
    return io_fail(err, status, "%s", gerr->msg[0] ? gerr->msg : gel_status_name(gerr->code));
}
