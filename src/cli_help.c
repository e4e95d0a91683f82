#include "cli_help.h"

#include <jansson.h>
#include <math.h>
#include <string.h>

#include "gel_config.h"
#include "output_table.h"
#include "profiles.h"
#include "tui.h"

/* The options that print something and exit: the usage's last line rather than its first. */
static const char *const QUERIES[] = { "help", "help-keys", "man", "list-presets", "version" };

/* Paragraphs shared by --help and the manual. */
static const char DESCRIPTION[] =
    "Simulates the swelling of a copper-loaded polyacrylate gel under acid: the 1D column "
    "(presets *_1d) or the 2D periodic film (strong_acid, weak_acid). PRESET is a file or, "
    "when there is no such file, the name of a preset shipped with gelview (see "
    "--list-presets).";
/* The subcommands, each with its synopsis and what it does (their options: SUBCOMMAND
 * --help). */
static const char *const SUBCOMMANDS[][2] = {
    { "gelview sweep [--output FILE] [--threads N] [--jobs N | --sbatch | --collect] SWEEPFILE",
      "runs every point of a sweep file (a base preset, [set] keys, [axes] of values) and "
      "writes one CSV row of the --summary quantities per point, resumable, on every core or "
      "as jobs for GNU parallel and Slurm arrays" },
    { "gelview fit FITFILE [-o RESULT.json]",
      "fits preset keys to a measured curve (columns t, h, optional sigma_h, bound_cu, "
      "sigma_bound_cu) by weighted least squares (Levenberg-Marquardt), with standard errors, "
      "95 % intervals, correlations and identifiability flags; writes the fitted preset, the "
      "residuals and a chart" },
    { "gelview optimize OPTFILE [-o RESULT.json]",
      "finds the preset values that maximize or minimize a --summary quantity under "
      "constraints on others (a global search, then a local polish)" },
};
static const char *const EXAMPLES[][2] = {
    { "gelview presets/strong_acid", "the control panel on the paper's 2D film (Movie S1)" },
    { "gelview --headless strong_acid_1d --csv h.csv",
      "the 1 M column's time series (a shipped preset by name)" },
    { "gelview --headless strong_acid_1d --set model.nu=300 --summary -",
      "the derived quantities with a stronger diffusio-phoresis, as JSON on standard output" },
    { "gelview --headless strong_acid --frames frames --movie s1.mp4",
      "Movie S1's frames and movie" },
    { "gelview --headless strong_acid --vtk vtk", "VTK files for ParaView (open vtk/gel.pvd)" },
    { "gelview sweep presets/sweeps/regime_phi_nu.ini", "the regime map over acid and nu" },
    { "gelview --help-keys --json", "every preset key as JSON" },
};
static const char *const EXIT_STATUS[][2] = {
    { "0", "done" },
    { "1", "the run failed (the CSV keeps the rows so far)" },
    { "2", "bad usage or input (one line FILE:LINE: message on stderr, nothing written)" },
    { "130, 143", "stopped by SIGINT/SIGTERM with --checkpoint (the checkpoint written)" },
};
static const char CENTRE_BAND[] =
    "In 2D, h, bound_cu, bound_acid, p_avg and c_interface are the centre band's, x/Lambda = "
    "0.5 +- 1e-4 (the paper's Fig. 2 definition of h); h_max and x_h_max are the whole "
    "film's.";
static const char *const PROFILE_SCENES[] = { "", "1D, one line per cell centre z",
                                              "2D, one line per x point" };
static const char PRESETS[] =
    "A preset is an INI file: '[section]' headers, then 'name = value ; comment'. Key 'name' "
    "in section [sec] is the key sec.name of --set; absent keys keep their default. Without "
    "event.time there is no acid-replacement event. Units: lengths in H (gel thickness), time "
    "in tau, stresses in pbar, concentrations as volume fractions.";

static int is_query(const cli_option *o)
{
    for (size_t i = 0; i < sizeof QUERIES / sizeof QUERIES[0]; i++)
        if (strcmp(o->name, QUERIES[i]) == 0)
            return 1;
    return 0;
}

/* Words of text from column *col on, wrapped before column 80 to lines indented by indent;
 * *col ends where the text ends. */
