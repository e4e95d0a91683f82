/* tui_run: the terminal, the signals, the solver thread and the run loop. The loop alone
 * redraws and quits, on the flags the key handlers return; it wakes at least every frame
 * so that keys are answered within one frame whatever the solver is doing. */
#include <curses.h>
#include <langinfo.h>
#include <locale.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "gel_clock.h"
#include "app.h"
#include "model_choice.h"
#include "run_hooks.h"

/* The film keeps two numbers per point and sample: 4096 samples of 160 points are 10 MB. */
enum { FRAME_MS = 33, HISTORY_MAX = 1 << 16, HISTORY_MAX_FILM = 1 << 12 };

/* ---- signals ---- */

/* Signal handlers can reach only static storage: the request to quit (Ctrl-C, SIGTERM,
 * SIGHUP), seen by the run loop within a frame, and the dispositions to restore. */
static volatile sig_atomic_t quit_signal;
static const int quit_signals[] = { SIGINT, SIGTERM, SIGHUP };
static const int crash_signals[] = { SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL };
enum { N_QUIT = 3, N_CRASH = 5 };
static struct sigaction saved_quit[N_QUIT], saved_crash[N_CRASH];

static void on_quit_signal(int sig) { quit_signal = sig; }

/* A crash: give the terminal back (endwin is not async-signal-safe, but the process is
 * going down and a raw terminal is worse), then let the previous handler (the default, or a
 * sanitizer's report) deal with the signal. */
static void on_crash_signal(int sig)
{
    endwin();
    for (int i = 0; i < N_CRASH; i++)
        if (crash_signals[i] == sig)
            sigaction(sig, &saved_crash[i], NULL);
    raise(sig);
}

static void install_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sigemptyset(&sa.sa_mask);
    sa.sa_handler = on_quit_signal;
    quit_signal = 0;
    for (int i = 0; i < N_QUIT; i++)
        sigaction(quit_signals[i], &sa, &saved_quit[i]);
    sa.sa_handler = on_crash_signal;
    sa.sa_flags = SA_NODEFER;  /* so that the re-raised signal is delivered at once */
    for (int i = 0; i < N_CRASH; i++)
        sigaction(crash_signals[i], &sa, &saved_crash[i]);
}

static void restore_signals(void)
{
    for (int i = 0; i < N_QUIT; i++)
        sigaction(quit_signals[i], &saved_quit[i], NULL);
    for (int i = 0; i < N_CRASH; i++)
        sigaction(crash_signals[i], &saved_crash[i], NULL);
}

/* ---- the terminal ---- */

/* UTF-8 output from the user's locale, but numbers in the C locale: the preset reader and
 * writer use strtod/printf (preset.h). Returns 1 if the terminal's charset is UTF-8. */
static int set_locale(void)
{
    setlocale(LC_ALL, "");
    setlocale(LC_NUMERIC, "C");
    return strcmp(nl_langinfo(CODESET), "UTF-8") == 0;
}

static SCREEN *open_terminal(void)
{
    SCREEN *scr = newterm(NULL, stdout, stdin);  /* unlike initscr, returns on failure */
    if (!scr)
        return NULL;
    set_term(scr);
    cbreak();  /* Ctrl-C stays a signal, handled like q */
    noecho();
    nonl();
    keypad(stdscr, TRUE);
    curs_set(0);
    set_escdelay(25);  /* Esc cancels an edit at once, not after a second */
    /* a click selects a parameter or moves the film's cursor; the wheel nudges a parameter */
    mousemask(BUTTON1_PRESSED | BUTTON1_CLICKED | BUTTON4_PRESSED | BUTTON5_PRESSED, NULL);
    mouseinterval(0);
    timeout(FRAME_MS);
    return scr;
}

static void close_terminal(SCREEN *scr)
{
    endwin();
    delscreen(scr);
}

/* ---- the loop ---- */

static void measure_speed(tui_app *a)
{
    double now = gel_clock();
    long steps = a->view.stats.steps;
    if (steps < a->rate_steps) {  /* a restart: counting starts again */
        a->rate_steps = steps;
        a->rate_wall = now;
    }
    if (now - a->rate_wall < 0.5)
        return;
    a->steps_per_s = (double)(steps - a->rate_steps) / (now - a->rate_wall);
    a->rate_steps = steps;
    a->rate_wall = now;
}

