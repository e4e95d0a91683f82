#include "record.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csv.h"

struct tui_record {
    FILE *f;
    char name[1024];
    int run;
};

io_status tui_record_open(const char *path, tui_record **out, io_error *err)
{
    *out = NULL;
    if (strcmp(path, "-") == 0)
        return io_fail(err, IO_EINPUT, "--csv -: the control panel owns the terminal; give a "
                       "file, or use --headless for standard output");
    tui_record *r = calloc(1, sizeof *r);
    if (!r)
        return io_fail(err, IO_EFAIL, "out of memory");
    snprintf(r->name, sizeof r->name, "%s", path);
    r->run = 1;
    io_error werr;
    if (!(r->f = fopen(path, "w"))) {
        io_fail(err, IO_EINPUT, "--csv %s: cannot create it: %s", path, strerror(errno));
        free(r);
        return IO_EINPUT;
    }
    if (csv_write_header(r->f, path, &werr)) {
        io_fail(err, IO_EINPUT, "--csv %s: %s", path, werr.msg);
        fclose(r->f);
        free(r);
        return IO_EINPUT;
    }
    *out = r;
    return IO_OK;
}

static int failed(const io_error *e, char *msg, size_t size)
{
    snprintf(msg, size, "%s", e->msg);
    return -1;
}

int tui_record_row(tui_record *r, const gel_sim *s, char *msg, size_t size)
{
    gel_outputs out;
    io_error e;
    gel_sim_outputs(s, &out);
    if (csv_write_row(r->f, r->name, &out, gel_sim_stats(s), &e))
        return failed(&e, msg, size);
    return 0;
}

int tui_record_comment(tui_record *r, const char *text, char *msg, size_t size)
{
    io_error e;
    return csv_write_comment(r->f, r->name, text, &e) ? failed(&e, msg, size) : 0;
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
    if (!r)
        return 0;
    if (fclose(r->f) != 0) {
        snprintf(msg, size, "cannot write %s: %s", r->name, strerror(errno));
        rc = -1;
    }
    free(r);
    *pr = NULL;
    return rc;
}