static void print_wrapped(FILE *f, const char *text, int *col, int indent)
{
    while (*text) {
        int n = (int)strcspn(text, " ");
        if (*col > indent && *col + 1 + n > 79) {
            fprintf(f, "\n%*s", indent, "");
            *col = indent;
        } else if (*col > indent) {
            fputc(' ', f);
            (*col)++;
        }
        fprintf(f, "%.*s", n, text);
        *col += n;
        text += n + (text[n] == ' ');
    }
}

static void print_paragraph(FILE *f, const char *text)
{
    int col = 0;
    print_wrapped(f, text, &col, 0);
    fputs("\n\n", f);
}

/* "--csv FILE" or "-c, --csv FILE". */
static void option_form(const cli_option *o, int with_short, char *buf, size_t size)
{
    char s[8] = "";
    if (with_short && o->short_name)
        snprintf(s, sizeof s, "-%c, ", o->short_name);
    snprintf(buf, size, "%s--%s%s%s", s, o->name, o->arg ? " " : "", o->arg ? o->arg : "");
}

/* The options of a run as "[--csv FILE] [--set KEY=VALUE]... ", wrapped from *col. */
static void print_run_options(FILE *f, const cli_doc *d, int *col, int indent)
{
    for (size_t i = 0; i < d->n_options; i++) {
        const cli_option *o = &d->options[i];
        char form[64], item[80];
        if (is_query(o) || strcmp(o->name, "headless") == 0)
            continue;
        option_form(o, 0, form, sizeof form);
        snprintf(item, sizeof item, "[%s]%s", form, strcmp(o->name, "set") == 0 ? "..." : "");
        print_wrapped(f, item, col, indent);
    }
}

static void print_queries(FILE *f, const char *separator)
{
    for (size_t i = 0; i < sizeof QUERIES / sizeof QUERIES[0]; i++)
        fprintf(f, "%s--%s", i ? separator : "", QUERIES[i]);
}

static void print_usage(FILE *f, const cli_doc *d)
{
    int col = fprintf(f, "Usage: gelview --headless PRESET");
    print_run_options(f, d, &col, 15);
    fputs("\n       gelview PRESET [OPTION]...   (on a terminal: the control panel)\n"
          "       gelview sweep SWEEPFILE   (one CSV row per run: gelview sweep --help)\n"
          "       gelview fit FITFILE       (preset values from data: gelview fit --help)\n"
          "       gelview optimize OPTFILE  (the best gel: gelview optimize --help)\n"
          "       gelview ", f);
    print_queries(f, " | ");
    fputc('\n', f);
}

static void print_options(FILE *f, const cli_doc *d)
{
    fputs("Options:\n", f);
    for (size_t i = 0; i < d->n_options; i++) {
        char form[64];
        option_form(&d->options[i], 1, form, sizeof form);
        int col = fprintf(f, "  %-21s ", form);
        if (col > 24) {
            fprintf(f, "\n%24s", "");
            col = 24;
        }
        print_wrapped(f, d->options[i].help, &col, 24);
        fputc('\n', f);
    }
}

/* The CSV columns, from the output table: name, unit and meaning. */
static void print_columns(FILE *f)
{
    size_t count;
    const gel_output_desc *t = gel_output_table(&count);
    fputs("CSV columns (how each is computed: man gelview, or docs/user_guide.md):\n", f);
    for (size_t i = 0; i < count; i++) {
        char head[64];
        snprintf(head, sizeof head, "  %-12s %s", t[i].name, t[i].unit);
        int col = fprintf(f, "%-36s", head);
        print_wrapped(f, t[i].meaning, &col, 36);
        fputc('\n', f);
    }
}

/* The --profiles columns of one dimension: name, unit and meaning. */
static void print_profile_columns(FILE *f, int dimension)
{
    size_t count;
    const profile_column *t = profiles_table(&count);
    fprintf(f, "Profile columns (--profiles), %s:\n", PROFILE_SCENES[dimension]);
    for (size_t i = 0; i < count; i++) {
        if (t[i].dimension != dimension)
            continue;
        char head[64];
        snprintf(head, sizeof head, "  %-12s %s", t[i].name, t[i].unit);
        int col = fprintf(f, "%-36s", head);
        print_wrapped(f, t[i].meaning, &col, 36);
        fputc('\n', f);
    }
}

