#include "provenance.h"

#include <errno.h>
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "gelview_commit.h"
#include "output_table.h"

static const char FORMAT[] = "gelview provenance 1";
static const char SUFFIX[] = ".meta.json";

/* The configuration as preset text, as preset_write() writes it (free() it). */
static char *preset_text(const preset *p)
{
    char *text = NULL;
    size_t size = 0;
    FILE *f = open_memstream(&text, &size);
    if (!f)
        return NULL;
    int bad = preset_write(f, &p->cfg, "the configuration as applied (preset, --set, --until)");
    if (fclose(f) || bad) {
        free(text);
        return NULL;
    }
    return text;
}

static json_t *string_array(const char *const *s, int n)
{
    json_t *a = json_array();
    for (int i = 0; i < n; i++)
        json_array_append_new(a, json_string(s[i]));
    return a;
}

/* The solver.* keys with their values (an unset one as null). */
static json_t *solver_settings(const preset *p)
{
    size_t count;
    const gel_param_desc *t = gel_param_table(&count);
    json_t *o = json_object();
    for (size_t i = 0; i < count; i++) {
        double v = gel_param_get(&p->cfg, &t[i]);
        if (strncmp(t[i].key, "solver.", 7) != 0)
            continue;
        json_t *value = !isfinite(v) ? json_null()
                      : t[i].type == GEL_PARAM_INT ? json_integer((json_int_t)v) : json_real(v);
        json_object_set_new(o, t[i].key, value);
    }
    return o;
}

/* The columns of a header "a,b,c" (names only). */
static json_t *header_columns(const char *header)
{
    json_t *a = json_array();
    while (*header) {
        size_t n = strcspn(header, ",");
        json_array_append_new(a, json_pack("{s:s%}", "name", header, n));
        header += n + (header[n] == ',');
    }
    return a;
}

static json_t *columns(const prov_info *info)
{
    if (info->header)
        return header_columns(info->header);
    json_t *a = json_array();
    for (int i = 0; info->columns && i < info->n_columns; i++)
        json_array_append_new(a, json_pack("{s:s, s:s}", "name", info->columns[i].name, "unit",
                                           info->columns[i].unit));
    if (info->columns)
        return a;
    size_t count;
    const gel_output_desc *t = gel_output_table(&count);
    for (size_t i = 0; i < count; i++)
        json_array_append_new(a, json_pack("{s:s, s:s, s:s}", "name", t[i].name, "unit",
                                           t[i].unit, "meaning", t[i].meaning));
    return a;
}

static json_t *outputs(const prov_info *info)
{
    json_t *o = json_object();
    for (int i = 0; i < info->n_outputs; i++)
        json_object_set_new(o, info->outputs[i][0], json_string(info->outputs[i][1]));
    return o;
}

char *provenance_record(const prov_info *info, const preset *p, io_error *err)
{
    char date[32];
    time_t now = time(NULL);
    struct tm utc;
    strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", gmtime_r(&now, &utc));
    char *text = preset_text(p);
    json_t *r = json_pack("{s:s, s:s, s:s, s:o, s:s, s:o, s:o, s:s, s:o, s:o}",
                          "format", FORMAT, "gelview_version", info->version, "date", date,
                          "command", string_array((const char *const *)info->argv, info->argc),
                          "preset_file", info->preset_file ? info->preset_file : "",
                          "set", string_array(info->sets, info->n_sets),
                          "solver", solver_settings(p), "preset", text ? text : "",
                          "outputs", outputs(info), "columns", columns(info));
    if (r && info->model)
        json_object_set_new(r, "model", json_string(info->model));
    if (r && GELVIEW_COMMIT[0])
        json_object_set_new(r, "commit", json_string(GELVIEW_COMMIT));
    char *out = r && text ? json_dumps(r, JSON_INDENT(2)) : NULL;
    json_decref(r);
    free(text);
    if (!out)
        io_fail(err, IO_EFAIL, "provenance: out of memory");
    return out;
}

char *provenance_sets(const prov_info *info)
{
    size_t n = 1;
    for (int i = 0; i < info->n_sets; i++)
        n += strlen(info->sets[i]) + 1;
    char *s = malloc(n);
    if (!s)
        return NULL;
    s[0] = '\0';
    for (int i = 0; i < info->n_sets; i++) {
        if (i)
            strcat(s, " ");
        strcat(s, info->sets[i]);
    }
    return s;
}

char *provenance_path(const char *data_path)
{
    size_t n = strlen(data_path);
    char *path = malloc(n + sizeof SUFFIX);
    if (path) {
        memcpy(path, data_path, n);
        memcpy(path + n, SUFFIX, sizeof SUFFIX);
    }
    return path;
}

