/* The keys: one table binds each key to its handler and its help text, so the help screen
 * and the hint line cannot drift from what the keys do. Handlers change the panel's state
 * or send requests to the solver thread and return TUI_* flags; they never draw. */
#include <curses.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "app.h"

enum { KEY_CTRL_U = 21, KEY_ESC = 27, KEY_DEL = 127, KEY_CTRL_H = 8 };

/* Pacing ladder in tau per wall second; 0 is "max". 0.25 shows the strong-acid burst
 * (peak near t = 0.8) over about three seconds. */
static const double rates[] = { 0.01, 0.02, 0.05, 0.1, 0.25, 0.5, 1, 2, 5, 10, 20, 50, 100, 0 };
enum { RATE_COUNT = sizeof rates / sizeof rates[0], RATE_DEFAULT = 4 };

double tui_rate(const tui_app *a) { return rates[a->rate_index]; }
int tui_rate_default(void) { return RATE_DEFAULT; }

const char *tui_tau(const tui_app *a) { return a->utf8 ? "τ" : "tau"; }

void tui_rate_label(const tui_app *a, char *buf, size_t size)
{
    double r = tui_rate(a);
    if (r <= 0)
        snprintf(buf, size, "max");
    else
        snprintf(buf, size, "%g %s/s", r, tui_tau(a));
}

void tui_say(tui_app *a, tui_note_level level, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(a->message, sizeof a->message, fmt, ap);
    va_end(ap);
    a->message_level = level;
}

static const gel_param_desc *selected(const tui_app *a) { return a->params.d[a->selected]; }

static const char *unit_of(const tui_app *a, const gel_param_desc *d)
{
    return tui_unit_short(d->unit, a->utf8);
}

/* ---- changing a parameter ---- */

static unsigned apply_live(tui_app *a, const gel_param_desc *d, const char *num)
{
    tui_worker_reconfigure(a->worker, &a->edit);
    tui_say(a, TUI_NOTE_INFO, "applying %s = %s %s ...", d->key, num, unit_of(a, d));
    return TUI_REDRAW;
}

static unsigned apply_restart(tui_app *a, const gel_param_desc *d, const char *num)
{
    double running = gel_param_get(&a->view.cfg, d);
    if (gel_param_get(&a->edit, d) == running)
        tui_say(a, TUI_NOTE_INFO, "%s = %s %s: back to the value the run uses", d->key, num,
                unit_of(a, d));
    else
        tui_say(a, TUI_NOTE_WARN, "%s = %s %s needs a restart: r restarts from t = 0 with it",
                d->key, num, unit_of(a, d));
    return TUI_REDRAW;
}

/* Validates v against the range and the cross-key checks; refuses it with a message, or
 * stores it in the panel's values and applies it the way the table says. */
static unsigned apply_value(tui_app *a, const gel_param_desc *d, double v)
{
    gel_config next;
    char msg[TUI_NOTE_MAX], num[32];
    if (tui_param_try(&a->edit, d, v, &next, msg, sizeof msg)) {
        tui_say(a, TUI_NOTE_ERROR, "refused: %s", msg);
        return TUI_REDRAW;
    }
    a->edit = next;
    tui_format_param(d, v, num, sizeof num);
    unsigned f = d->apply == GEL_APPLY_LIVE ? apply_live(a, d, num) : apply_restart(a, d, num);
    if (tui_param_2d_only(d) && a->view.dimension == 1) {
        size_t len = strlen(a->message);
        snprintf(a->message + len, sizeof a->message - len, " (2D only: the 1D column ignores it)");
    }
    return f;
}

static unsigned nudge(tui_app *a, int dir)
{
    const gel_param_desc *d = selected(a);
    double v;
    if (tui_param_nudge(d, gel_param_get(&a->edit, d), dir, &v)) {
        tui_say(a, TUI_NOTE_WARN, "%s is at its %s limit", d->key, dir > 0 ? "upper" : "lower");
        return TUI_REDRAW;
    }
    return apply_value(a, d, v);
}

/* ---- normal mode handlers ---- */

static unsigned on_help(tui_app *a, int key)
{
    (void)key;
    a->mode = MODE_HELP;
    return TUI_REDRAW;
}