void cli_print_help(FILE *f, const cli_doc *d)
{
    print_usage(f, d);
    fputc('\n', f);
    print_paragraph(f, DESCRIPTION);
    print_options(f, d);
    fputs("\nExit status:\n", f);
    for (size_t i = 0; i < sizeof EXIT_STATUS / sizeof EXIT_STATUS[0]; i++) {
        int col = fprintf(f, "  %-9s", EXIT_STATUS[i][0]);
        print_wrapped(f, EXIT_STATUS[i][1], &col, 11);
        fputc('\n', f);
    }
    fputc('\n', f);
    print_paragraph(f, PRESETS);
    print_columns(f);
    fputc('\n', f);
    print_paragraph(f, CENTRE_BAND);
    print_profile_columns(f, 1);
    fputc('\n', f);
    print_profile_columns(f, 2);
    fputs("\nEvery preset key with its unit, range and default: gelview --help-keys.\n", f);
}

/* "[0, 1000]", "(0, 1e+06]" or "integer 1..2". */
static void format_range(const gel_param_desc *p, char *buf, size_t size)
{
    if (p->type == GEL_PARAM_INT)
        snprintf(buf, size, "integer %g..%g", p->min, p->max);
    else
        snprintf(buf, size, "%s%g, %g]", p->min_exclusive ? "(" : "[", p->min, p->max);
}

/* "5.2389" or "unset". */
static void format_default(const gel_config *def, const gel_param_desc *p, char *buf,
                           size_t size)
{
    double v = gel_param_get(def, p);
    if (isnan(v))
        snprintf(buf, size, "unset");
    else if (gel_param_value_name(p, v))
        snprintf(buf, size, "%s", gel_param_value_name(p, v));
    else
        snprintf(buf, size, "%g", v);
}

/* The key's help, and for an enumerated key the names it takes (as preset_write says). */
static void format_meaning(const gel_param_desc *p, char *buf, size_t size)
{
    char names[120];
    gel_param_names_list(p, names, sizeof names);
    snprintf(buf, size, "%s%s%s", p->help, names[0] ? "; one of " : "", names);
}

/* One key a line: key, unit, range, default, then its meaning wrapped below. */
void cli_print_keys(FILE *f)
{
    size_t count;
    const gel_param_desc *t = gel_param_table(&count);
    gel_config def;
    gel_config_defaults(&def);
    fprintf(f, "%-24s %-26s %-17s %s\n    %s\n", "KEY", "UNIT", "RANGE", "DEFAULT", "MEANING");
    for (size_t i = 0; i < count; i++) {
        char range[64], value[32], meaning[300];
        format_range(&t[i], range, sizeof range);
        format_default(&def, &t[i], value, sizeof value);
        format_meaning(&t[i], meaning, sizeof meaning);
        fprintf(f, "%-24s %-26s %-17s %s\n    ", t[i].key, t[i].unit, range, value);
        int col = 4;
        print_wrapped(f, meaning, &col, 4);
        fputc('\n', f);
    }
}

static json_t *key_json(const gel_config *def, const gel_param_desc *p)
{
    double v = gel_param_get(def, p);
    json_t *dflt = isnan(v) ? json_null()
                 : gel_param_value_name(p, v) ? json_string(gel_param_value_name(p, v))
                 : p->type == GEL_PARAM_INT ? json_integer((json_int_t)v) : json_real(v);
    json_t *o = json_pack("{s:s, s:s, s:s, s:{s:f, s:f, s:b}, s:o, s:s, s:s, s:s}", "name",
                          p->key, "unit", p->unit, "type",
                          p->type == GEL_PARAM_INT ? "integer" : "number", "range", "min",
                          p->min, "max", p->max, "min_exclusive", p->min_exclusive, "default",
                          dflt, "meaning", p->help, "layer", gel_param_layer(p), "applies",
                          p->apply == GEL_APPLY_LIVE ? "live" : "restart");
    if (o && p->names) {
        json_t *names = json_array();
        for (const gel_param_name *n = p->names; n->name; n++)
            json_array_append_new(names, json_pack("{s:s, s:i}", "name", n->name, "value",
                                                   n->value));
        json_object_set_new(o, "values", names);
    }
    return o;
}

int cli_print_keys_json(FILE *f)
{
    size_t count;
    const gel_param_desc *t = gel_param_table(&count);
    gel_config def;
    gel_config_defaults(&def);
    json_t *a = json_array();
    for (size_t i = 0; i < count; i++)
        json_array_append_new(a, key_json(&def, &t[i]));
    int bad = json_dumpf(a, f, JSON_INDENT(2) | JSON_REAL_PRECISION(17)) != 0 || fputc('\n', f) == EOF;
    json_decref(a);
    return bad ? -1 : 0;
}

