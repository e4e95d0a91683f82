/* The preset reader: every error path gives one line with the exact FILE:LINE prefix and
 * returns (the whole test runs in one process, so a library that printed-and-exited would
 * stop it before the final count); the shipped presets parse and set every key; presets
 * written by preset_write read back to the same values. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "preset.h"

#ifndef PRESET_DIR
#error "PRESET_DIR must name the presets/ directory"
#endif

static int failures, checks, finished;
static char tmpdir[] = "/tmp/test_preset.XXXXXX";

static void check(int ok, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void check(int ok, const char *fmt, ...)
{
    checks++;
    if (ok)
        return;
    failures++;
    va_list ap;
    va_start(ap, fmt);
    fputs("FAIL: ", stdout);
    vprintf(fmt, ap);
    fputs("\n", stdout);
    va_end(ap);
}

/* Writes text (len bytes, so that NULs can be tested) to a fresh file; returns its path. */
static const char *write_file(const char *text, size_t len)
{
    static char path[256];
    static int n;
    snprintf(path, sizeof path, "%s/case%02d.ini", tmpdir, ++n);
    FILE *f = fopen(path, "w");
    if (!f || fwrite(text, 1, len, f) != len || fclose(f) != 0) {
        printf("FAIL: cannot write %s\n", path);
        finished = 1;
        exit(1);
    }
    return path;
}

static int load_text(const char *text, size_t len, preset *p, preset_error *err,
                     const char **path)
{
    *path = write_file(text, len);
    if (preset_init(p, err))
        return -1;
    return preset_load(p, *path, err);
}

static void expect_message(const preset_error *err, const char *prefix, const char *needle,
                           const char *what)
{
    check(strncmp(err->msg, prefix, strlen(prefix)) == 0, "%s: want prefix '%s', got '%s'",
          what, prefix, err->msg);
    check(strstr(err->msg, needle) != NULL, "%s: want '%s' in '%s'", what, needle, err->msg);
    check(strchr(err->msg, '\n') == NULL, "%s: message has more than one line", what);
}

/* A preset of len bytes must fail at line with a message containing needle. */
static void expect_error_n(const char *text, size_t len, int line, const char *needle,
                           const char *what)
{
    preset p;
    preset_error err = { "" };
    const char *path;
    int rc = load_text(text, len, &p, &err, &path);
    if (rc == 0)
        rc = preset_check(&p, &err);
    check(rc == -1, "%s: accepted", what);
    char prefix[300];
    snprintf(prefix, sizeof prefix, "%s:%d: ", path, line);
    expect_message(&err, prefix, needle, what);
}

static void expect_error(const char *text, int line, const char *needle, const char *what)
{
    expect_error_n(text, strlen(text), line, needle, what);
}

static void test_lookup_errors(void)
{
    expect_error("[model]\nfoo = 1\n", 2, "unknown key 'foo' in [model]", "unknown key");
    expect_error("; c\n\n[nope]\nx = 1\n", 4, "unknown section [nope]", "unknown section");
    expect_error("gamma = 1\n", 1, "outside any [section]", "key before any section");
    expect_error("[model]\ngamma = 1\n= 2\n", 3, "missing key name", "empty key name");
    expect_error("[model]\ngamma = 1\nchi = 2\ngamma = 3\n", 4,
                 "duplicate key 'gamma' in [model] (first set on line 2)", "duplicate key");
    expect_error("[model]\ngamma = 1\n[acid]\n[model]\ngamma = 3\n", 5, "duplicate key",
                 "duplicate key in a repeated section");
    expect_error("[model]\ngamma = 1\n  chi = 2\n", 3, "indented line: remove the indentation",
                 "indented key (inih continuation)");
}

static void test_number_errors(void)
{
    expect_error("[model]\ngamma = 1.0abc\n", 2, "'1.0abc' is not a number", "trailing junk");
    expect_error("[model]\n\ngamma =\n", 3, "missing value", "empty value");
    expect_error("[model]\ngamma = nan\n", 2, "'nan' is not a finite number", "nan");
    expect_error("[model]\ngamma = inf\n", 2, "'inf' is not a finite number", "inf");
    expect_error("[model]\ngamma = -Infinity\n", 2, "not a finite number", "-infinity");
    expect_error("[model]\ngamma = 1e999\n", 2, "not a finite number", "overflow");
    expect_error("[model]\ngamma = 1,5\n", 2, "'1,5' is not a number", "decimal comma");
    expect_error("[model]\ngamma = 1 2\n", 2, "'1 2' is not a number", "two numbers");
}