static unsigned on_pause(tui_app *a, int key)
{
    (void)key;
    if (a->view.state == TUI_DONE || a->view.state == TUI_FAILED) {
        tui_say(a, TUI_NOTE_WARN, "the run has %s: r restarts from t = 0",
                a->view.state == TUI_DONE ? "ended" : "failed");
        return TUI_REDRAW;
    }
    a->paused = !a->paused;
    tui_worker_set_paused(a->worker, a->paused);
    tui_say(a, TUI_NOTE_INFO, a->paused ? "paused (space resumes, n steps)" : "running");
    return TUI_REDRAW;
}

static unsigned on_step(tui_app *a, int key)
{
    (void)key;
    a->paused = 1;
    tui_worker_step(a->worker);
    tui_say(a, TUI_NOTE_INFO, "one output step (%g %s)", a->view.cfg.run.output_dt, tui_tau(a));
    return TUI_REDRAW;
}

static unsigned on_move(tui_app *a, int key)
{
    int dir = key == KEY_UP || key == 'k' ? -1 : 1;
    a->selected = (a->selected + dir + a->params.n) % a->params.n;
    return TUI_REDRAW;
}

static unsigned on_plus(tui_app *a, int key)
{
    (void)key;
    return nudge(a, 1);
}

static unsigned on_minus(tui_app *a, int key)
{
    (void)key;
    return nudge(a, -1);
}

static unsigned on_enter(tui_app *a, int key)
{
    (void)key;
    a->mode = MODE_EDIT;
    a->input[0] = '\0';
    return TUI_REDRAW;
}

static unsigned on_restart(tui_app *a, int key)
{
    (void)key;
    tui_worker_restart(a->worker, &a->edit);
    tui_say(a, TUI_NOTE_INFO, "restarting from t = 0 ...");
    return TUI_REDRAW;
}

static unsigned on_pace(tui_app *a, int key)
{
    int i = a->rate_index + (key == ']' ? 1 : -1);
    if (i < 0 || i >= RATE_COUNT) {
        tui_say(a, TUI_NOTE_WARN, "already the %s pace", i < 0 ? "slowest" : "fastest");
        return TUI_REDRAW;
    }
    a->rate_index = i;
    tui_worker_set_rate(a->worker, tui_rate(a));
    char label[32];
    tui_rate_label(a, label, sizeof label);
    tui_say(a, TUI_NOTE_INFO, "pace %s%s", label,
            tui_rate(a) <= 0 ? ": as fast as the solver goes" : " of wall time");
    return TUI_REDRAW;
}

static unsigned on_write(tui_app *a, int key)
{
    (void)key;
    tui_write_preset(a);
    return TUI_REDRAW;
}

static unsigned on_png(tui_app *a, int key)
{
    (void)key;
    tui_render_frame(a);
    return TUI_REDRAW;
}

/* ---- the film's x cursor ---- */

static unsigned set_cursor(tui_app *a, int ix)
{
    int nx = a->film.nx;
    a->cursor = ((ix % nx) + nx) % nx;  /* the period wraps around */
    tui_say(a, TUI_NOTE_INFO, "the time plots follow x = %.3f %s (c: back to the centre band)",
            (double)a->cursor / nx, a->utf8 ? "Λ" : "L");
    return TUI_REDRAW;
}

static int has_film(const tui_app *a) { return a->view.dimension == 2 && a->film.nx > 1; }

static unsigned no_film(tui_app *a)
{
    tui_say(a, TUI_NOTE_WARN, "the 1D column has no x: the cursor is for the 2D film");
    return TUI_REDRAW;
}

/* Left and right move by about one screen column of the film, shifted by an eighth. */
static unsigned on_cursor(tui_app *a, int key)
{
    if (!has_film(a))
        return no_film(a);
    int nx = a->film.nx, step = a->film_w > 0 && nx > a->film_w ? nx / a->film_w : 1;
    if (key == KEY_SLEFT || key == KEY_SRIGHT)
        step = nx / 8;
    int dir = key == KEY_LEFT || key == KEY_SLEFT ? -1 : 1;
    return set_cursor(a, tui_cursor_point(a) + dir * step);
}