/* ---- the manual page ---- */

/* The code point of the UTF-8 sequence at s (its length in *n), or -1 if malformed. */
static long utf8_code(const unsigned char *s, int *n)
{
    *n = s[0] >= 0xf0 ? 4 : s[0] >= 0xe0 ? 3 : s[0] >= 0xc0 ? 2 : 1;
    long c = *n == 1 ? -1 : s[0] & (0x3f >> (*n - 1));
    for (int i = 1; i < *n; i++) {
        if ((s[i] & 0xc0) != 0x80) {
            *n = i;
            return -1;
        }
        c = c << 6 | (s[i] & 0x3f);
    }
    return c;
}

/* Text as roff: backslashes and hyphens escaped, non-ASCII characters as \[uXXXX], a line
 * start that roff would read as a request (. or ') protected. */
static void roff(FILE *f, const char *text)
{
    if (text[0] == '.' || text[0] == '\'')
        fputs("\\&", f);
    for (const unsigned char *c = (const unsigned char *)text; *c;) {
        int n = 1;
        long code = *c < 0x80 ? *c : utf8_code(c, &n);
        if (code == '\\')
            fputs("\\e", f);
        else if (code == '-')
            fputs("\\-", f);
        else if (code >= 0x80)
            fprintf(f, "\\[u%04lX]", code);
        else if (code >= 0)
            fputc((int)code, f);
        c += n;
    }
}

/* A tagged paragraph: .TP, the tag in bold, then the text. */
static void man_item(FILE *f, const char *tag, const char *text)
{
    fputs(".TP\n.B ", f);
    roff(f, tag);
    fputc('\n', f);
    roff(f, text);
    fputc('\n', f);
}

static void man_synopsis(FILE *f, const cli_doc *d)
{
    fputs(".SH SYNOPSIS\n.B gelview\n\\-\\-headless\n.I PRESET\n", f);
    for (size_t i = 0; i < d->n_options; i++) {
        const cli_option *o = &d->options[i];
        if (is_query(o) || strcmp(o->name, "headless") == 0)
            continue;
        fputs("[\\fB", f);
        roff(f, "--");
        roff(f, o->name);
        fputs("\\fR", f);
        if (o->arg) {
            fputs(" \\fI", f);
            roff(f, o->arg);
            fputs("\\fR", f);
        }
        fputs(strcmp(o->name, "set") == 0 ? "]...\n" : "]\n", f);
    }
    fputs(".br\n.B gelview\n.I PRESET\n[\\fIOPTION\\fR]...\n.br\n.B gelview\n", f);
    print_queries(f, " | ");
    fputc('\n', f);
}

static void man_options(FILE *f, const cli_doc *d)
{
    fputs(".SH OPTIONS\n", f);
    for (size_t i = 0; i < d->n_options; i++) {
        char form[64];
        option_form(&d->options[i], 1, form, sizeof form);
        man_item(f, form, d->options[i].help);
    }
}

static void man_keys(FILE *f)
{
    size_t count;
    const gel_param_desc *t = gel_param_table(&count);
    gel_config def;
    gel_config_defaults(&def);
    fputs(".SH PRESET KEYS\n", f);
    roff(f, PRESETS);
    fputc('\n', f);
    for (size_t i = 0; i < count; i++) {
        char range[64], value[32], meaning[300], text[512];
        format_range(&t[i], range, sizeof range);
        format_default(&def, &t[i], value, sizeof value);
        format_meaning(&t[i], meaning, sizeof meaning);
        snprintf(text, sizeof text, "%s. Unit: %s; range %s; default %s.", meaning, t[i].unit,
                 range, value);
        man_item(f, t[i].key, text);
    }
}

static void man_columns(FILE *f)
{
    size_t count;
    const gel_output_desc *t = gel_output_table(&count);
    fputs(".SH CSV COLUMNS\nOne row per run.output_dt from t = 0, in this order:\n", f);
    for (size_t i = 0; i < count; i++) {
        char text[512];
        snprintf(text, sizeof text, "%s [%s]: %s.", t[i].meaning, t[i].unit, t[i].computed);
        man_item(f, t[i].name, text);
    }
}

