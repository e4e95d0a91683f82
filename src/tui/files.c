/* The files the panel writes: presets of the panel's values ('w') and rendered frames
 * ('p'), each under a fresh name in the current directory that never replaces a file. */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "app.h"

/* "<stem>-<N><ext>" with the smallest N >= 1 that names no file yet, from the preset's base
 * name ("strong_acid_1d" -> "strong_acid_1d-1", "a.ini" -> "a-1.ini"). */
static int fresh_name(const char *base, const char *suffix, char *out, size_t size)
{
    const char *dot = strrchr(base, '.');
    int stem = dot && dot != base ? (int)(dot - base) : (int)strlen(base);
    const char *ext = suffix ? suffix : base + stem;
    for (int n = 1; n < 10000; n++) {
        if (snprintf(out, size, "%.*s-%d%s", stem, base, n, ext) >= (int)size)
            return -1;
        if (access(out, F_OK) != 0 && errno == ENOENT)
            return 0;
    }
    return -1;
}

static int write_to(const char *tmp, const tui_app *a)
{
    char title[400];
    /* The reader refuses lines over 198 characters, comments too: the name is cut short. */
    snprintf(title, sizeof title, "gelview preset written by the control panel at t = %g tau:\n"
             "%.120s with the panel's changes (pending restart changes included).",
             a->view.out.t, a->name);
    FILE *f = fopen(tmp, "wx");  /* never through an existing file or link */
    if (!f)
        return -1;
    int rc = preset_write(f, &a->edit, title);
    int saved = errno;
    if (fclose(f) != 0 && rc == 0)
        return -1;
    errno = saved;
    return rc;
}

void tui_write_preset(tui_app *a)
{
    char path[TUI_PATH_MAX], tmp[TUI_PATH_MAX + 32];
    if (fresh_name(a->name, NULL, path, sizeof path)) {
        tui_say(a, TUI_NOTE_ERROR, "no preset written: no free name for %s-N", a->name);
        return;
    }
    /* A temporary name, renamed into place: a crash or a full disk leaves no half preset. */
    snprintf(tmp, sizeof tmp, ".%s.%ld.tmp", path, (long)getpid());
    if (write_to(tmp, a) || rename(tmp, path)) {
        tui_say(a, TUI_NOTE_ERROR, "no preset written to %s: %s", path, strerror(errno));
        unlink(tmp);
        return;
    }
    tui_say(a, TUI_NOTE_OK, "wrote the panel's values to %s (gelview --headless %s runs it)",
            path, path);
}

void tui_render_frame(tui_app *a)
{
    char path[TUI_PATH_MAX];
    if (!a->opts->render) {
        /* The hook: main.c passes the renderer (src/render) in tui_opts.render once it is
         * built in; the solver thread then calls it between steps. */
        tui_say(a, TUI_NOTE_WARN, "rendering not available yet: this build has no renderer");
        return;
    }
    if (fresh_name(a->name, ".png", path, sizeof path)) {
        tui_say(a, TUI_NOTE_ERROR, "no frame written: no free name for %s-N.png", a->name);
        return;
    }
    tui_worker_render(a->worker, path);
    tui_say(a, TUI_NOTE_INFO, "rendering %s ...", path);
}
