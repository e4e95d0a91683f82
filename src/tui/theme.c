#include "theme.h"

#include <math.h>
#include <stdlib.h>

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
    [ROLE_PREV] = { COLOR_MAGENTA, -1, A_DIM, A_DIM },
    [ROLE_CURSOR] = { COLOR_YELLOW, -1, A_BOLD, A_BOLD },
    [ROLE_FLOW_UP] = { COLOR_RED, -1, A_BOLD, A_BOLD },
    [ROLE_FLOW_DOWN] = { COLOR_CYAN, -1, A_BOLD, A_NORMAL },
    [ROLE_PROF_BETA] = { COLOR_GREEN, -1, A_BOLD, A_BOLD },
    [ROLE_PROF_C] = { COLOR_YELLOW, -1, A_BOLD, A_BOLD },
    [ROLE_PROF_A] = { COLOR_RED, -1, A_BOLD, A_BOLD },
};

/* viridis at 0, 1/4, 1/2, 3/4 and 1: dark to bright, readable by the colour-blind */
static const unsigned char anchors[5][3] = {
    { 68, 1, 84 }, { 59, 82, 139 }, { 33, 145, 140 }, { 94, 201, 98 }, { 253, 231, 37 }
};
/* the 8-colour terminal's nearest to it, dark to bright */
static const short ramp8[] = { COLOR_BLACK, COLOR_BLUE, COLOR_CYAN, COLOR_GREEN, COLOR_YELLOW,
                               COLOR_WHITE };

static void viridis(double f, int rgb[3])
{
    double s = 4 * f;
    int k = s >= 4 ? 3 : (int)s;
    for (int c = 0; c < 3; c++)
        rgb[c] = (int)lround(anchors[k][c] + (s - k) * (anchors[k + 1][c] - anchors[k][c]));
}

/* Level i of n as a colour number of the tier. */
static int level_colour(tui_map_tier tier, int i, int n)
{
    int rgb[3];
    if (tier == TUI_MAP_8)
        return ramp8[i];
    viridis(n > 1 ? (double)i / (n - 1) : 0, rgb);
    if (tier == TUI_MAP_RGB)
        return (rgb[0] << 16) | (rgb[1] << 8) | rgb[2];
    int q[3];  /* xterm's 6 x 6 x 6 cube, colours 16..231 */
    for (int c = 0; c < 3; c++)
        q[c] = (int)lround(rgb[c] / 255.0 * 5);
    return 16 + 36 * q[0] + 6 * q[1] + q[2];
}

/* The map's tier and its pairs, after the roles' pairs; shades if the pairs do not fit. */
static void init_map(tui_theme *t)
{
    t->map_tier = TUI_MAP_MONO;
    t->map_levels = 8;
    t->map_pair0 = ROLE_COUNT + 1;
    if (!t->colour)
        return;
    tui_map_tier tier = COLORS >= 0x1000000 ? TUI_MAP_RGB : COLORS >= 256 ? TUI_MAP_256 : TUI_MAP_8;
    int n = tier == TUI_MAP_8 ? (int)(sizeof ramp8 / sizeof ramp8[0]) : TUI_MAP_LEVELS_MAX;
    if (t->map_pair0 + n * n > COLOR_PAIRS)
        return;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            if (init_extended_pair(t->map_pair0 + i * n + j, level_colour(tier, i, n),
                                   level_colour(tier, j, n)) == ERR)
                return;
    t->map_tier = tier;
    t->map_levels = n;
}

void tui_map_cell(const tui_theme *t, int top, int bottom, int utf8)
{
    static const char *const shades_utf8[] = { " ", "·", "░", "░", "▒", "▒", "▓", "█" };
    static const char ascii[] = " .:-=+*#";
    if (t->map_tier == TUI_MAP_MONO) {
        int m = (top + bottom + 1) / 2;
        if (utf8) {
            addstr(shades_utf8[m]);
        } else {
            addch((chtype)ascii[m]);
        }
        return;
    }
    int pair = t->map_pair0 + (utf8 ? top * t->map_levels + bottom
                                    : ((top + bottom) / 2) * (t->map_levels + 1));
    attr_set(A_NORMAL, (short)pair, NULL);
    addstr(utf8 ? "▀" : " ");  /* ASCII: one colour, the background's */
    attr_set(A_NORMAL, 0, NULL);
}

static int no_color(void)
{
    const char *v = getenv("NO_COLOR");
    return v && v[0];
}

void tui_theme_init(tui_theme *t)
{
    t->colour = !no_color() && has_colors() && start_color() != ERR;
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
    init_map(t);
}
