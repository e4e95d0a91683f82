/* The control panel's run-loop state and the functions of its parts (drawing, keys, files).
 * Only run.c owns a tui_app; everything else receives it. Internal to src/tui. */
#ifndef TUI_APP_H
#define TUI_APP_H

#include "params.h"
#include "preset.h"
#include "samples.h"
#include "tui_text.h"
#include "theme.h"
#include "tui.h"
#include "worker.h"

/* What a key handler asks of the main loop, which alone redraws and quits. */
enum { TUI_HANDLED = 1, TUI_REDRAW = 2, TUI_QUIT = 4 };

typedef enum { MODE_NORMAL, MODE_HELP, MODE_EDIT } tui_mode;

enum { TUI_INPUT_MAX = 48 };

typedef struct {
    const preset *preset;
    const tui_opts *opts;
    const char *name;           /* the preset file's base name */
    tui_worker *worker;
    tui_view view;              /* the solver thread's latest state */
    tui_samples history;        /* what the plots show (this generation) */
    tui_samples fresh;          /* hand-over buffer for tui_worker_poll */
    tui_samples prev;           /* the run before the last restart, drawn faint behind */
    tui_film film;              /* the fields at view.out.t (the worker's film_seq) */
    tui_film film0;             /* the fields at t = 0 of this run */
    int cursor;                 /* the x point the time plots follow (-1: the centre band) */
    int film_x, film_w;         /* the film's columns on the screen, for the mouse (0: none) */
    int film_y, film_h;
    int params_y, params_x, params_h, params_w;  /* the parameters' box, for the mouse */
    int params_first, params_rows;  /* the first parameter shown and how many (0: no box) */
    unsigned long generation;   /* of the history */
    unsigned long note_seq;     /* last solver note shown */
    gel_config edit;            /* the panel's values: what the run should use; live ones
                                   are sent at once, restart ones wait for r */
    unsigned long refusals;     /* live changes the solver refused, as last seen */
    tui_param_list params;
    int selected;               /* row of the parameter panel */
    int rate_index;             /* into the pacing ladder */
    int paused;                 /* as last asked of the solver thread */
    tui_mode mode;
    char input[TUI_INPUT_MAX];  /* the value being typed (MODE_EDIT) */
    char message[TUI_NOTE_MAX];
    tui_note_level message_level;
    double rate_wall;           /* steps per second, measured every half second */
    long rate_steps;
    double steps_per_s;
    tui_theme theme;
    int utf8;
} tui_app;

/* draw.c */
void tui_draw(tui_app *a);

/* draw_film.c: the 2D film's box (h(x), the flow, b(x, z), the cursor) and the 1D
 * column's profiles */
void tui_draw_film(tui_app *a, int y, int x, int h, int w);
void tui_draw_profiles(const tui_app *a, int y, int x, int h, int w);
/* The x point at the centre band, and the cursor's point (the centre band's if -1). */
int tui_cursor_point(const tui_app *a);

/* keys.c */
unsigned tui_key(tui_app *a, int key);
void tui_say(tui_app *a, tui_note_level level, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
double tui_rate(const tui_app *a);        /* tau per wall second; 0: as fast as possible */
int tui_rate_default(void);               /* index of the starting pace */
void tui_rate_label(const tui_app *a, char *buf, size_t size);
const char *tui_tau(const tui_app *a);

typedef struct {
    const char *label;     /* the keys, as the help screen shows them */
    const char *hint_key;  /* the hint line's key and word (NULL: help screen only) */
    const char *hint;
    const char *help;      /* one line for the help screen */
} tui_key_help;
size_t tui_key_count(void);
const tui_key_help *tui_key_help_at(size_t i);

/* files.c */
void tui_write_preset(tui_app *a);
void tui_render_frame(tui_app *a);

#endif
