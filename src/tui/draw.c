/* The screen: a status line, the parameter panel on the left, the plots on the right, a
 * message line and a line of key hints; or the help screen. Drawn whole each frame (curses
 * sends only what changed), from the panel's state alone. */
#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "app.h"
#include "model_choice.h"
#include "ode.h"
#include "plot.h"

/* The film needs room for its box above the parameters and the plots. */
enum { MIN_W = 60, MIN_H = 16, MIN_W_FILM = 72, MIN_H_FILM = 22, PANEL_W = 38, PANEL_W_WIDE = 44 };

static void put(const tui_app *a, tui_role r, const char *s)
{
    attron(tui_attr(&a->theme, r));
    addstr(s);
    attroff(tui_attr(&a->theme, r));
}

static void fill_line(const tui_app *a, int y, tui_role r)
{
    attron(tui_attr(&a->theme, r));
    mvprintw(y, 0, "%*s", COLS, "");
    attroff(tui_attr(&a->theme, r));
}

/* ---- status line ---- */

static const char *state_text(const tui_app *a, tui_role *role)
{
    static const char *const utf8[] = { "▶ running", "⏸ paused", "■ done", "✖ failed" };
    static const char *const ascii[] = { "> running", "|| paused", "# done", "X failed" };
    static const tui_role roles[] = { ROLE_RUNNING, ROLE_PAUSED, ROLE_OK, ROLE_FAILED };
    *role = roles[a->view.state];
    if (a->view.state == TUI_PAUSED && a->view.busy)  /* the step under way still ends */
        return a->utf8 ? "⏸ pausing" : "|| pausing";
    return (a->utf8 ? utf8 : ascii)[a->view.state];
}

static void format_rate(double per_s, char *buf, size_t size)
{
    if (per_s >= 1e4)
        snprintf(buf, size, "%.0fk steps/s", per_s / 1e3);
    else
        snprintf(buf, size, "%.0f steps/s", per_s);
}

/* The integrator the run uses (solver.method, ode.h), as the status line names it. */
static const char *method_label(int method)
{
    static const char *const labels[ODE_METHOD_COUNT] = {
        "ESDIRK3(2)", "BDF1", "BDF2", "Crank-Nicolson", "IMEX", "Strang", "Euler",
    };
    return method >= 0 && method < ODE_METHOD_COUNT ? labels[method] : "?";
}

/* The name, the fields, and the state at the right end; the separators shrink to fit,
 * and the preset name is cut only when single spaces are not enough. */
static void draw_status(const tui_app *a)
{
    char t[40], dt[32], rate[32], pace[32], state_box[32];
    tui_role state_role;
    snprintf(state_box, sizeof state_box, " %s ", state_text(a, &state_role));
    snprintf(t, sizeof t, "t = %.2f %s", a->view.out.t, tui_tau(a));
    if (a->view.stats.steps > 0 && isfinite(a->view.stats.dt))
        snprintf(dt, sizeof dt, "dt %.3g", a->view.stats.dt);
    else
        snprintf(dt, sizeof dt, "dt -");  /* no step taken yet, or a failed one */
    format_rate(a->steps_per_s, rate, sizeof rate);
    tui_rate_label(a, pace, sizeof pace);
    const char *fields[] = { t, dt, method_label(a->view.cfg.solver.method),
                             gel_model_short(&a->view.cfg), rate, pace };
    int n = 6, name_w = (int)strlen(a->name);
    int left = COLS - 1 - name_w - tui_text_width(state_box);
    for (int i = 0; i < n; i++)
        left -= tui_text_width(fields[i]);
    const char *sep = left >= 3 * (n + 1) ? (a->utf8 ? " │ " : " | ") : left >= 2 * (n + 1) ? "  " : " ";
    if (left < n + 1)
        name_w += left - (n + 1);
    fill_line(a, 0, ROLE_BAR);
    attron(tui_attr(&a->theme, ROLE_BAR_BOLD));
    mvaddch(0, 0, ' ');
    addnstr(a->name, name_w > 1 ? name_w : 1);
    attroff(tui_attr(&a->theme, ROLE_BAR_BOLD));
    for (int i = 0; i < n; i++) {
        put(a, ROLE_BAR, sep);
        put(a, i == 0 ? ROLE_BAR_BOLD : ROLE_BAR, fields[i]);
    }
    move(0, COLS - tui_text_width(state_box));
    put(a, state_role, state_box);
}

/* ---- parameter panel ---- */

typedef struct {
    const char *tag;
    tui_role tag_role, value_role;
} param_look;

