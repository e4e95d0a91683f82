/* libFuzzer target for the preset reader. Any input must give either a configuration or one
 * non-empty error line, without crashing, leaking or undefined behaviour (the build adds
 * ASan/UBSan). An accepted input must also survive preset_write and a second read with the
 * same values, so the writer and the reader agree on every value they can meet. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "preset.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void require(int ok, const char *what, const char *msg)
{
    if (ok)
        return;
    fprintf(stderr, "fuzz_preset: %s: '%s'\n", what, msg);
    abort();
}

static void check_error(const preset_error *err)
{
    require(err->msg[0] != '\0', "empty error message", err->msg);
    require(strchr(err->msg, '\n') == NULL, "error message of several lines", err->msg);
    require(strncmp(err->msg, "fuzz:", 5) == 0, "error without the file name", err->msg);
}

/* The configuration written out and read back must be the same, key by key. */
static void check_round_trip(const gel_config *cfg)
{
    char *text = NULL;
    size_t len = 0;
    FILE *out = open_memstream(&text, &len);
    require(out && preset_write(out, cfg, "fuzz") == 0, "preset_write failed", "");
    fclose(out);
    FILE *in = fmemopen(text, len, "r");
    preset back;
    preset_error err = { "" };
    preset_init(&back, &err);
    require(in && preset_load_stream(&back, in, "fuzz", &err) == 0, "rereading", err.msg);
    fclose(in);
    size_t count;
    const gel_param_desc *t = gel_param_table(&count);
    for (size_t i = 0; i < count; i++) {
        double a = gel_param_get(cfg, &t[i]), b = gel_param_get(&back.cfg, &t[i]);
        require(a == b || (isnan(a) && isnan(b)), "value changed in a round trip", t[i].key);
    }
    free(text);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static preset p;  /* static: the struct is large and this runs millions of times */
    preset_error err = { "" };
    if (size == 0)
        return 0;  /* fmemopen refuses an empty buffer */
    FILE *f = fmemopen((void *)data, size, "r");
    if (!f)
        return 0;
    preset_init(&p, &err);
    int rc = preset_load_stream(&p, f, "fuzz", &err);
    fclose(f);
    if (rc == 0)
        rc = preset_check(&p, &err);
    if (rc != 0)
        check_error(&err);
    else
        check_round_trip(&p.cfg);
    return 0;
}