static unsigned on_centre(tui_app *a, int key)
{
    (void)key;
    if (!has_film(a))
        return no_film(a);
    a->cursor = -1;
    tui_say(a, TUI_NOTE_INFO, "the time plots follow the centre band, x = 0.5 %s",
            a->utf8 ? "Λ ± 1e-4 Λ" : "L +- 1e-4 L");
    return TUI_REDRAW;
}

static int inside(const MEVENT *ev, int y, int x, int h, int w)
{
    return ev->y >= y && ev->y < y + h && ev->x >= x && ev->x < x + w;
}

/* A click on the film's box puts the cursor on that column. */
static unsigned film_click(tui_app *a, const MEVENT *ev)
{
    if (!has_film(a) || a->film_w <= 0 ||
        !inside(ev, a->film_y, a->film_x, a->film_h, a->film_w))
        return 0;
    int col = ev->x - a->film_x, nx = a->film.nx;
    return set_cursor(a, (int)(((long)col * 2 + 1) * nx / (2L * a->film_w)));
}

/* Over the parameters' box the wheel nudges the selected parameter (as + and -, wherever
 * the pointer is in the box, so that a wheel never changes a parameter the ▸ is not on),
 * and a click on a row selects that row's parameter. */
static unsigned params_mouse(tui_app *a, const MEVENT *ev)
{
    if (ev->bstate & BUTTON4_PRESSED)
        return nudge(a, 1);
    if (ev->bstate & BUTTON5_PRESSED)
        return nudge(a, -1);
    int row = ev->y - a->params_y - 1;
    if (!(ev->bstate & (BUTTON1_PRESSED | BUTTON1_CLICKED)) || row < 0 || row >= a->params_rows ||
        !inside(ev, a->params_y, a->params_x + 1, a->params_h, a->params_w - 2))
        return 0;
    a->selected = a->params_first + row;
    return TUI_REDRAW;
}

static unsigned on_mouse(tui_app *a, int key)
{
    (void)key;
    MEVENT ev;
    if (getmouse(&ev) != OK)
        return 0;
    if (a->params_rows > 0 && inside(&ev, a->params_y, a->params_x, a->params_h, a->params_w))
        return params_mouse(a, &ev);
    if (ev.bstate & (BUTTON1_PRESSED | BUTTON1_CLICKED))
        return film_click(a, &ev);
    return 0;
}

static unsigned on_quit(tui_app *a, int key)
{
    (void)a;
    (void)key;
    return TUI_QUIT;
}

typedef unsigned (*key_fn)(tui_app *a, int key);

/* The key table: keys (0-terminated), their help, their handler. */
static const struct {
    int keys[4];
    tui_key_help help;
    key_fn fn;
} bindings[] = {
    { { '?', 'h', KEY_F(1) }, { "? h F1", "?", "Help", "this help screen" }, on_help },
    { { ' ' }, { "space", "␣", "Pause", "pause or resume the run" }, on_pause },
    { { 'n' }, { "n", "n", "Step", "pause and advance one output step (run.output_dt)" }, on_step },
    { { KEY_UP, 'k' }, { "↑ k", "↑↓", "Select", "select the parameter above" }, on_move },
    { { KEY_DOWN, 'j' }, { "↓ j", NULL, NULL, "select the parameter below" }, on_move },
    { { '+', '=' }, { "+", "+-", "Nudge", "increase the selected parameter (x 1.1)" }, on_plus },
    { { '-', '_' }, { "-", NULL, NULL, "decrease the selected parameter (/ 1.1)" }, on_minus },
    { { '\n', '\r', KEY_ENTER }, { "Enter", "⏎", "Edit",
      "type a value for the selected parameter (Esc cancels)" }, on_enter },
    { { 'r' }, { "r", "r", "Restart", "restart from t = 0 with the panel's values" }, on_restart },
    { { '[' }, { "[", "[]", "Pace", "slower: less simulated time per second" }, on_pace },
    { { ']' }, { "]", NULL, NULL, "faster, up to max (as fast as the solver goes)" }, on_pace },
    { { 'w' }, { "w", "w", "Write", "write the panel's values as a new preset file" }, on_write },
    { { 'p' }, { "p", "p", "PNG", "render the current frame to a PNG file" }, on_png },
    { { KEY_LEFT, KEY_RIGHT, KEY_SLEFT, KEY_SRIGHT }, { "← →", "←→", "x",
      "2D: move the x cursor the time plots follow (shift: by Λ/8)" }, on_cursor },
    { { 'c' }, { "c", NULL, NULL, "2D: the time plots follow the centre band again" }, on_centre },
    { { KEY_MOUSE }, { "click", NULL, NULL,
      "on a parameter selects it; 2D: on the film, moves the x cursor" }, on_mouse },
    { { 0 }, { "wheel", NULL, NULL, "over the parameters: nudges the selected one, as + and -" },
      on_mouse },
    { { 'q', 'Q' }, { "q", "q", "Quit", "quit (Ctrl-C too); the terminal is restored" }, on_quit },
};
enum { BINDING_COUNT = sizeof bindings / sizeof bindings[0] };

