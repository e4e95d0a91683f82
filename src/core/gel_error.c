#include "gel_error.h"

#include <stdarg.h>
#include <stdio.h>

gel_status gel_fail(gel_error *err, gel_status code, double t, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        va_start(ap, fmt);
        err->code = code;
        err->t = t;
        vsnprintf(err->msg, sizeof err->msg, fmt, ap);
        va_end(ap);
    }
    return code;
}

const char *gel_status_name(gel_status code)
{
    switch (code) {
    case GEL_RETRY: return "retry with a smaller step";
    case GEL_OK: return "ok";
    case GEL_EINVAL: return "invalid argument";
    case GEL_ENOMEM: return "out of memory";
    case GEL_ESOLVE: return "linear solve failed";
    case GEL_ENEWTON: return "Newton divergence";
    case GEL_ESTEP: return "step size collapsed";
    case GEL_ENAN: return "non-finite value";
    case GEL_ENEGATIVE: return "negative volume fraction";
    case GEL_EHEIGHT: return "gel height not positive";
    case GEL_EOSCILLATION: return "growing oscillation";
    case GEL_EINTR: return "stopped between steps on request";
    case GEL_EDOMAIN: return "state outside the model's domain";
    }
    return "unknown error";
}