static param_look look_of(const tui_app *a, const gel_param_desc *d)
{
    double v = gel_param_get(&a->edit, d), running = gel_param_get(&a->view.cfg, d);
    double preset = gel_param_get(&a->preset->cfg, d);
    param_look l = { "live", ROLE_LIVE, v != preset ? ROLE_CHANGED : ROLE_VALUE };
    if (d->apply == GEL_APPLY_RESTART)
        l = (param_look){ "restart", ROLE_DIM, l.value_role };
    if (v != running && d->apply == GEL_APPLY_RESTART)
        l = (param_look){ "pending", ROLE_RESTART, ROLE_RESTART };
    else if (v != running)
        l.tag = "...";  /* sent, not yet applied by the solver thread */
    if (tui_param_2d_only(d) && a->view.dimension == 1)
        l = (param_look){ "2D", ROLE_DIM, ROLE_DIM };
    return l;
}

/* One column of a parameter row, then a space; the selected row is drawn in one colour. */
static void field(const tui_app *a, int sel, tui_role r, const char *text, int width, int right)
{
    tui_role role = sel ? ROLE_SELECTED : r;
    attron(tui_attr(&a->theme, role));
    tui_put_padded(text, width, right);
    addch(' ');
    attroff(tui_attr(&a->theme, role));
}

/* "▸ gamma      5.2389 p̄     live   ": marker and name, value, unit, how it applies. */
static void draw_param_row(const tui_app *a, int i, int y, int x, int w)
{
    const gel_param_desc *d = a->params.d[i];
    param_look l = look_of(a, d);
    char num[32];
    int sel = i == a->selected;
    tui_format_param(d, gel_param_get(&a->edit, d), num, sizeof num);
    move(y, x);
    field(a, sel, ROLE_NORMAL, sel ? (a->utf8 ? "▸" : ">") : "", 1, 0);
    field(a, sel, ROLE_NORMAL, tui_param_name(d), w - 2 - 1 - 11 - 6 - 8, 0);
    field(a, sel, l.value_role, num, 10, 1);
    field(a, sel, ROLE_DIM, tui_unit_short(d->unit, a->utf8), 5, 0);
    field(a, sel, l.tag_role, l.tag, 7, 0);
}

/* Up to `lines` lines of text wrapped at spaces into width columns (ASCII text). */
static int wrap(const char *text, int y, int x, int width, int lines)
{
    int row = 0;
    while (*text && row < lines) {
        int n = (int)strlen(text);
        if (n > width) {
            n = width;
            while (n > 0 && text[n] != ' ')
                n--;
            if (n == 0)
                n = width;
        }
        mvaddnstr(y + row++, x, text, n);
        text += n;
        while (*text == ' ')
            text++;
    }
    return row;
}

/* The selected parameter: key, meaning, range, how a change applies, and a pending value. */
static void draw_detail(const tui_app *a, int y, int x, int w, int h)
{
    const gel_param_desc *d = a->params.d[a->selected];
    double v = gel_param_get(&a->edit, d), running = gel_param_get(&a->view.cfg, d);
    char accepts[80], range[128];
    tui_format_range(d, accepts, sizeof accepts);
    snprintf(range, sizeof range, "%s, %s", accepts,
             d->apply == GEL_APPLY_LIVE ? "applies live" : "needs a restart");
    attron(tui_attr(&a->theme, ROLE_HEADING));
    mvaddnstr(y, x, d->key, w);
    attroff(tui_attr(&a->theme, ROLE_HEADING));
    attron(tui_attr(&a->theme, ROLE_DIM));
    int row = 1 + wrap(d->help, y + 1, x, w, h - 3);
    mvaddnstr(y + row++, x, range, w);
    attroff(tui_attr(&a->theme, ROLE_DIM));
    if (v != running && d->apply == GEL_APPLY_RESTART && row < h) {
        char pending[96], num[32];
        tui_format_param(d, running, num, sizeof num);
        snprintf(pending, sizeof pending, "r applies it; the run uses %s", num);
        attron(tui_attr(&a->theme, ROLE_RESTART));
        mvaddnstr(y + row, x, pending, w);
        attroff(tui_attr(&a->theme, ROLE_RESTART));
    }
}

/* Keeps where the rows are, so that the mouse can find the parameter under it. */
static void draw_params(tui_app *a, int y, int x, int h, int w)
{
    tui_box(&a->theme, y, x, h, w, "parameters", a->utf8);
    int spare = h - 2 - a->params.n;  /* the detail goes below the list, if there is room */
    int detail = spare >= 5 ? 5 : spare >= 3 ? spare : 0;
    int rows = h - 2 - detail;
    int first = 0;
    if (a->selected >= rows)  /* keep the selection in view on short terminals */
        first = a->selected - rows + 1;
    for (int i = first; i < a->params.n && i - first < rows; i++)
        draw_param_row(a, i, y + 1 + i - first, x + 1, w - 2);
    a->params_y = y, a->params_x = x, a->params_h = h, a->params_w = w;
    a->params_first = first;
    a->params_rows = rows < a->params.n - first ? rows : a->params.n - first;
    if (detail)
        draw_detail(a, y + h - 1 - detail, x + 2, w - 4, detail);
}

