/* The output table (output_table.h) against what it drives: every gel_outputs field has
 * exactly one row, the CSV header and a row come out as the project's contract fixes them,
 * and docs/user_guide.md holds the column table generated from it; the same for the profiles' table
 * (profiles.h): a column for every species, the file it writes, docs/user_guide.md's list.
 * Usage: test_outputs docs/user_guide.md   (test_outputs --readme-block prints the block to paste) */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csv.h"
#include "output_table.h"
#include "profiles.h"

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

/* The user guide's column table, one line per row, from the output table. */
static void readme_block(FILE *f)
{
    size_t n;
    const gel_output_desc *t = gel_output_table(&n);
    fputs("| column | unit | meaning: how computed |\n|---|---|---|\n", f);
    for (size_t i = 0; i < n; i++)
        fprintf(f, "| `%s` | %s | %s: %s |\n", t[i].name, t[i].unit, t[i].meaning, t[i].computed);
}

/* The user guide's list of the --profiles columns, from their table. */
static void readme_profiles_block(FILE *f)
{
    size_t n;
    const profile_column *t = profiles_table(&n);
    fputs("| scene | column | unit | meaning |\n|---|---|---|---|\n", f);
    for (size_t i = 0; i < n; i++)
        fprintf(f, "| %s | `%s` | %s | %s |\n",
                t[i].dimension == 3 ? "1D finite" : t[i].dimension == 2 ? "2D" : "1D", t[i].name,
                t[i].unit, t[i].meaning);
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
                      .h_max = 0.95, .x_h_max = 1234.375, .qz_interface = -2.5e-5 };
    gel_stats st = { .steps = 1234, .dt = 1.0 / 7 };
    io_error err;
    check(f && csv_write_header(f, "tmp", &err) == IO_OK &&
          csv_write_row(f, "tmp", &o, &st, &err) == IO_OK, "csv write");
    char want[512];
    snprintf(want, sizeof want, "t,h,bound_cu,cu_total,acid_total,p_avg,bound_acid,c_interface,"
             "h_max,x_h_max,qz_interface,steps,dt\n%.12g,%.12g,%.12g,%.12e,%.12e,%.12g,%.12g,"
             "%.12g,%.12g,%.12g,%.12g,%ld,%.6e\n", o.t, o.h, o.bound_cu, o.cu_total, o.acid_total,
             o.p_avg, o.bound_acid, o.c_interface, o.h_max, o.x_h_max, o.qz_interface, st.steps,
             st.dt);
    rewind(f);
    char *got = slurp(f);
    check(got && strcmp(got, want) == 0, "CSV:\n%s\nwant:\n%s", got ? got : "", want);
    free(got);
    fclose(f);
}

/* Every species of the default chemistry has its 1D profile column. */
static void test_profile_columns(void)
{
    size_t n;
    const profile_column *t = profiles_table(&n);
    const gel_chemistry *ch = gel_chemistry_default();
    for (int k = 0; k < ch->n; k++) {
        int found = 0;
        for (size_t i = 0; i < n; i++)
            found += t[i].dimension == 1 && strcmp(t[i].name, ch->sp[k].name) == 0;
        check(found == 1, "species %s has %d 1D profile columns, want 1", ch->sp[k].name, found);
    }
    for (size_t i = 0; i < n; i++)
        check(t[i].name && t[i].unit && t[i].meaning && t[i].dimension >= 1 && t[i].dimension <= 3,
              "profile column %zu: a text is missing", i);
}

/* A snapshot of 2 x points over 2 gel cells and 1 supernatant cell, value by value. */
static void fill_fields(gel_fields *f)
{
    for (int i = 0; i < 2; i++) {
        f->uz[2 * 2 + i] = -0.1 * (i + 1);              /* h = 0.9, 0.8 */
        f->vx_top[i] = 0.5 - i;
        f->vz_top[i] = 0.25;
        for (int k = 0; k < f->chem->n; k++)
            for (int j = 0; j < gel_fields_species_rows(f, k); j++)
                f->sp[k][2 * j + i] = 0.01 * (k + 1) + 0.001 * j;
    }
}