static void test_range_errors(void)
{
    expect_error("[model]\nxi_c = -1\n", 2, "model.xi_c = -1 is out of range (0,",
                 "negative diffusivity");
    expect_error("[model]\nxi_a_sup = 0\n", 2, "out of range (0,", "zero diffusivity");
    expect_error("[model]\nphi_p = 1.5\n", 2, "model.phi_p = 1.5 is out of range [0, 1]",
                 "volume fraction above 1");
    expect_error("[acid]\nphi_i = -0.1\n", 2, "acid.phi_i = -0.1 is out of range [0, 1]",
                 "volume fraction below 0");
    expect_error("[grid]\ngel_cells = 10.5\n", 2, "grid.gel_cells must be an integer",
                 "non-integer cell count");
    expect_error("[event]\ntime = 30\n[run]\nt_end = 24\n", 2,
                 "event.time = 30 is beyond run.t_end = 24", "event after the end");
    expect_error("[run]\nt_end = 24\n[event]\ntime = 30\n", 4, "event.time = 30 is beyond",
                 "event after the end, set last");
    expect_error("[run]\nt_end = 0.001\n", 2, "run.output_dt = 0.01 exceeds run.t_end",
                 "cross check on a default key blames the key that was set");
}

static void test_file_and_syntax_errors(void)
{
    preset p;
    preset_error err;
    char path[300], prefix[320];
    snprintf(path, sizeof path, "%s/does-not-exist.ini", tmpdir);
    snprintf(prefix, sizeof prefix, "%s:0: ", path);
    preset_init(&p, &err);
    check(preset_load(&p, path, &err) == -1, "missing file accepted");
    expect_message(&err, prefix, "cannot open: No such file", "missing file");

    snprintf(prefix, sizeof prefix, "%s:0: ", tmpdir);
    check(preset_load(&p, tmpdir, &err) == -1, "directory accepted");
    expect_message(&err, prefix, "cannot read", "directory as preset");

    expect_error("[model]\ngamma = 1\nthis is no pair\n", 3, "syntax error", "line without =");
    expect_error("; a\n[model\ngamma = 1\n", 2, "syntax error", "unclosed section");
    expect_error("[model]\nxx\ngamma = 1\nfoo = 2\n", 2, "syntax error",
                 "syntax error before a key error");
    expect_error("[model]\nfoo = 2\nxx\n", 2, "unknown key", "key error before a syntax error");

    char long_line[400];
    snprintf(long_line, sizeof long_line, "[model]\ngamma = 1 ; %0250d\nchi = 1\n", 0);
    expect_error(long_line, 2, "longer than", "over-long line");
    expect_error_n("[model]\ngamma = 1\0\n", 18, 2, "NUL byte", "NUL byte");
}

static void test_overrides(void)
{
    preset p;
    preset_error err;
    preset_init(&p, &err);
    check(preset_apply_override(&p, "model.gamma = 4.5", &err) == 0 && p.cfg.model.gamma == 4.5,
          "override with blanks not applied: %s", err.msg);
    check(preset_apply_override(&p, "model.gamma=abc", &err) == -1, "bad override accepted");
    expect_message(&err, "--set model.gamma=abc: ", "'abc' is not a number", "override number");
    check(preset_apply_override(&p, "no.key=1", &err) == -1, "unknown override accepted");
    expect_message(&err, "--set no.key=1: ", "unknown key 'no.key'", "override key");
    check(preset_apply_override(&p, "model.gamma", &err) == -1, "override without = accepted");
    expect_message(&err, "--set model.gamma: ", "expected KEY=VALUE", "override syntax");
    check(preset_apply_override(&p, "model.phi_p=2", &err) == -1, "override range accepted");
    expect_message(&err, "--set model.phi_p=2: ", "out of range", "override range");
    check(p.cfg.model.gamma == 4.5 && p.cfg.model.phi_p == 0.04,
          "failed overrides changed the configuration");

    /* A command-line change that breaks a cross check is blamed, not the preset line. */
    char path[300];
    snprintf(path, sizeof path, "%s/weak_acid_1d", PRESET_DIR);
    preset_init(&p, &err);
    check(preset_load(&p, path, &err) == 0, "weak preset: %s", err.msg);
    check(preset_set(&p, "run.t_end", "5", "--until 5", &err) == 0, "--until: %s", err.msg);
    check(preset_check(&p, &err) == -1, "event beyond --until accepted");
    expect_message(&err, "--until 5: ", "event.time = 8.4 is beyond run.t_end = 5", "--until");
}

