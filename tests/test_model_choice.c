/* The model choice (model_choice.h): auto options resolve to the cheapest film model that
 * holds every kind an output shows; explicit settings are kept and warned about; the column
 * has nothing to choose; named values read back. */
#include <stdio.h>
#include <string.h>

#include "gel_config.h"
#include "model_choice.h"

static int failures;

#define CHECK(cond, ...)                   \
    do {                                   \
        if (!(cond)) {                     \
            printf("FAIL: " __VA_ARGS__);  \
            printf("\n");                  \
            failures++;                    \
        }                                  \
    } while (0)

static gel_config film(int lateral, int advection)
{
    gel_config c;
    gel_config_defaults(&c);
    c.dimension = 2;
    c.model.lateral_mechanics = lateral;
    c.model.advection = advection;
    return c;
}

/* auto, auto against one output showing `kinds`: the model it resolves to. */
static void expect_auto(unsigned kinds, int lateral, int advection, const char *what)
{
    gel_config c = film(GEL_MODEL_AUTO, GEL_MODEL_AUTO);
    gel_shown out = { "--out", kinds };
    gel_model_choice mc;
    gel_model_resolve(&c, &out, 1, &mc);
    CHECK(c.model.lateral_mechanics == lateral && c.model.advection == advection,
          "%s: resolved to lateral %d, advection %d; want %d, %d", what,
          c.model.lateral_mechanics, c.model.advection, lateral, advection);
    CHECK(mc.n_warnings == 0, "%s: auto gave %d warnings ('%s')", what, mc.n_warnings,
          mc.n_warnings ? mc.warning[0] : "");
    CHECK(mc.was_auto[0] && mc.was_auto[1], "%s: the choice forgot that both were auto", what);
}

static void test_auto(void)
{
    expect_auto(GEL_SHOWS_H | GEL_SHOWS_B, 0, 0, "h and b (a sweep)");
    expect_auto(GEL_SHOWS_H | GEL_SHOWS_B | GEL_SHOWS_P | GEL_SHOWS_SPECIES, 0, 0, "no flow");
    expect_auto(GEL_SHOWS_FLOW, 1, 0, "the flow (--summary)");
    expect_auto(GEL_SHOWS_U, 1, 0, "the mesh (--frames)");
    expect_auto(GEL_SHOWS_ALL, 1, 0, "every kind (--vtk)");
    expect_auto(0, 0, 0, "nothing shown");

    gel_config c = film(GEL_MODEL_AUTO, GEL_MODEL_AUTO);
    gel_model_resolve(&c, NULL, 0, NULL);  /* a caller that does not say: every kind */
    CHECK(c.model.lateral_mechanics == 1 && c.model.advection == 0,
          "NULL outputs resolved to %d, %d; want the full film without advection",
          c.model.lateral_mechanics, c.model.advection);
}

/* The outputs that ruled the reduced film out are named, with the measured error. */
static void test_because(void)
{
    gel_config c = film(GEL_MODEL_AUTO, GEL_MODEL_AUTO);
    gel_shown out[] = { { "--csv", GEL_SHOWS_H }, { "--summary", GEL_SHOWS_FLOW } };
    gel_model_choice mc;
    char line[GEL_MODEL_TEXT_MAX + 64];
    gel_model_resolve(&c, out, 2, &mc);
    gel_model_describe(&c, &mc, line, sizeof line);
    CHECK(strstr(line, "full Biot film") && strstr(line, "--summary") && !strstr(line, "--csv"),
          "the description names --summary alone as the reason: '%s'", line);
    CHECK(strstr(line, "86 %") && strstr(line, "0.07 tau"),
          "the description quotes the reduced film's flow error: '%s'", line);
}