static void test_profiles_file(void)
{
    double face[] = { 0, 0.5, 1, 2 }, center[] = { 0.25, 0.75, 1.5 }, width[] = { 0.5, 0.5, 1 };
    gel_grid1d z = { .n_gel = 2, .n_sup = 1, .n = 3, .face = face, .center = center,
                     .width = width };
    gel_fields f;
    gel_error gerr;
    if (gel_fields_alloc(&f, 2, 8.0, &z, gel_chemistry_default(), &gerr) != GEL_OK) {
        check(0, "fields: %s", gerr.msg);
        return;
    }
    fill_fields(&f);
    f.t = 0.5;
    char path[] = "/tmp/test_outputs_XXXXXX";
    FILE *tmp = fdopen(mkstemp(path), "r");
    profiles *p;
    io_error err;
    check(tmp && profiles_open(path, 2, -1, &p, &err) == IO_OK &&
          profiles_write(p, &f, &err) == IO_OK && profiles_close(&p, &err) == IO_OK,
          "profiles: %s", err.msg);
    char *got = tmp ? slurp(tmp) : NULL;
    /* b (species 2) 0.03, 0.031 over cells of width 0.5; beta 0.04, 0.041 */
    const char *want = "t,x,h,bound_cu,bound_acid,vx_interface,vz_interface\n"
                       "0.5,0,0.9,0.0305,0.0405,0.5,0.25\n"
                       "0.5,4,0.8,0.0305,0.0405,-0.5,0.25\n";
    check(got && strcmp(got, want) == 0, "profiles file:\n%s\nwant:\n%s", got ? got : "", want);
    free(got);
    if (tmp)
        fclose(tmp);
    remove(path);
    gel_fields_free(&f);
}

/* README.md must hold the block that fn prints. */
static void check_in_readme(const char *path, const char *readme, void (*fn)(FILE *),
                            const char *what)
{
    FILE *g = tmpfile();
    check(g != NULL, "tmpfile");
    if (!g)
        return;
    fn(g);
    rewind(g);
    char *block = slurp(g);
    check(readme && block && strstr(readme, block),
          "%s does not hold the %s; paste this (test_outputs --readme-block):\n%s", path, what,
          block ? block : "");
    free(block);
    fclose(g);
}

static void test_readme(const char *path)
{
    FILE *f = fopen(path, "r");
    check(f != NULL, "cannot open %s", path);
    if (!f)
        return;
    char *readme = slurp(f);
    check_in_readme(path, readme, readme_block, "column table of src/core/output_table.c");
    check_in_readme(path, readme, readme_profiles_block,
                    "--profiles column table of src/io/profiles.c");
    free(readme);
    fclose(f);
}

/* csv_format_double against snprintf: the table's formats, values over every scale, the
 * ties and decade edges where its fast path must give way, and a few specials. */
static void test_format_double(void)
{
    const char *formats[] = { "%.12g", "%.12e", "%.6e", "%.9g", "%.1g", "%.0e", "%g", "%.3f" };
    const double special[] = { 0.0, -0.0, 1.0, 0.5, 0.05, 0.25, 1e-5, 1e-4, 9.9999999999995e-5,
                               999999999999.5, 99999.95, 120000000000.0, 100.0, 1e-4 * 3, 0.00012345678901250, 1e300, -1e-300,
                               5e-324, INFINITY, -INFINITY, NAN, 0.905700751011, -0.8 };
    unsigned long long seed = 12345;
    char want[64], got[64];
    for (size_t f = 0; f < sizeof formats / sizeof formats[0]; f++)
        for (int i = 0; i < 40000; i++) {
            double x;
            if (i < (int)(sizeof special / sizeof special[0])) {
                x = special[i];
            } else {
                seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
                double u = (double)(seed >> 11) / 9007199254740992.0;
                x = (seed & 1 ? -1 : 1) * u * pow(10.0, (double)((int)(seed >> 3 & 63) - 32));
                if (i % 4 == 0)  /* a short decimal: its digits end in a tie or in zeros */
                    x = round(u * 1e6) / pow(10.0, (double)(seed >> 5 & 15));
            }
            int nw = snprintf(want, sizeof want, formats[f], x);
            int ng = csv_format_double(got, sizeof got, formats[f], x);
            check(nw == ng && strcmp(want, got) == 0, "csv_format_double(%s, %.17g): %s, not %s",
                  formats[f], x, got, want);
            nw = snprintf(want, 8, formats[f], x);  /* cut short like snprintf */
            ng = csv_format_double(got, 8, formats[f], x);
            check(nw == ng && strcmp(want, got) == 0, "csv_format_double(8 bytes, %s, %.17g): %s, "
                  "not %s", formats[f], x, got, want);
        }
}

int main(int argc, char **argv)
{
    if (argc == 2 && strcmp(argv[1], "--readme-block") == 0) {
        readme_block(stdout);
        fputc('\n', stdout);
        readme_profiles_block(stdout);
        return 0;
    }
    if (argc != 2) {
        fprintf(stderr, "usage: test_outputs docs/user_guide.md | --readme-block\n");
        return 2;
    }
    test_coverage();
    test_format_double();
    test_csv();
    test_profile_columns();
    test_profiles_file();
    test_readme(argv[1]);
    printf("%d failures\n", failures);
    return failures ? 1 : 0;
}
