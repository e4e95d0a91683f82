/* libFuzzer target for the checkpoint reader (checkpoint_parse). Any input must give either a
 * checkpoint whose sizes add up, or one non-empty error line, without crashing, leaking or
 * undefined behaviour (the build adds ASan/UBSan). A checksum stops almost every mutation at
 * the frame check, so an input whose first byte is even is first repaired: its length field
 * and trailing CRC-32 are rewritten to match, and the mutations reach the fields behind. */
/* memmem */
#define _GNU_SOURCE
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "checkpoint.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

enum { TRAILER = 15 };  /* "crc32 xxxxxxxx\n" */

static void require(int ok, const char *what, const char *msg)
{
    if (ok)
        return;
    fprintf(stderr, "fuzz_checkpoint: %s: '%s'\n", what, msg);
    abort();
}

static void repair(char *b, size_t n)
{
    if (n < TRAILER)
        return;
    char *len = memmem(b, n, "\nlength ", 8);
    char digits[17], trailer[TRAILER + 1];
    if (len && (size_t)(len - b) + 8 + 16 <= n) {
        snprintf(digits, sizeof digits, "%016zu", n);
        memcpy(len + 8, digits, 16);
    }
    snprintf(trailer, sizeof trailer, "crc32 %08lx\n",
             checkpoint_crc32(0, b, n - TRAILER) & 0xffffffffUL);
    memcpy(b + n - TRAILER, trailer, TRAILER);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size == 0)
        return 0;
    size_t n = size - 1;
    char *buf = malloc(n ? n : 1);
    require(buf != NULL, "out of memory", "");
    memcpy(buf, data + 1, n);
    if (data[0] % 2 == 0)
        repair(buf, n);
    checkpoint c;
    io_error err = { "" };
    io_status st = checkpoint_parse(buf, n, &c, &err);
    if (st == IO_OK) {
        require(c.row >= 0, "accepted a negative row", "");
        require(c.n_snap * sizeof(double) < n, "snapshot larger than the file", "");
        require(c.snap != NULL, "no snapshot", "");
        checkpoint_free(&c);
    } else {
        require(err.msg[0] != '\0', "empty error message", err.msg);
        require(strchr(err.msg, '\n') == NULL, "error message of several lines", err.msg);
    }
    free(buf);
    return 0;
}