/* ---- plots ---- */

static double peak(const tui_samples *s, int ix, double *at)
{
    double best = -INFINITY;
    *at = 0;
    for (size_t i = 0; i < s->n; i++)
        if (tui_samples_value(s, i, 0, ix) > best) {
            best = tui_samples_value(s, i, 0, ix);
            *at = s->v[i].t;
        }
    return best;
}

/* "h(t)" and where it is taken: the centre band (the outputs'), or the cursor's x. */
static void plot_title(const tui_app *a, const char *what, int with_peak, char *buf, size_t size)
{
    double at, top = peak(&a->history, a->cursor, &at);
    int n = snprintf(buf, size, "%s", what);
    if (a->cursor >= 0 && a->film.nx > 1)
        n += snprintf(buf + n, size - (size_t)n, " at x = %.3f %s",
                      (double)a->cursor / a->film.nx, a->utf8 ? "Λ" : "L");
    if (with_peak && a->history.n > 1 && (size_t)n < size)
        snprintf(buf + n, size - (size_t)n, " %s peak %.5g at t = %.3g %s",
                 a->utf8 ? "·" : "-", top, at, tui_tau(a));
}

static void draw_plots(const tui_app *a, int y, int x, int h, int w)
{
    const gel_run_opts *r = &a->view.cfg.run;
    double xmax = fmin(tui_nice_ceil(fmax(a->view.out.t, 10 * r->output_dt)), r->t_end);
    char title[128], cu_title[96];
    plot_title(a, "gel height h(t)", w >= 60 + (a->cursor >= 0 ? 20 : 0), title, sizeof title);
    plot_title(a, a->utf8 ? "bound copper ∫ b dz" : "bound copper, int b dz", 0, cu_title,
               sizeof cu_title);
    const char *acid = a->utf8 ? "◂ acid replaced" : "< acid replaced";
    const char *acid_short = a->utf8 ? "◂ acid" : "< acid";
    tui_plot_spec hs = { title, "H", 0, a->cursor, ROLE_PLOT_H, xmax, a->view.cfg.event.time,
                         { acid, acid_short }, a->utf8 };
    tui_plot_spec cs = { cu_title, a->utf8 ? "φ·H" : "phi*H", 1, a->cursor, ROLE_PLOT_CU, xmax,
                         a->view.cfg.event.time, { acid, acid_short }, a->utf8 };
    const tui_samples *prev = a->prev.n > 0 ? &a->prev : NULL;
    int top_h = h / 2 + h % 2;
    tui_plot_draw(&a->theme, &hs, &a->history, prev, y, x, top_h, w);
    tui_plot_draw(&a->theme, &cs, &a->history, prev, y + top_h, x, h - top_h, w);
}

/* ---- the body: the film across the top (2D) or the profiles under the plots (1D) ---- */

static void draw_body_2d(tui_app *a, int y, int h, int pw)
{
    int fh = h * 9 / 20 > 10 ? h * 9 / 20 : 10;
    tui_draw_film(a, y, 0, fh, COLS);
    draw_params(a, y + fh, 0, h - fh, pw);
    draw_plots(a, y + fh, pw, h - fh, COLS - pw);
}

static void draw_body_1d(tui_app *a, int y, int h, int pw)
{
    int ph = h / 3 > 7 ? h / 3 : 7;
    draw_params(a, y, 0, h, pw);
    if (h - ph < 10)
        ph = 0;  /* a short terminal: the plots only */
    draw_plots(a, y, pw, h - ph, COLS - pw);
    if (ph)
        tui_draw_profiles(a, y + h - ph, pw, ph, COLS - pw);
}

/* ---- message and hints ---- */

static void draw_message(const tui_app *a, int y)
{
    static const tui_role roles[] = { ROLE_NORMAL, ROLE_OK, ROLE_WARN, ROLE_ERROR };
    move(y, 0);
    clrtoeol();
    if (a->mode == MODE_EDIT) {
        const gel_param_desc *d = a->params.d[a->selected];
        put(a, ROLE_HEADING, " ");
        put(a, ROLE_HEADING, d->key);
        put(a, ROLE_NORMAL, " = ");
        put(a, ROLE_VALUE, a->input);
        put(a, ROLE_SELECTED, " ");
        put(a, ROLE_DIM, "  Enter applies, Esc cancels");
        return;
    }
    attron(tui_attr(&a->theme, roles[a->message_level]));
    mvaddch(y, 0, ' ');
    addnstr(a->message, COLS - 2);
    attroff(tui_attr(&a->theme, roles[a->message_level]));
}

