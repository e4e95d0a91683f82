/* What gelview prints about itself: --help (within 80 columns), --help-keys (every preset key)
 * and --man (the manual page gelview(1) in roff, generated at build time), all from the same
 * tables: the options (main.c), the preset keys (gel_param_table), the CSV columns
 * (gel_output_table) and the panel's keys (tui_key_doc). */
#ifndef CLI_HELP_H
#define CLI_HELP_H

#include <stddef.h>
#include <stdio.h>

typedef struct {
    const char *name;       /* the long name, without "--" */
    char short_name;        /* 0: none */
    const char *arg;        /* the value's name; NULL: a flag */
    const char *help;       /* one paragraph, wrapped when printed */
    size_t field;           /* where main.c keeps its value */
} cli_option;

typedef struct {
    const cli_option *options;
    size_t n_options;
    const char *version;
    const char *data_dir;    /* the configured install directories, for the manual */
    const char *module_dir;
    const char *doc_dir;
    const char *date;        /* the build's date, for the manual page (NULL: none) */
} cli_doc;

void cli_print_help(FILE *f, const cli_doc *d);
void cli_print_keys(FILE *f);
/* Every key as a JSON array: name, unit, type, range, default, meaning, layer (the module
 * that owns it), applies (live or restart), values (an enumerated key's names). 0, or -1 if
 * the write failed. */
int cli_print_keys_json(FILE *f);
void cli_print_man(FILE *f, const cli_doc *d);

#endif