io_status provenance_write(const char *data_path, const char *record, io_error *err)
{
    char *path = provenance_path(data_path), *tmp = path ? provenance_path(path) : NULL;
    if (!tmp) {
        free(path);
        return io_fail(err, IO_EFAIL, "provenance: out of memory");
    }
    FILE *f = fopen(tmp, "w");
    int bad = !f || fputs(record, f) < 0 || fputc('\n', f) < 0;
    bad |= f && fclose(f) != 0;
    bad = bad || rename(tmp, path) != 0;
    io_status st = IO_OK;
    if (bad) {
        st = io_fail(err, IO_EFAIL, "cannot write %s: %s", path, strerror(errno ? errno : EIO));
        remove(tmp);
    }
    free(tmp);
    free(path);
    return st;
}

/* The record's "solver" values (each as recorded) against the preset text's: an edited
 * record whose fields disagree is refused rather than half followed. */
static io_status check_solver(const preset *p, json_t *solver, const char *meta_path,
                              io_error *err)
{
    const char *key;
    json_t *v;
    json_object_foreach(solver, key, v) {
        const gel_param_desc *d = gel_param_find(key);
        if (!d || !json_is_number(v))
            return io_fail(err, IO_EINPUT, "%s:0: \"solver\" has '%s', not a solver key with "
                           "a number", meta_path, key);
        char given[40], applied[40];
        preset_format_exact(json_number_value(v), given, sizeof given);
        preset_format_exact(gel_param_get(&p->cfg, d), applied, sizeof applied);
        if (json_number_value(v) != gel_param_get(&p->cfg, d))
            return io_fail(err, IO_EINPUT, "%s:0: \"solver\" has %s = %s, its \"preset\" %s: "
                           "the record was edited (make the two agree)", meta_path, key, given,
                           applied);
    }
    return IO_OK;
}

/* The record's "set" (KEY=VALUE, applied before --until and --size) against the preset. */
static io_status check_sets(const preset *p, json_t *sets, const char *meta_path,
                            io_error *err)
{
    size_t i;
    json_t *v;
    json_array_foreach(sets, i, v) {
        const char *s = json_string_value(v), *eq = s ? strchr(s, '=') : NULL;
        char key[128];
        double x;
        if (eq && (size_t)(eq - s) < sizeof key)
            snprintf(key, sizeof key, "%.*s", (int)(eq - s), s);
        const gel_param_desc *d = eq && (size_t)(eq - s) < sizeof key ? gel_param_find(key) : NULL;
        if (!d || preset_parse_number(eq + 1, &x, NULL) != IO_OK)
            return io_fail(err, IO_EINPUT, "%s:0: \"set\" has '%s', not KEY=VALUE of a preset "
                           "key", meta_path, s ? s : "(not a string)");
        int later = strcmp(key, "run.t_end") == 0 || strncmp(key, "render.", 7) == 0;
        char applied[40];
        preset_format_exact(gel_param_get(&p->cfg, d), applied, sizeof applied);
        if (!later && x != gel_param_get(&p->cfg, d))  /* --until, --size apply after --set */
            return io_fail(err, IO_EINPUT, "%s:0: \"set\" has %s, its \"preset\" %s = %s: the "
                           "record was edited (make the two agree)", meta_path, s, key, applied);
    }
    return IO_OK;
}

io_status provenance_load(preset *p, const char *meta_path, io_error *err)
{
    json_error_t jerr;
    json_t *r = json_load_file(meta_path, 0, &jerr);
    const char *format = json_string_value(json_object_get(r, "format"));
    const char *text = json_string_value(json_object_get(r, "preset"));
    io_status st = IO_OK;
    if (!r)
        st = io_fail(err, IO_EINPUT, "%s:%d: not a gelview record: %s", meta_path,
                     jerr.line > 0 ? jerr.line : 0, jerr.text);
    else if (!format || strcmp(format, FORMAT) != 0 || !text)
        st = io_fail(err, IO_EINPUT, "%s:0: not a gelview record (want \"format\": \"%s\" and "
                     "\"preset\")", meta_path, FORMAT);
    else if (json_object_get(r, "sweep"))  /* its preset is the base, without the axes */
        st = io_fail(err, IO_EINPUT, "%s:0: the record of a sweep, not of one run: run the "
                     "sweep again, or one point of it with gelview sweep --point", meta_path);
    FILE *f = st == IO_OK ? fmemopen((void *)text, strlen(text), "r") : NULL;
    if (st == IO_OK && !f)
        st = io_fail(err, IO_EFAIL, "%s: %s", meta_path, strerror(errno));
    if (f) {  /* the preset's lines are its own, not the JSON file's */
        char name[PRESET_ORIGIN_MAX];
        snprintf(name, sizeof name, "%s[preset]", meta_path);
        st = preset_load_stream(p, f, name, err);
        fclose(f);
    }
    if (st == IO_OK && json_object_get(r, "solver"))
        st = check_solver(p, json_object_get(r, "solver"), meta_path, err);
    if (st == IO_OK && json_object_get(r, "set"))
        st = check_sets(p, json_object_get(r, "set"), meta_path, err);
    json_decref(r);
    return st;
}
