/* The sweep's record: provenance.h's, with the sweep file's text and the axes added. */
#include <errno.h>
#include <jansson.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model_choice.h"
#include "provenance.h"
#include "sweep_internal.h"
#include "sweep_point.h"

/* The whole file at path (free() it); NULL and err when it cannot be read. */
static char *read_text(const char *path, io_error *err)
{
    FILE *f = fopen(path, "r");
    char *text = NULL;
    size_t size = 0;
    FILE *m = f ? open_memstream(&text, &size) : NULL;
    char buf[4096];
    size_t n;
    while (m && (n = fread(buf, 1, sizeof buf, f)) > 0)
        fwrite(buf, 1, n, m);
    int bad = !m || ferror(f);
    if (m && fclose(m))
        bad = 1;
    if (f)
        fclose(f);
    if (bad) {
        io_fail(err, IO_EFAIL, "gelview: sweep: cannot read %s: %s", path, strerror(errno));
        free(text);
        return NULL;
    }
    return text;
}

static json_t *axes(const sweep_plan *pl)
{
    json_t *a = json_array();
    for (int k = 0; k < pl->n_axes; k++) {
        json_t *v = json_array();
        for (int i = 0; i < pl->axis[k].n; i++)
            json_array_append_new(v, json_real(pl->axis[k].v[i]));
        json_array_append_new(a, json_pack("{s:s, s:s, s:o}", "key", pl->axis[k].d->key,
                                           "unit", pl->axis[k].d->unit, "values", v));
    }
    return a;
}

/* provenance_record's text for the sweep (free() it): the base preset, "gelview" and the
 * command line, the CSV and its columns (the axes', then the quantities'). */
static char *base_record(const sweep_opts *o, const sweep_plan *pl, io_error *err)
{
    sweep_column q[32];
    size_t nq = sweep_quantities(pl, q, sizeof q / sizeof q[0]);
    prov_column cols[SWEEP_MAX_AXES + 32];
    int n = 0;
    for (int k = 0; k < pl->n_axes; k++)
        cols[n++] = (prov_column){ pl->axis[k].d->key, pl->axis[k].d->unit };
    for (size_t i = 0; i < nq && n < (int)(sizeof cols / sizeof cols[0]); i++)
        cols[n++] = (prov_column){ q[i].name, q[i].unit };
    char **argv = malloc(((size_t)o->argc + 1) * sizeof *argv);
    if (!argv) {
        io_fail(err, IO_EFAIL, "gelview: sweep: out of memory");
        return NULL;
    }
    argv[0] = "gelview";
    memcpy(argv + 1, o->argv, (size_t)o->argc * sizeof *argv);
    const char *outs[][2] = { { "csv", o->csv } };
    preset *resolved = malloc(sizeof *resolved);
    char model[GEL_MODEL_TEXT_MAX + 64];
    if (!resolved) {
        free(argv);
        io_fail(err, IO_EFAIL, "gelview: sweep: out of memory");
        return NULL;
    }
    *resolved = pl->base;
    sweep_choose_model(pl, resolved, model, sizeof model);  /* the base preset's, as its points run */
    prov_info info = { .version = GELVIEW_VERSION, .argc = o->argc + 1, .argv = argv,
                       .preset_file = pl->preset_path, .outputs = outs, .n_outputs = 1,
                       .columns = cols, .n_columns = n, .model = model };
    char *record = provenance_record(&info, &pl->base, err);
    free(resolved);
    free(argv);
    return record;
}

io_status sweep_write_meta(const sweep_opts *o, const sweep_plan *pl, io_error *err)
{
    char *text = read_text(o->file, err), *base = text ? base_record(o, pl, err) : NULL;
    json_t *r = base ? json_loads(base, 0, NULL) : NULL;
    char *out = NULL;
    if (r && json_object_set_new(r, "sweep_file", json_string(pl->path)) == 0 &&
        json_object_set_new(r, "sweep", json_string(text)) == 0 &&
        json_object_set_new(r, "axes", axes(pl)) == 0 &&
        json_object_set_new(r, "configuration", json_string(pl->config_id)) == 0)
        out = json_dumps(r, JSON_INDENT(2));
    io_status st = IO_OK;
    io_error perr;
    if (!out)
        st = text && base ? io_fail(err, IO_EFAIL, "gelview: sweep: cannot make the record of "
                                    "%s (out of memory, or not UTF-8 text)", o->file) : IO_EFAIL;
    else if (provenance_write(o->csv, out, &perr) != IO_OK)
        st = io_fail(err, IO_EFAIL, "gelview: sweep: %s", perr.msg);
    json_decref(r);
    free(out);
    free(base);
    free(text);
    return st;
}

io_status sweep_check_meta(const sweep_opts *o, const sweep_plan *pl, io_error *err)
{
    char *path = provenance_path(o->csv);
    json_t *r = path ? json_load_file(path, 0, NULL) : NULL;
    const char *id = json_string_value(json_object_get(r, "configuration"));
    io_status st = IO_OK;
    if (!path)
        st = io_fail(err, IO_EFAIL, "gelview: sweep: out of memory");
    else if (id && strcmp(id, pl->config_id) != 0)
        st = io_fail(err, IO_EINPUT, "%s: rows of another sweep: their base preset or [set] "
                     "differ from %s's now (configuration %s in %s, %s now): use another "
                     "--output, or remove the CSV to start again", o->csv, pl->path, id, path,
                     pl->config_id);
    json_decref(r);
    free(path);
    return st;
}