/* Enumerated keys by name or number; a wrong name lists the names; the render layer checks
 * its own keys (core's gel_config_check no longer does). */
static void test_named_values(void)
{
    preset p;
    preset_error err;
    preset_init(&p, &err);
    const char *text = "[solver]\nmethod = strang\nfixed_dt = 0.01\n[render]\n"
                       "gel_field = pressure\nsup_field = 1\n";
    check(preset_load(&p, write_file(text, strlen(text)), &err) == 0 &&
              p.cfg.solver.method == 5 && p.cfg.render.gel_field == GEL_RFIELD_PRESSURE &&
              p.cfg.render.sup_field == GEL_RFIELD_C,
          "names and numbers of solver.method and render fields: %s", err.msg);
    expect_error("[solver]\nmethod = rk4\n", 2,
                 "'rk4' is not one of esdirk32, bdf1, bdf2, cn, imex, strang, euler", "method name");
    expect_error("[render]\nsup_field = velocity\n", 2,
                 "'velocity' is not one of b, c, a, speed, pressure", "render field name");
    expect_error("[render]\nspeed_min = 2\nspeed_max = 1\n", 2,
                 "render.speed_min = 2 is not below render.speed_max = 1", "speed scale");
    gel_config c;
    gel_error gerr;
    gel_config_defaults(&c);
    c.render.speed_min = 2;
    check(gel_config_check(&c, NULL, &gerr) == GEL_OK &&
              gel_settings_check(&c, NULL, &gerr) != GEL_OK,
          "the speed scale is the render layer's check, not core's");
}

/* Shipped presets: parse, pass the checks, and set every key of the table. */
static void load_shipped(const char *name, preset *p)
{
    char path[300];
    preset_error err;
    snprintf(path, sizeof path, "%s/%s", PRESET_DIR, name);
    preset_init(p, &err);
    check(preset_load(p, path, &err) == 0, "%s: %s", name, err.msg);
    check(preset_check(p, &err) == 0, "%s: %s", name, err.msg);
    size_t count;
    const gel_param_desc *t = gel_param_table(&count);
    for (size_t i = 0; i < count; i++) {
        int strong = strcmp(name, "strong_acid_1d") == 0 || strcmp(name, "strong_acid") == 0;
        int unset_event = strong && strcmp(t[i].key, "event.time") == 0; /* no event */
        check(unset_event || p->line[i] > 0, "%s does not set %s", name, t[i].key);
    }
}

static int same_value(double a, double b)
{
    return a == b || (isnan(a) && isnan(b));
}

static void compare_configs(const gel_config *a, const gel_config *b, const char *what)
{
    size_t count;
    const gel_param_desc *t = gel_param_table(&count);
    for (size_t i = 0; i < count; i++)
        check(same_value(gel_param_get(a, &t[i]), gel_param_get(b, &t[i])), "%s: %s is %.17g, "
              "want %.17g", what, t[i].key, gel_param_get(a, &t[i]), gel_param_get(b, &t[i]));
}

