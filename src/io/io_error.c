#include "io_error.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

void io_escape(char *msg, size_t size)
{
    char copy[IO_MSG_MAX];
    size_t out = 0;
    snprintf(copy, sizeof copy, "%s", msg);
    for (const unsigned char *s = (const unsigned char *)copy; *s && out + 1 < size; s++) {
        char esc[8];
        if (*s == '\n' || *s == '\r' || *s == '\t')
            snprintf(esc, sizeof esc, "\\%c", *s == '\n' ? 'n' : *s == '\r' ? 'r' : 't');
        else if (*s < 0x20 || *s == 0x7f)
            snprintf(esc, sizeof esc, "\\x%02x", *s);
        else
            esc[0] = (char)*s, esc[1] = '\0';
        size_t n = strlen(esc);
        if (out + n >= size)
            break;
        memcpy(msg + out, esc, n);
        out += n;
    }
    msg[out] = '\0';
}

io_status io_fail(io_error *err, io_status status, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err->msg, sizeof err->msg, fmt, ap);
        va_end(ap);
        io_escape(err->msg, sizeof err->msg);
    }
    return status;
}

io_status io_from_gel(io_error *err, io_status status, const gel_error *gerr)
{
    return io_fail(err, status, "%s", gerr->msg[0] ? gerr->msg : gel_status_name(gerr->code));
}
