/* How an output was made, as one JSON record (jansson): the gelview version, the date, the
 * command line, the preset file, the --set values, the full preset text as applied (every key,
 * after --set, --until and --size), the solver settings, the outputs, and the CSV columns with
 * their units. It goes to a sidecar OUTPUT.meta.json beside a CSV (or any other data file),
 * into the PNG frames' text chunks and into the VTK files' field data; gelview --replay
 * FILE.meta.json reruns the configuration from its preset text. */
#ifndef PROVENANCE_H
#define PROVENANCE_H

#include "io_error.h"
#include "preset.h"

typedef struct {
    const char *name, *unit;
} prov_column;

typedef struct {
    const char *version;
    int argc;
    char *const *argv;             /* the command line as given */
    const char *preset_file;       /* the preset (or record) read */
    const char *const *sets;       /* the --set values in order */
    int n_sets;
    const char *(*outputs)[2];     /* { option, path } of each output written */
    int n_outputs;
    /* The data's columns when it is not gelview's CSV (whose columns come from the output
     * table): with units (columns, n_columns), or names only (header, "a,b,c"). */
    const prov_column *columns;
    int n_columns;
    const char *header;
    const char *model;             /* the model the run resolved to, in words (NULL: none) */
} prov_info;

/* The record for the configuration p as JSON text (free() it); NULL and err (IO_EFAIL) when
 * out of memory. */
char *provenance_record(const prov_info *info, const preset *p, io_error *err);

/* The --set values as one line, "key=value key=value" ("" for none; free() it). */
char *provenance_sets(const prov_info *info);

/* Writes record to DATA.meta.json (through a temporary file renamed into place). */
io_status provenance_write(const char *data_path, const char *record, io_error *err);

/* The sidecar's path for a data file: DATA.meta.json (free() it); NULL when out of memory. */
char *provenance_path(const char *data_path);

/* Loads the preset text of the record in meta_path into p (over preset_init's defaults);
 * errors are IO_EINPUT, "META_PATH:0: why" or the preset reader's "META_PATH[preset]:LINE:
 * why" (a line of the "preset" text). A sweep's record is refused (its preset lacks the
 * axes), and so is one whose "solver" or "set" disagree with its "preset" (edited). */
io_status provenance_load(preset *p, const char *meta_path, io_error *err);

#endif
