#include "record.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "csv.h"
#include "profiles.h"
#include "settings.h"

struct tui_record {
    FILE *f;           /* --csv (NULL: none) */
    char name[1024];
    profiles *prof;    /* --profiles (NULL: none) */
    int run;
};

static io_status open_csv(tui_record *r, const char *path, io_error *err)
{
    io_error werr;
    snprintf(r->name, sizeof r->name, "%s", path);
    if (!(r->f = fopen(path, "w")))
        return io_fail(err, IO_EINPUT, "--csv %s: cannot create it: %s", path, strerror(errno));
    if (csv_write_header(r->f, path, &werr))
        return io_fail(err, IO_EINPUT, "--csv %s: %s", path, werr.msg);
    return IO_OK;
}

static io_status open_profiles(tui_record *r, const char *path, int dimension, io_error *err)
{
    io_error perr;
    if (profiles_open(path, dimension, -1, &r->prof, &perr) != IO_OK)
        return io_fail(err, IO_EINPUT, "--profiles %s: %s", path, perr.msg);
    return IO_OK;
}

io_status tui_record_open(const char *csv, const char *profiles, int dimension,
                          tui_record **out, io_error *err)
{
    *out = NULL;
    const char *dash = csv && strcmp(csv, "-") == 0 ? "--csv" :
                       profiles && strcmp(profiles, "-") == 0 ? "--profiles" : NULL;
    if (dash)
        return io_fail(err, IO_EINPUT, "%s -: the control panel owns the terminal; give a "
                       "file, or use --headless for standard output", dash);
    tui_record *r = calloc(1, sizeof *r);
    if (!r)
        return io_fail(err, IO_EFAIL, "out of memory");
    r->run = 1;
    io_status st = csv ? open_csv(r, csv, err) : IO_OK;
    if (st == IO_OK && profiles)
        st = open_profiles(r, profiles, dimension, err);
    if (st != IO_OK) {  /* bad input leaves no file behind, as in the headless run */
        char ignored[8];
        int made = r->f != NULL;
        tui_record_close(&r, ignored, sizeof ignored);
        if (made)
            unlink(csv);
        return st;
    }
    *out = r;
    return IO_OK;
}

static int failed(const io_error *e, char *msg, size_t size)
{
    snprintf(msg, size, "%s", e->msg);
    return -1;
}

/* ---- the rows as sinks of the run loop (out_sink.h) ---- */

static io_status csv_row(void *self, const out_snapshot *snap, io_error *err)
{
    tui_record *r = self;
    return csv_write_row(r->f, r->name, snap->out, snap->stats, err);
}

static io_status profiles_row(void *self, const out_snapshot *snap, io_error *err)
{
    tui_record *r = self;
    return profiles_write(r->prof, snap->fields, err);
}

static const out_sink_ops RECORD_CSV = { .name = "--csv", .next = out_sink_every_row,
                                         .write = csv_row };
static const out_sink_ops RECORD_PROFILES = { .name = "--profiles", .next = out_sink_every_row,
                                              .needs_fields = out_sink_fields_always,
                                              .write = profiles_row };

io_status tui_record_add_sinks(tui_record *r, out_sinks *set, io_error *err)
{
    io_status st = r && r->f ? out_sinks_add(set, &RECORD_CSV, r, err) : IO_OK;
    if (st == IO_OK && r && r->prof)
        st = out_sinks_add(set, &RECORD_PROFILES, r, err);
    return st;
}

int tui_record_comment(tui_record *r, const char *text, char *msg, size_t size)
{
    io_error e;
    if (r->f && csv_write_comment(r->f, r->name, text, &e))
        return failed(&e, msg, size);
    if (r->prof && profiles_comment(r->prof, text, &e))
        return failed(&e, msg, size);
    return 0;
}

/* ", key=value" for every table key whose value differs between a and b. */
static void differences(const gel_config *a, const gel_config *b, char *buf, size_t size)
{
    size_t count, len = 0;
    const gel_param_desc *t = gel_param_table(&count);
    buf[0] = '\0';
    for (size_t i = 0; i < count && len < size; i++) {
        double va = gel_param_get(a, &t[i]), vb = gel_param_get(b, &t[i]);
        if (va != vb && !(isnan(va) && isnan(vb)))
            len += (size_t)snprintf(buf + len, size - len, "%s%s=%.10g", len ? ", " : "",
                                    t[i].key, vb);
    }
}

int tui_record_restart(tui_record *r, const gel_config *preset, const gel_config *cfg,
                       char *msg, size_t size)
{
    char diff[1024], line[1200];
    differences(preset, cfg, diff, sizeof diff);
    snprintf(line, sizeof line, "run %d: restarted from t = 0 with %s%s", ++r->run,
             diff[0] ? "the preset's values but " : "the preset's values", diff);
    return tui_record_comment(r, line, msg, size);
}

int tui_record_close(tui_record **pr, char *msg, size_t size)
{
    tui_record *r = *pr;
    int rc = 0;
    io_error e;
    if (!r)
        return 0;
    if (r->f && fclose(r->f) != 0) {
        snprintf(msg, size, "cannot write %s: %s", r->name, strerror(errno));
        rc = -1;
    }
    if (profiles_close(&r->prof, &e) != IO_OK && rc == 0)
        rc = failed(&e, msg, size);
    free(r);
    *pr = NULL;
    return rc;
}