static void man_profiles(FILE *f)
{
    size_t count;
    const profile_column *t = profiles_table(&count);
    fputs(".SH PROFILE COLUMNS\nWith \\-\\-profiles FILE, every output row adds one line per "
          "point, each starting with the output's time t.\n", f);
    for (int dim = 1; dim <= 2; dim++)
        for (size_t i = 0; i < count; i++) {
            char tag[64], text[512];
            if (t[i].dimension != dim)
                continue;
            snprintf(tag, sizeof tag, "%s (%dD)", t[i].name, dim);
            snprintf(text, sizeof text, "%s [%s].", t[i].meaning, t[i].unit);
            man_item(f, tag, text);
        }
}

static void man_panel(FILE *f)
{
    const char *keys, *help;
    fputs(".SH CONTROL PANEL\nWithout \\-\\-headless, on a terminal, gelview opens its control "
          "panel: the run on a thread of its own behind a live view of the parameters and "
          "plots of h(t) and the bound copper. Its keys:\n", f);
    for (size_t i = 0; tui_key_doc(i, &keys, &help); i++)
        man_item(f, keys, help);
}

static void man_files(FILE *f, const cli_doc *d)
{
    fputs(".SH FILES\n", f);
    char text[1024];
    snprintf(text, sizeof text, "%s/presets", d->data_dir);
    man_item(f, text, "the shipped presets (gelview --list-presets)");
    snprintf(text, sizeof text, "%s/shaders", d->data_dir);
    man_item(f, text, "the renderer's shaders");
    snprintf(text, sizeof text, "%s/libgelview-render.so", d->module_dir);
    man_item(f, text, "the renderer, loaded only by runs that render (--frames, --movie)");
    snprintf(text, sizeof text, "%s/README.md", d->doc_dir);
    man_item(f, text, "a newcomer's page: what gelview is, the set-up, a quick start");
    snprintf(text, sizeof text, "%s/docs/user_guide.md", d->doc_dir);
    man_item(f, text, "the user guide (docs/ also holds the model, validation, benchmarks and "
             "guarantees)");
    snprintf(text, sizeof text, "%s/LICENSE", d->doc_dir);
    man_item(f, text, "the licence (MIT)");
    fputs(".PP\nEach is looked up first relative to the executable (so a relocated copy finds "
          "its own files), then in these configured directories.\n", f);
}

static void man_environment(FILE *f)
{
    fputs(".SH ENVIRONMENT\n", f);
    man_item(f, "GELVIEW_SHADERS", "a directory of shaders to use instead of the installed ones");
    man_item(f, "GELVIEW_FONT", "a font file to use instead of DejaVu Sans (found through "
             "fontconfig)");
    man_item(f, "GELVIEW_RENDER_MODULE", "the renderer module to load instead of the installed "
             "one");
    man_item(f, "OMP_NUM_THREADS", "the threads of the 2D solver");
}

void cli_print_man(FILE *f, const cli_doc *d)
{
    fprintf(f, ".TH GELVIEW 1 \"%s\" \"gelview %s\" \"User Commands\"\n",
            d->date ? d->date : "", d->version);
    fputs(".SH NAME\ngelview \\- simulate the swelling of a copper\\-loaded hydrogel under "
          "acid\n", f);
    man_synopsis(f, d);
    fputs(".SH DESCRIPTION\n", f);
    roff(f, DESCRIPTION);
    fputc('\n', f);
    man_options(f, d);
    fputs(".SH SUBCOMMANDS\n", f);
    for (size_t i = 0; i < sizeof SUBCOMMANDS / sizeof SUBCOMMANDS[0]; i++)
        man_item(f, SUBCOMMANDS[i][0], SUBCOMMANDS[i][1]);
    fputs(".SH EXIT STATUS\n", f);
    for (size_t i = 0; i < sizeof EXIT_STATUS / sizeof EXIT_STATUS[0]; i++)
        man_item(f, EXIT_STATUS[i][0], EXIT_STATUS[i][1]);
    man_keys(f);
    man_columns(f);
    fputs(".PP\n", f);
    roff(f, CENTRE_BAND);
    fputc('\n', f);
    man_profiles(f);
    man_panel(f);
    man_files(f, d);
    man_environment(f);
    fputs(".SH EXAMPLES\n", f);
    for (size_t i = 0; i < sizeof EXAMPLES / sizeof EXAMPLES[0]; i++)
        man_item(f, EXAMPLES[i][0], EXAMPLES[i][1]);
    fputs(".SH SEE ALSO\nThe user guide (docs/user_guide.md, under FILES) explains every output and the "
          "control panel in full.\n", f);
}
