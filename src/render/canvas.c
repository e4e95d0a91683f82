#include "canvas.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const gv_rgba GV_BLACK = { 0, 0, 0, 1 };

static gv_batch *all_batches(gv_canvas *c, int i)
{
    gv_batch *b[] = { &c->field[0], &c->field[1], &c->lines, &c->bars[0], &c->bars[1],
                      &c->over, &c->text[0], &c->text[1], &c->grid[0].quads,
                      &c->grid[1].quads };
    return i < (int)(sizeof b / sizeof b[0]) ? b[i] : NULL;
}

void gv_canvas_init(gv_canvas *c)
{
    memset(c, 0, sizeof *c);
    for (int i = 0; i < 2; i++) {
        gv_batch_init(&c->field[i], GV_FIELD_STRIDE);
        gv_batch_init(&c->bars[i], GV_FIELD_STRIDE);
        gv_grid_init(&c->grid[i]);
    }
    gv_batch_init(&c->lines, GV_SOLID_STRIDE);
    gv_batch_init(&c->over, GV_SOLID_STRIDE);
    for (int i = 0; i < GV_FONTS; i++)
        gv_batch_init(&c->text[i], GV_TEXT_STRIDE);
}

void gv_canvas_clear(gv_canvas *c)
{
    gv_batch *b;
    for (int i = 0; (b = all_batches(c, i)); i++)
        gv_batch_clear(b);
}

void gv_canvas_free(gv_canvas *c)
{
    gv_batch *b;
    for (int i = 0; (b = all_batches(c, i)); i++)
        gv_batch_free(b);
    for (int i = 0; i < 2; i++)
        gv_grid_free(&c->grid[i]);
}

int gv_canvas_failed(const gv_canvas *c)
{
    gv_batch *b;
    int failed = 0;
    for (int i = 0; (b = all_batches((gv_canvas *)c, i)); i++)
        failed |= b->failed;
    return failed;
}

void gv_label(gv_canvas *c, int font, const char *s, float x, float y, gv_halign ha,
              gv_valign va, int vertical)
{
    gv_text(&c->text[font], c->font[font], s, x, y, c->fscale, ha, va, vertical, GV_BLACK);
}

float gv_label_width(const gv_canvas *c, int font, const char *s)
{
    return gv_text_width(c->font[font], s, c->fscale);
}

int gv_nice_ticks(double lo, double hi, int max, double *out)
{
    double span = hi - lo;
    if (!(span > 0) || max < 2)
        return 0;
    double raw = span / (max - 1), p = pow(10, floor(log10(raw))), step = 10 * p;
    static const double mult[] = { 1, 2, 2.5, 5, 10 };
    for (int i = 0; i < 5; i++)
        if (mult[i] * p >= raw) {
            step = mult[i] * p;
            break;
        }
    int n = 0;
    for (double k = ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * span && n < max; k++)
        out[n++] = fabs(k * step) < 1e-12 * span ? 0 : k * step;
    return n;
}

/* Replaces a leading '-' by U+2212, the typographic minus. */
static void real_minus(char *buf, size_t size)
{
    if (buf[0] != '-' || strlen(buf) + 3 > size)
        return;
    memmove(buf + 3, buf + 1, strlen(buf));
    memcpy(buf, "\xE2\x88\x92", 3);
}

void gv_tick_label(double v, int log, char *buf, size_t size)
{
    static const char *const sup[10] = { "\xE2\x81\xB0", "\xC2\xB9", "\xC2\xB2", "\xC2\xB3",
        "\xE2\x81\xB4", "\xE2\x81\xB5", "\xE2\x81\xB6", "\xE2\x81\xB7", "\xE2\x81\xB8",
        "\xE2\x81\xB9" };
    if (!log) {
        snprintf(buf, size, "%g", v);
        real_minus(buf, size);
        return;
    }
    int e = (int)lround(log10(v));
    snprintf(buf, size, "10%s%s%s", e < 0 ? "\xE2\x81\xBB" : "",
             abs(e) >= 10 ? sup[abs(e) / 10] : "", sup[abs(e) % 10]);
}

/* Tick values of a colour bar: decades on a log scale, nice numbers on a linear one. */
static int bar_ticks(const gv_scale *sc, double *v, int max)
{
    if (!sc->log)
        return gv_nice_ticks(sc->lo, sc->hi, 6, v);
    int n = 0;
    for (int e = (int)ceil(log10(sc->lo) - 1e-9); e <= (int)floor(log10(sc->hi) + 1e-9) &&
         n < max; e++)
        v[n++] = pow(10, e);
    return n;
}

float gv_colorbar_extra(const gv_canvas *c, const gv_scale *sc)
{
    double v[16];
    char buf[32];
    float w = 0;
    int n = bar_ticks(sc, v, 16);
    for (int i = 0; i < n; i++) {
        gv_tick_label(v[i], sc->log, buf, sizeof buf);
        float lw = gv_label_width(c, GV_FONT_SMALL, buf);
        w = lw > w ? lw : w;
    }
    return 0.4f * c->unit + 0.3f * c->unit + w + 0.5f * c->unit + 1.2f * c->unit;
}

void gv_colorbar(gv_canvas *c, int slot, const float *r, const gv_scale *sc, const char *label,
                 const char *short_label)
{
    if (gv_label_width(c, GV_FONT_SMALL, label) > r[3] - r[1])
        label = short_label;
    const float xy[8] = { r[0], r[3], r[2], r[3], r[2], r[1], r[0], r[1] };
    const float s[4] = { 0, 0, 1, 1 };
    gv_field_quad(&c->bars[slot], xy, s);
    gv_frame(c, r, 0.08f * c->unit);
    double v[16];
    char buf[32];
    int n = bar_ticks(sc, v, 16);
    float tick = 0.4f * c->unit, lw = 0.08f * c->unit, widest = 0;
    for (int i = 0; i < n; i++) {
        float y = r[3] - gv_scale_map(sc, v[i]) * (r[3] - r[1]);
        gv_line(&c->over, r[2], y, r[2] + tick, y, lw, GV_BLACK);
        gv_tick_label(v[i], sc->log, buf, sizeof buf);
        gv_label(c, GV_FONT_SMALL, buf, r[2] + tick + 0.3f * c->unit, y, GV_LEFT, GV_MIDDLE, 0);
        float w = gv_label_width(c, GV_FONT_SMALL, buf);
        widest = w > widest ? w : widest;
    }
    float lx = r[2] + tick + 0.3f * c->unit + widest + 0.5f * c->unit;
    gv_label(c, GV_FONT_SMALL, label, lx, 0.5f * (r[1] + r[3]), GV_CENTER, GV_TOP, 1);
}

void gv_frame(gv_canvas *c, const float *r, float width)
{
    float h = 0.5f * width;  /* four bars centred on the edges, overlapping at the corners */
    gv_solid_rect(&c->over, r[0] - h, r[1] - h, r[2] + h, r[1] + h, GV_BLACK);
    gv_solid_rect(&c->over, r[0] - h, r[3] - h, r[2] + h, r[3] + h, GV_BLACK);
    gv_solid_rect(&c->over, r[0] - h, r[1] - h, r[0] + h, r[3] + h, GV_BLACK);
    gv_solid_rect(&c->over, r[2] - h, r[1] - h, r[2] + h, r[3] + h, GV_BLACK);
}
