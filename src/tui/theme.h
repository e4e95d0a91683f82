/* Colours by what things mean, not by where they are: every draw call names a role, and the
 * theme maps roles to colour pairs, or to plain attributes on a terminal without colours. */
#ifndef TUI_THEME_H
#define TUI_THEME_H

#include <curses.h>

typedef enum {
    ROLE_NORMAL,
    ROLE_BAR,        /* the status line's background */
    ROLE_BAR_BOLD,   /* emphasised text on it (the preset, the time) */
    ROLE_HEADING,    /* panel titles */
    ROLE_FRAME,      /* borders and plot axes */
    ROLE_DIM,        /* labels, units, things that do not apply */
    ROLE_VALUE,
    ROLE_CHANGED,    /* a value that differs from the preset */
    ROLE_SELECTED,   /* the selected row */
    ROLE_LIVE,       /* "applies live" tags */
    ROLE_RESTART,    /* "needs a restart" tags and pending values */
    ROLE_PLOT_H,
    ROLE_PLOT_CU,
    ROLE_RUNNING,
    ROLE_PAUSED,
    ROLE_FAILED,
    ROLE_OK,
    ROLE_WARN,
    ROLE_ERROR,
    ROLE_KEY,        /* a key in the hint line and the help screen */
    ROLE_COUNT
} tui_role;

typedef struct {
    attr_t attr[ROLE_COUNT];
    int colour;      /* 1 if the terminal has colours */
} tui_theme;

/* After initscr/newterm: colours if the terminal has them, attributes otherwise. */
void tui_theme_init(tui_theme *t);

static inline attr_t tui_attr(const tui_theme *t, tui_role r) { return t->attr[r]; }

#endif
