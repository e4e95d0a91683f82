#include "theme.h"

typedef struct {
    short fg, bg;   /* -1: the terminal's default */
    attr_t extra;   /* added to the colour */
    attr_t mono;    /* without colours */
} role_style;

static const role_style styles[ROLE_COUNT] = {
    [ROLE_NORMAL] = { -1, -1, 0, A_NORMAL },
    [ROLE_BAR] = { COLOR_BLACK, COLOR_CYAN, 0, A_REVERSE },
    [ROLE_BAR_BOLD] = { COLOR_BLACK, COLOR_CYAN, A_BOLD, A_REVERSE | A_BOLD },
    [ROLE_HEADING] = { COLOR_CYAN, -1, A_BOLD, A_BOLD },
    [ROLE_FRAME] = { COLOR_BLUE, -1, 0, A_NORMAL },
    [ROLE_DIM] = { COLOR_WHITE, -1, A_DIM, A_DIM },
    [ROLE_VALUE] = { -1, -1, A_BOLD, A_BOLD },
    [ROLE_CHANGED] = { COLOR_YELLOW, -1, A_BOLD, A_BOLD | A_UNDERLINE },
    [ROLE_SELECTED] = { COLOR_BLACK, COLOR_CYAN, 0, A_REVERSE },
    [ROLE_LIVE] = { COLOR_GREEN, -1, 0, A_NORMAL },
    [ROLE_RESTART] = { COLOR_MAGENTA, -1, A_BOLD, A_BOLD },
    [ROLE_PLOT_H] = { COLOR_GREEN, -1, A_BOLD, A_BOLD },
    [ROLE_PLOT_CU] = { COLOR_CYAN, -1, A_BOLD, A_BOLD },
    [ROLE_RUNNING] = { COLOR_BLACK, COLOR_GREEN, A_BOLD, A_REVERSE | A_BOLD },
    [ROLE_PAUSED] = { COLOR_BLACK, COLOR_YELLOW, A_BOLD, A_REVERSE },
    [ROLE_FAILED] = { COLOR_WHITE, COLOR_RED, A_BOLD, A_REVERSE | A_BLINK },
    [ROLE_OK] = { COLOR_GREEN, -1, 0, A_NORMAL },
    [ROLE_WARN] = { COLOR_YELLOW, -1, A_BOLD, A_BOLD },
    [ROLE_ERROR] = { COLOR_RED, -1, A_BOLD, A_BOLD | A_REVERSE },
    [ROLE_KEY] = { COLOR_CYAN, -1, A_BOLD, A_BOLD },
};

void tui_theme_init(tui_theme *t)
{
    t->colour = has_colors() && start_color() != ERR;
    /* -1 keeps the user's own foreground and background, where the terminal allows it. */
    int defaults = t->colour && use_default_colors() != ERR;
    for (int r = 0; r < ROLE_COUNT; r++) {
        const role_style *s = &styles[r];
        if (!t->colour) {
            t->attr[r] = s->mono;
            continue;
        }
        short fg = s->fg, bg = s->bg;
        if (!defaults) {
            fg = fg < 0 ? COLOR_WHITE : fg;
            bg = bg < 0 ? COLOR_BLACK : bg;
        }
        short pair = (short)(r + 1);
        init_pair(pair, fg, bg);
        t->attr[r] = COLOR_PAIR(pair) | s->extra;
    }
}
