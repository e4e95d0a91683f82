/* The method table's plain data (names, properties) for code that does not step: the
 * parameter table and checkpoints, and the preset fuzzers that link no solver. ode.c
 * expands the same rows with their step functions. */
#include "ode.h"

#include <string.h>

#define METHOD_NAME(id, name_, ...) { name_, id },
const gel_param_name ode_method_names[ODE_METHOD_COUNT + 1] = {
    ODE_METHODS(METHOD_NAME) { NULL, 0 }
};
#undef METHOD_NAME

#define METHOD_INFO(id, name_, adaptive_, needs_, ...) [id] = { adaptive_, needs_ },
static const struct {
    int adaptive;
    unsigned needs;
} info[ODE_METHOD_COUNT] = { ODE_METHODS(METHOD_INFO) };
#undef METHOD_INFO

static int valid(int method) { return method >= 0 && method < ODE_METHOD_COUNT; }

const char *ode_method_name(int method) { return valid(method) ? ode_method_names[method].name : NULL; }

int ode_method_find(const char *name)
{
    for (int i = 0; i < ODE_METHOD_COUNT; i++)
        if (strcmp(ode_method_names[i].name, name) == 0)
            return i;
    return -1;
}

int ode_method_adaptive(int method) { return valid(method) && info[method].adaptive; }

int ode_method_needs_split(int method)
{
    return valid(method) && (info[method].needs & ODE_NEEDS_SPLIT);
}
