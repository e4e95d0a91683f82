#include <curses.h>
#include <string.h>

#include "tui_text.h"

/* Every character the panel writes is one column wide; continuation bytes and combining
 * marks (U+0300..U+036F, as in p̄) take none. */
int tui_text_width(const char *s)
{
    int w = 0;
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        if ((*p & 0xC0) == 0x80)
            continue;
        if ((p[0] == 0xCC && (p[1] & 0xC0) == 0x80) || (p[0] == 0xCD && p[1] < 0xB0))
            continue;
        w++;
    }
    return w;
}

void tui_put_padded(const char *s, int width, int right_align)
{
    int w = tui_text_width(s);
    if (w > width) {  /* ASCII text only gets this long */
        addnstr(s, width);
        return;
    }
    if (right_align)
        printw("%*s", width - w, "");
    addstr(s);
    if (!right_align)
        printw("%*s", width - w, "");
}