static void test_explicit(void)
{
    /* reduced film, explicitly, with the flow shown: kept, one warning naming both outputs */
    gel_config c = film(0, GEL_MODEL_AUTO);
    gel_shown out[] = { { "--frames", GEL_SHOWS_FLOW | GEL_SHOWS_U }, { "--csv", GEL_SHOWS_FLOW },
                        { "--profiles", GEL_SHOWS_H } };
    gel_model_choice mc;
    gel_model_resolve(&c, out, 3, &mc);
    CHECK(c.model.lateral_mechanics == 0, "an explicit reduced film was replaced");
    CHECK(c.model.advection == 0, "advection auto beside an explicit reduced film: %d, want 0 "
          "(advection holds no more than the reduced film already does)", c.model.advection);
    CHECK(mc.n_warnings == 2, "%d warnings, want 2 (the flow, the displacement)", mc.n_warnings);
    CHECK(mc.n_warnings > 0 && strstr(mc.warning[0], "--frames, --csv show the flow") &&
          !strstr(mc.warning[0], "--profiles"), "warning: '%s'", mc.warning[0]);
    CHECK(mc.n_warnings > 1 && strstr(mc.warning[1], "--frames shows the displacement"),
          "second warning: '%s'", mc.n_warnings > 1 ? mc.warning[1] : "");

    /* an explicit setting that holds what is shown: honoured, silent */
    c = film(GEL_MODEL_AUTO, 1);
    gel_shown hb = { "--sweep", GEL_SHOWS_H | GEL_SHOWS_B };
    gel_model_resolve(&c, &hb, 1, &mc);
    CHECK(c.model.lateral_mechanics == 0 && c.model.advection == 1 && mc.n_warnings == 0,
          "advection on, h and b shown: %d, %d with %d warnings; want the reduced film with "
          "advection, none", c.model.lateral_mechanics, c.model.advection, mc.n_warnings);
}

static void test_column(void)
{
    gel_config c;
    gel_config_defaults(&c);
    c.model.lateral_mechanics = c.model.advection = GEL_MODEL_AUTO;
    gel_shown all = { "--vtk", GEL_SHOWS_ALL };
    gel_model_choice mc;
    gel_model_resolve(&c, &all, 1, &mc);
    CHECK(mc.n_warnings == 0 && !gel_model_has_auto(&c), "the column has nothing to choose");
    CHECK(strcmp(gel_model_name(&c), "column") == 0, "the column is named '%s'", gel_model_name(&c));
}

static void test_keep(void)
{
    gel_config running = film(0, 0), want = film(GEL_MODEL_AUTO, 1);
    gel_model_keep(&want, &running);
    CHECK(want.model.lateral_mechanics == 0 && want.model.advection == 1,
          "keep: %d, %d; want the running reduced film, advection as asked",
          want.model.lateral_mechanics, want.model.advection);
}

static void test_names(void)
{
    const gel_param_desc *d = gel_core_param_find("model.lateral_mechanics");
    double v = 7;
    gel_config c = film(1, 1);
    gel_error err;
    CHECK(d && d->names, "model.lateral_mechanics has named values");
    if (!d)
        return;
    CHECK(gel_param_name_value(d, "auto", &v) == 0 && v == GEL_MODEL_AUTO, "'auto' reads %g", v);
    CHECK(gel_param_name_value(d, "reduced", &v) == 0 && v == 0, "'reduced' reads %g", v);
    CHECK(gel_param_name_value(d, "Full", &v) != 0, "names match exactly ('Full')");
    CHECK(strcmp(gel_param_value_name(d, 1), "full") == 0, "1 is written 'full'");
    CHECK(gel_param_set(&c, d, 2, &err) != GEL_OK && strstr(err.msg, "auto, reduced, full"),
          "2 is refused naming the values: '%s'", err.msg);
    d = gel_core_param_find("model.advection");
    CHECK(d && gel_param_name_value(d, "off", &v) == 0 && v == 0, "advection 'off' reads 0");
}

int main(void)
{
    test_auto();
    test_because();
    test_explicit();
    test_column();
    test_keep();
    test_names();
    if (failures)
        return 1;
    printf("model_choice: every check passed\n");
    return 0;
}
