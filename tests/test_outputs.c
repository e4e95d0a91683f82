/* The output table (output_table.h) against what it drives: every gel_outputs field has
 * exactly one row, the CSV header and a row come out as the project's contract fixes them,
 * and README.md holds the column table generated from it.
 * Usage: test_outputs README.md   (test_outputs --readme-block prints the block to paste) */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csv.h"
#include "output_table.h"

static int failures;

static void check(int ok, const char *fmt, ...)
{
    if (ok)
        return;
    va_list ap;
    va_start(ap, fmt);
    fputs("FAIL: ", stdout);
    vprintf(fmt, ap);
    fputc('\n', stdout);
    va_end(ap);
    failures++;
}

/* The README's column table, one line per row, from the output table. */
static void readme_block(FILE *f)
{
    size_t n;
    const gel_output_desc *t = gel_output_table(&n);
    fputs("| column | unit | meaning: how computed |\n|---|---|---|\n", f);
    for (size_t i = 0; i < n; i++)
        fprintf(f, "| `%s` | %s | %s: %s |\n", t[i].name, t[i].unit, t[i].meaning, t[i].computed);
}

static char *slurp(FILE *f)
{
    size_t cap = 1 << 16, len = 0;
    char *buf = malloc(cap);
    for (size_t got; buf && (got = fread(buf + len, 1, cap - len - 1, f)) > 0;) {
        len += got;
        char *more = len + 1 == cap ? realloc(buf, cap *= 2) : buf;
        if (!more)
            free(buf);
        buf = more;
    }
    if (buf)
        buf[len] = '\0';
    return buf;
}

static void test_coverage(void)
{
    size_t n;
    const gel_output_desc *t = gel_output_table(&n);
    int seen[sizeof(gel_outputs) / sizeof(double)] = { 0 };
    for (size_t i = 0; i < n; i++) {
        check(t[i].name && t[i].unit && t[i].meaning && t[i].computed && t[i].format,
              "row %zu: a text is missing", i);
        if (t[i].source == GEL_OUT_FROM_OUTPUTS)
            seen[t[i].offset / sizeof(double)]++;
    }
    for (size_t k = 0; k < sizeof seen / sizeof seen[0]; k++)
        check(seen[k] == 1, "gel_outputs field %zu has %d rows, want 1", k, seen[k]);
}

/* The header and a row, byte for byte as the CSV has always been written. */
static void test_csv(void)
{
    FILE *f = tmpfile();
    gel_outputs o = { .t = 0.25, .h = 0.9057123456789, .bound_cu = 0.0123, .bound_acid = 1.0 / 3,
                      .cu_total = 0.0181, .acid_total = 2.5e-3, .p_avg = -0.8, .c_interface = 1e-7,
                      .qz_interface = -2.5e-5 };
    gel_stats st = { .steps = 1234, .dt = 1.0 / 7 };
    io_error err;
    check(f && csv_write_header(f, "tmp", &err) == IO_OK &&
          csv_write_row(f, "tmp", &o, &st, &err) == IO_OK, "csv write");
    char want[512];
    snprintf(want, sizeof want, "t,h,bound_cu,cu_total,acid_total,p_avg,bound_acid,c_interface,"
             "steps,dt,qz_interface\n%.12g,%.12g,%.12g,%.12e,%.12e,%.12g,%.12g,%.12g,%ld,%.6e,%.12g\n",
             o.t, o.h, o.bound_cu, o.cu_total, o.acid_total, o.p_avg, o.bound_acid,
             o.c_interface, st.steps, st.dt, o.qz_interface);
    rewind(f);
    char *got = slurp(f);
    check(got && strcmp(got, want) == 0, "CSV:\n%s\nwant:\n%s", got ? got : "", want);
    free(got);
    fclose(f);
}

static void test_readme(const char *path)
{
    FILE *f = fopen(path, "r"), *g = tmpfile();
    check(f && g, "cannot open %s", path);
    if (!f || !g)
        return;
    char *readme = slurp(f);
    readme_block(g);
    rewind(g);
    char *block = slurp(g);
    check(readme && block && strstr(readme, block),
          "%s does not hold the column table of src/core/output_table.c; paste this "
          "(test_outputs --readme-block):\n%s", path, block ? block : "");
    free(readme);
    free(block);
    fclose(f);
    fclose(g);
}

int main(int argc, char **argv)
{
    if (argc == 2 && strcmp(argv[1], "--readme-block") == 0) {
        readme_block(stdout);
        return 0;
    }
    if (argc != 2) {
        fprintf(stderr, "usage: test_outputs README.md | --readme-block\n");
        return 2;
    }
    test_coverage();
    test_csv();
    test_readme(argv[1]);
    printf("%d failures\n", failures);
    return failures ? 1 : 0;
}