/* Takes the solver thread's news; returns 1 if anything visible changed. */
static int take_news(tui_app *a)
{
    tui_view old = a->view;
    tui_worker_poll(a->worker, &a->view, &a->fresh, &a->film);
    if (a->view.generation != a->generation) {  /* a restart: this run is the one to compare */
        a->generation = a->view.generation;
        tui_samples tmp = a->prev;
        a->prev = a->history;
        a->history = tmp;
        tui_samples_clear(&a->history);
    }
    if (a->view.film_seq != old.film_seq && a->film.t == 0 && tui_film_copy(&a->film0, &a->film))
        tui_say(a, TUI_NOTE_WARN, "out of memory: no t = 0 profile");
    if (a->cursor >= a->film.nx)  /* a restart with fewer points */
        a->cursor = -1;
    if (a->view.refusals != a->refusals) {  /* show the values the run really uses */
        a->refusals = a->view.refusals;
        tui_params_take_live(&a->edit, &a->view.cfg);
    }
    if (tui_samples_append(&a->history, &a->fresh))
        tui_say(a, TUI_NOTE_WARN, "out of memory: the plots miss samples");
    if (a->history.n > (a->history.nx > 0 ? HISTORY_MAX_FILM : HISTORY_MAX))
        tui_samples_thin(&a->history);
    if (a->view.note.seq != a->note_seq) {
        a->note_seq = a->view.note.seq;
        tui_say(a, a->view.note.level, "%s", a->view.note.text);
    }
    measure_speed(a);
    return a->fresh.n > 0 || old.state != a->view.state || old.note.seq != a->view.note.seq ||
           old.busy != a->view.busy || old.generation != a->view.generation ||
           old.film_seq != a->view.film_seq;
}

static void run_loop(tui_app *a)
{
    unsigned flags = TUI_REDRAW;
    double last_draw = 0;
    while (!quit_signal) {
        if (take_news(a))
            flags |= TUI_REDRAW;
        if ((flags & TUI_REDRAW) || gel_clock() - last_draw > 1.0) {
            tui_draw(a);
            last_draw = gel_clock();
        }
        flags = 0;
        int key = getch();  /* waits at most a frame */
        if (key != ERR)
            flags = tui_key(a, key);
        if (flags & TUI_QUIT)
            break;
    }
}

static void app_init(tui_app *a, const preset *p, const tui_opts *opts, int utf8)
{
    const char *slash = strrchr(p->file, '/');
    a->preset = p;
    a->opts = opts;
    a->name = p->file[0] ? (slash ? slash + 1 : p->file) : "defaults";
    a->edit = p->cfg;
    a->utf8 = utf8;
    a->rate_index = tui_rate_default();
    a->cursor = -1;
    tui_params_list(&a->params);
    tui_say(a, TUI_NOTE_INFO, "? shows the keys; + and - nudge the selected parameter");
    gel_config c = p->cfg;
    gel_model_choice mc;
    const gel_shown panel = { "the panel", GEL_SHOWS_ALL };
    gel_model_resolve(&c, &panel, 1, &mc);
    if (mc.n_warnings > 0)  /* an explicit model setting that does not hold what it shows */
        tui_say(a, TUI_NOTE_WARN, "%s", mc.warning[0]);
}

/* The solver thread (which owns sim once started) and the panel's buffers. */
static void app_free(tui_app *a, gel_sim *sim)
{
    if (a->worker)
        tui_worker_free(&a->worker);  /* frees sim */
    else
        gel_sim_free(&sim);
    tui_samples_free(&a->history);
    tui_samples_free(&a->fresh);
    tui_samples_free(&a->prev);
    tui_film_free(&a->film);
    tui_film_free(&a->film0);
    free(a);
}

/* After the terminal is given back: a file that could not be written in full is an error. */
static io_status close_record(tui_record **rec, io_status st, io_error *err)
{
    char msg[TUI_NOTE_MAX];
    if (tui_record_close(rec, msg, sizeof msg) && st == IO_OK)
        return io_fail(err, IO_EFAIL, "gelview: %s", msg);
    return st;
}

io_status tui_run(const preset *p, const tui_opts *opts, io_error *err)
{
    gel_sim *sim = NULL;
    tui_record *rec = NULL;
    io_status st = run_sim_create(p, "", &sim, err); /* before the terminal is taken */
    if (st == IO_OK && (opts->csv || opts->profiles) &&
        (st = tui_record_open(opts->csv, opts->profiles, gel_sim_dimension(sim), &rec, err)))
        gel_sim_free(&sim);
    if (st != IO_OK)
        return st;
    tui_app *a = calloc(1, sizeof *a);
    if (!a) {
        gel_sim_free(&sim);
        return close_record(&rec, io_fail(err, IO_EFAIL, "out of memory"), err);
    }
    app_init(a, p, opts, set_locale());
    install_signals();
    SCREEN *scr = open_terminal();
    if (scr && tui_worker_start(sim, opts, rec, tui_rate(a), 0, a->utf8, &a->worker) == 0) {
        tui_theme_init(&a->theme);
        run_loop(a);
    }
    if (scr)
        close_terminal(scr);
    restore_signals();
    if (!scr)
        st = io_fail(err, IO_EFAIL, "cannot open the terminal (TERM=%s); try --headless",
                     getenv("TERM") ? getenv("TERM") : "unset");
    else if (!a->worker)
        st = io_fail(err, IO_EFAIL, "cannot start the solver thread");
    else if (quit_signal == SIGTERM)  /* exit 143 like the headless run; Ctrl-C is a quit key */
        st = io_fail(err, IO_ESIGTERM, "stopped by SIGTERM");
    app_free(a, sim);
    return close_record(&rec, st, err);
}