/* The table's key names in ASCII, for terminals that are not UTF-8. */
static const char *key_text(const tui_app *a, const char *k)
{
    static const char *const map[][2] = {
        { "␣", "Spc" }, { "↑↓", "j/k" }, { "⏎", "Ent" }, { "↑ k", "Up k" }, { "↓ j", "Down j" },
        { "←→", "<>" }, { "← →", "Lt Rt" },
    };
    for (size_t i = 0; !a->utf8 && i < sizeof map / sizeof map[0]; i++)
        if (strcmp(k, map[i][0]) == 0)
            return map[i][1];
    return k;
}

static int hint_width(const tui_app *a, const tui_key_help *k)
{
    return tui_text_width(key_text(a, k->hint_key)) + (int)strlen(k->hint) + 1;
}

/* htop's function-key line: each key, then its word on the bar colour. Keys that do not
 * fit are left out, but never the last one (quit). */
static void draw_hints(const tui_app *a, int y)
{
    size_t n = tui_key_count();
    int x = 0, last_w = hint_width(a, tui_key_help_at(n - 1));
    move(y, 0);
    for (size_t i = 0; i < n; i++) {
        const tui_key_help *k = tui_key_help_at(i);
        int need = k->hint_key ? hint_width(a, k) : 0;
        if (!k->hint_key || x + need + (i + 1 < n ? last_w : 0) > COLS)
            continue;
        move(y, x);
        put(a, ROLE_KEY, key_text(a, k->hint_key));
        put(a, ROLE_BAR, k->hint);
        x += need;
    }
}

/* ---- help screen ---- */

static void draw_help(const tui_app *a)
{
    int w = COLS < 84 ? COLS : 84, x = (COLS - w) / 2, y = 0;
    int h = LINES;
    tui_box(&a->theme, y, x, h, w, "gelview control panel: keys", a->utf8);
    int row = y + 2;
    for (size_t i = 0; i < tui_key_count() && row < y + h - 3; i++, row++) {  /* keys first */
        const tui_key_help *k = tui_key_help_at(i);
        attron(tui_attr(&a->theme, ROLE_KEY));
        move(row, x + 3);
        tui_put_padded(key_text(a, k->label), 9, 0);
        attroff(tui_attr(&a->theme, ROLE_KEY));
        mvaddnstr(row, x + 13, k->help, w - 15);
    }
    static const char *const legend[] = {
        "live     applies from the current time on: the solver restarts its",
        "         integrator there with a fresh Jacobian and goes on",
        "restart  changes the initial state or the grid: marked pending, applied",
        "         by r (restart from t = 0); a changed value is shown in colour",
        "pace     simulated time per second of wall time; max: as fast as it goes",
    };
    row++;
    for (size_t i = 0; i < 5 && row < y + h - 2; i++, row++) {
        attron(tui_attr(&a->theme, ROLE_DIM));
        mvaddnstr(row, x + 3, legend[i], w - 5);
        attroff(tui_attr(&a->theme, ROLE_DIM));
    }
    attron(tui_attr(&a->theme, ROLE_HEADING));
    mvaddnstr(y + h - 2, x + 3, "any key returns to the panel", w - 5);
    attroff(tui_attr(&a->theme, ROLE_HEADING));
}

static int is_film(const tui_app *a) { return a->view.dimension == 2 && a->film.nx > 1; }

void tui_draw(tui_app *a)
{
    int min_w = is_film(a) ? MIN_W_FILM : MIN_W, min_h = is_film(a) ? MIN_H_FILM : MIN_H;
    erase();
    a->film_w = 0;
    a->params_rows = 0;
    if (COLS < min_w || LINES < min_h) {
        char line[96];
        snprintf(line, sizeof line, "terminal %dx%d too small: gelview needs %dx%d (q quits)",
                 COLS, LINES, min_w, min_h);
        mvaddnstr(0, 0, line, COLS);
    } else if (a->mode == MODE_HELP) {
        draw_help(a);
    } else {
        int pw = COLS >= 120 ? PANEL_W_WIDE : PANEL_W, body = LINES - 3;
        draw_status(a);
        if (is_film(a))
            draw_body_2d(a, 1, body, pw);
        else
            draw_body_1d(a, 1, body, pw);
        draw_message(a, LINES - 2);
        draw_hints(a, LINES - 1);
    }
    refresh();
}
