#include "preset_sets.h"

#include <stdio.h>
#include <string.h>

int preset_sets_has(const preset_sets *s, const gel_param_desc *d)
{
    for (int i = 0; i < s->n; i++)
        if (s->key[i] == d)
            return 1;
    return 0;
}

void preset_sets_add(preset_sets *s, const gel_param_desc *d, const char *value,
                     const char *origin)
{
    int i = s->n++;
    s->key[i] = d;
    snprintf(s->value[i], sizeof s->value[i], "%s", value);
    snprintf(s->origin[i], sizeof s->origin[i], "%s", origin);
}

io_status preset_sets_apply(const preset_sets *s, preset *p, io_error *err)
{
    io_status st = IO_OK;
    for (int i = 0; st == IO_OK && i < s->n; i++)
        st = preset_set(p, s->key[i]->key, s->value[i], s->origin[i], err);
    return st;
}

void preset_path_beside(const char *file, const char *value, char *out, size_t size)
{
    const char *slash = strrchr(file, '/');
    int dir = value[0] == '/' || !slash ? 0 : (int)(slash - file + 1);
    snprintf(out, size, "%.*s%s", dir, file, value);
}
