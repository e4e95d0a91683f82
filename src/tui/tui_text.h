/* Display widths of the UTF-8 text the panel writes (it uses no double-width characters). */
#ifndef TUI_TEXT_H
#define TUI_TEXT_H

int tui_text_width(const char *s);
/* Writes s at the cursor in a field of width columns, padded with spaces. */
void tui_put_padded(const char *s, int width, int right_align);

#endif
