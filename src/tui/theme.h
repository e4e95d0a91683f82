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
    ROLE_PREV,       /* the previous run's curves, for comparison after r */
    ROLE_CURSOR,     /* the x cursor on the film */
    ROLE_FLOW_UP,    /* fluid leaving the gel */
    ROLE_FLOW_DOWN,  /* fluid entering it */
    ROLE_PROF_BETA,  /* the 1D profiles (b uses ROLE_PLOT_CU) */
    ROLE_PROF_C,
    ROLE_PROF_A,
    ROLE_COUNT
} tui_role;

/* How the colour map of the film is drawn, the best the terminal has. */
typedef enum { TUI_MAP_RGB, TUI_MAP_256, TUI_MAP_8, TUI_MAP_MONO } tui_map_tier;

enum { TUI_MAP_LEVELS_MAX = 16 };

typedef struct {
    attr_t attr[ROLE_COUNT];
    int colour;      /* 1 if the terminal has colours (and NO_COLOR is not set) */
    tui_map_tier map_tier;
    int map_levels;  /* colours of the map (the shades of the monochrome one) */
    int map_pair0;   /* pair of (top level i, bottom level j): map_pair0 + i * levels + j */
} tui_theme;

/* After initscr/newterm: colours if the terminal has them and NO_COLOR is unset or empty
 * (no-color.org), attributes otherwise; the film's colour map in true colour, 256 or 8
 * colours, or shades. */
void tui_theme_init(tui_theme *t);

/* One character cell of the colour map with level top over level bottom (0..levels-1):
 * a half block in two colours, or one shade of their mean (ASCII when utf8 is 0). */
void tui_map_cell(const tui_theme *t, int top, int bottom, int utf8);

static inline attr_t tui_attr(const tui_theme *t, tui_role r) { return t->attr[r]; }

#endif