static void test_shipped_presets(void)
{
    preset p;
    gel_config want;
    gel_config_defaults(&want);
    /* The columns' grid: the cheapest that holds every accuracy variant within 1e-4 (README
     * "Speed and accuracy"); the 2D scenes keep the default z-grid. */
    want.grid.gel_cells = 32;
    want.grid.sup_cells = 76;
    /* every shipped preset leaves the film's model to its outputs (the column: nothing to
     * choose) */
    want.model.advection = GEL_MODEL_AUTO;
    want.model.lateral_mechanics = GEL_MODEL_AUTO;
    load_shipped("strong_acid_1d", &p);
    compare_configs(&p.cfg, &want, "strong_acid_1d against gel_config_defaults() and its grid");

    FILE *f = fopen(PRESET_DIR "/strong_acid_1d", "r");
    char line[256];
    int commented_event = 0;
    while (f && fgets(line, sizeof line, f))
        commented_event |= strncmp(line, ";time =", 7) == 0;
    if (f)
        fclose(f);
    check(commented_event, "strong_acid_1d does not mention event.time (commented out)");

    load_shipped("weak_acid_1d", &p);
    want.front.phi_i = 6e-5;
    want.event.time = 8.4;
    want.event.phi_i = 3e-4;
    want.run.t_end = 24;
    want.render.frame_every = 0.1; /* Movie S2's frame interval */
    compare_configs(&p.cfg, &want, "weak_acid_1d");

    gel_config_defaults(&want); /* the 2D scenes: model.md's Gaussian front, the default grid */
    want.dimension = 2;
    want.front.Gamma = 8000;
    want.front.z0 = 1.04158;
    want.front.dip_depth = 0.03158;
    want.front.dip_width = 0.02;
    want.model.advection = GEL_MODEL_AUTO; /* chosen by what a run shows (model_choice.h) */
    want.model.lateral_mechanics = GEL_MODEL_AUTO;
    want.grid.nx = 176; /* within 1e-4 in h of a converged run (the preset's comment) */
    load_shipped("strong_acid", &p);
    compare_configs(&p.cfg, &want, "strong_acid");
    want.grid.nx = 128;
    load_shipped("weak_acid", &p);
    want.front.phi_i = 6e-5;
    want.event.time = 8.4;
    want.event.phi_i = 3e-4;
    want.run.t_end = 24;
    want.render.frame_every = 0.1;
    compare_configs(&p.cfg, &want, "weak_acid");
}

/* preset_write, then preset_load, gives back every value; lines fit inih's buffer. */
static void round_trip(const gel_config *cfg, const char *what)
{
    char path[300], line[512];
    snprintf(path, sizeof path, "%s/written.ini", tmpdir);
    FILE *f = fopen(path, "w");
    check(f && preset_write(f, cfg, "a title\nover two lines") == 0, "%s: write", what);
    if (f)
        fclose(f);
    f = fopen(path, "r");
    while (f && fgets(line, sizeof line, f))
        check(strlen(line) < 198, "%s: written line too long: %s", what, line);
    if (f)
        fclose(f);
    preset p;
    preset_error err;
    preset_init(&p, &err);
    check(preset_load(&p, path, &err) == 0, "%s: reading back: %s", what, err.msg);
    compare_configs(&p.cfg, cfg, what);
}

static void test_write(void)
{
    gel_config cfg;
    gel_config_defaults(&cfg);
    round_trip(&cfg, "defaults");
    cfg.event.time = 8.4;
    cfg.model.lateral_mechanics = GEL_MODEL_AUTO; /* written and read back as a name */
    cfg.model.gamma = 1.0 / 3.0;
    cfg.solver.atol = 1.2345678901234567e-11;
    cfg.grid.gel_cells = 1234;
    cfg.solver.method = 4;
    cfg.render.sup_field = GEL_RFIELD_A;
    round_trip(&cfg, "odd values");
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    check(f && preset_write(f, &cfg, "t") == 0, "write to memory");
    if (f)
        fclose(f);
    check(text && strstr(text, "\nmethod = imex ; -: time integrator") &&
              strstr(text, "; one of esdirk32, bdf1, bdf2, cn, imex, strang, euler\n") &&
              strstr(text, "\nsup_field = a ; ") && strstr(text, "\ngel_field = b ; "),
          "written presets name enumerated values and list the names");
    free(text);
}

static void test_blame_fallback(void)
{
    preset p;
    preset_error err;
    preset_init(&p, &err);
    snprintf(p.file, sizeof p.file, "x.ini");
    preset_blame(&p, "model.gamma", "model.gamma is wrong", &err);
    check(strcmp(err.msg, "x.ini:0: model.gamma is wrong") == 0, "fallback blame: %s", err.msg);
}

/* The library must never exit: an exit before the end of main is a failure, even exit(0). */
static void exit_guard(void)
{
    if (!finished) {
        printf("FAIL: the process exited before the end of the test\n");
        fflush(stdout);
        _exit(1);
    }
}

int main(void)
{
    atexit(exit_guard);
    if (!mkdtemp(tmpdir)) {
        perror("mkdtemp");
        finished = 1;
        return 1;
    }
    test_lookup_errors();
    test_number_errors();
    test_range_errors();
    test_file_and_syntax_errors();
    test_overrides();
    test_named_values();
    test_shipped_presets();
    test_write();
    test_blame_fallback();
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
    if (system(cmd) != 0)
        printf("note: could not remove %s\n", tmpdir);
    printf("%d of %d checks failed\n", failures, checks);
    finished = 1;
    return failures ? 1 : 0;
}