size_t tui_key_count(void) { return BINDING_COUNT; }
const tui_key_help *tui_key_help_at(size_t i) { return &bindings[i].help; }

int tui_key_doc(size_t i, const char **keys, const char **help)
{
    if (i >= BINDING_COUNT)
        return 0;
    *keys = bindings[i].help.label;
    *help = bindings[i].help.help;
    return 1;
}

static unsigned normal_key(tui_app *a, int key)
{
    for (int i = 0; i < BINDING_COUNT; i++)
        for (int k = 0; k < 4 && bindings[i].keys[k]; k++)
            if (bindings[i].keys[k] == key)
                return TUI_HANDLED | bindings[i].fn(a, key);
    return 0;
}

/* ---- typing a value ---- */

static unsigned finish_edit(tui_app *a)
{
    const gel_param_desc *d = selected(a);
    double v;
    preset_error err;
    a->mode = MODE_NORMAL;
    if (a->input[0] == '\0') {
        tui_say(a, TUI_NOTE_INFO, "no value typed: %s unchanged", d->key);
        return TUI_REDRAW;
    }
    if (preset_parse_number(a->input, &v, &err)) {
        tui_say(a, TUI_NOTE_ERROR, "refused: %s = '%s': %s", d->key, a->input, err.msg);
        return TUI_REDRAW;
    }
    return apply_value(a, d, v);
}

static unsigned edit_key(tui_app *a, int key)
{
    size_t n = strlen(a->input);
    if (key == '\n' || key == '\r' || key == KEY_ENTER)
        return TUI_HANDLED | finish_edit(a);
    if (key == KEY_ESC) {
        a->mode = MODE_NORMAL;
        tui_say(a, TUI_NOTE_INFO, "edit cancelled");
    } else if (key == KEY_BACKSPACE || key == KEY_DEL || key == KEY_CTRL_H) {
        if (n > 0)
            a->input[n - 1] = '\0';
    } else if (key == KEY_CTRL_U) {
        a->input[0] = '\0';
    } else if (key >= 0x20 && key < 0x7f && n + 1 < sizeof a->input) {
        /* Anything printable is kept, so that a typo is refused with a message, not lost. */
        a->input[n] = (char)key;
        a->input[n + 1] = '\0';
    } else if (key >= 0xc0 && key <= 0xff && n + 1 < sizeof a->input) {
        /* The first byte of a non-ASCII character (a minus sign U+2212, an accent): kept as
         * '?' so that the number is refused, not read without it (U+2212 '3' as 3, '1' U+00E9 '2'
         * as 12).
         * Its continuation bytes (0x80..0xbf) are dropped below. */
        a->input[n] = '?';
        a->input[n + 1] = '\0';
    } else if (key >= 0x80 && key < 0xc0) {
        return TUI_HANDLED;
    } else {
        return 0;
    }
    return TUI_HANDLED | TUI_REDRAW;
}

unsigned tui_key(tui_app *a, int key)
{
    if (key == KEY_RESIZE)
        return TUI_HANDLED | TUI_REDRAW;
    if (a->mode == MODE_HELP) {
        a->mode = MODE_NORMAL;  /* any key closes the help, as the help says */
        return TUI_HANDLED | TUI_REDRAW;
    }
    if (a->mode == MODE_EDIT)
        return edit_key(a, key);
    return normal_key(a, key);
}
