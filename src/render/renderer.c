#include "renderer.h"

#include <math.h>
#include <stdlib.h>

#include "draw.h"
#include "fb.h"

struct gv_renderer {
    gv_setup setup;
    gv_fb *fb;
    gv_draw *draw;
    gv_font *font[GV_FONTS];
    gv_canvas canvas;
};

/* The layout unit (small font size) grows with the frame height: 14 px at 512 px, never
 * below 7 px so that small frames stay legible; but never more than the frame holds (the
 * 1D view's decorations take about 20 units across, the film's about 6 down), so that a
 * small or narrow frame keeps its plots, with smaller text, down to 1 px. */
static float unit_for(int w, int h)
{
    float u = roundf(0.0275f * (float)h);
    float fit = floorf(fminf((float)w / 40, (float)h / 16));
    u = u < 7 ? 7 : u;
    u = u < fit ? u : fit;
    return u < 1 ? 1 : u;
}

static gel_status open_fonts(gv_renderer *r, const gv_search *fonts, gel_error *err)
{
    char path[GV_PATH_MAX];
    gv_search def;
    if (!fonts) {
        gv_search_fonts(&def);
        fonts = &def;
    }
    if (gv_find_file(fonts, NULL, "font", path, sizeof path, err))
        return err->code;
    int ss = gv_fb_scale(r->fb);  /* glyphs are rasterized in framebuffer pixels */
    float u = r->canvas.unit;
    const int px[GV_FONTS] = { (int)lroundf(u * (float)ss), (int)lroundf(1.3f * u * (float)ss) };
    for (int i = 0; i < GV_FONTS; i++) {
        if (gv_font_open(path, px[i], &r->font[i], err) ||
            gv_draw_font(r->draw, i, r->font[i], err))
            return err->code;
        r->canvas.font[i] = r->font[i];
    }
    r->canvas.fscale = 1.0f / (float)ss;
    return GEL_OK;
}

gel_status gv_renderer_create(const gv_setup *s, gv_renderer **out, gel_error *err)
{
    *out = NULL;
    gv_renderer *r = calloc(1, sizeof *r);
    if (!r)
        return gel_fail(err, GEL_ENOMEM, NAN, "renderer: out of memory");
    r->setup = *s;
    gv_canvas_init(&r->canvas);
    r->canvas.unit = unit_for(s->width, s->height);
    gv_search def;
    if (!s->shaders)
        gv_search_shaders(&def);
    if (gv_fb_create(s->width, s->height, s->supersample, s->backend, &r->fb, err) ||
        gv_draw_create(s->shaders ? s->shaders : &def, &r->draw, err) ||
        open_fonts(r, s->fonts, err)) {
        gv_renderer_free(&r);
        return err->code;
    }
    *out = r;
    return GEL_OK;
}

void gv_renderer_free(gv_renderer **pr)
{
    gv_renderer *r = *pr;
    if (!r)
        return;
    if (r->fb)
        gv_fb_make_current(r->fb, NULL);
    gv_draw_free(&r->draw);
    for (int i = 0; i < GV_FONTS; i++)
        gv_font_free(&r->font[i]);
    gv_canvas_free(&r->canvas);
    gv_fb_destroy(&r->fb);
    free(r);
    *pr = NULL;
}

/* Draws the canvas's layers in order and reads the frame back. */
static gel_status draw_canvas(gv_renderer *r, unsigned char *rgb, gel_error *err)
{
    gv_canvas *c = &r->canvas;
    gv_draw *d = r->draw;
    if (gv_fb_make_current(r->fb, err))
        return err->code;
    gv_draw_begin(d, r->setup.width, r->setup.height, gv_fb_scale(r->fb));
    gv_draw_clip(d, c->clip);
    for (int i = 0; i < 2; i++) {
        gv_draw_field(d, &c->field[i], c->map[i]);
        gv_draw_grid(d, &c->grid[i], c->map[i]);
    }
    gv_draw_solid(d, &c->lines);
    gv_draw_clip(d, NULL);
    gv_draw_field(d, &c->bars[0], c->map[0]);
    gv_draw_field(d, &c->bars[1], c->map[1]);
    gv_draw_solid(d, &c->over);
    for (int i = 0; i < GV_FONTS; i++)
        gv_draw_text(d, &c->text[i], i);
    if (gv_draw_check(d, err))
        return err->code;
    gv_fb_read(r->fb, rgb);
    return GEL_OK;
}

gel_status gv_render_film(gv_renderer *r, const gel_fields *f, const gv_film_style *st,
                          unsigned char *rgb, gel_error *err)
{
    if (gv_film_build(&r->canvas, r->setup.width, r->setup.height, f, st, err))
        return err->code;
    return draw_canvas(r, rgb, err);
}

gel_status gv_render_column(gv_renderer *r, const gv_column *col, unsigned char *rgb,
                            gel_error *err)
{
    if (gv_column_build(&r->canvas, r->setup.width, r->setup.height, col, err))
        return err->code;
    return draw_canvas(r, rgb, err);
}

const char *gv_renderer_antialiasing(const gv_renderer *r)
{
    return gv_fb_scale(r->fb) == 1 && r->setup.supersample > 1 ? "multisampled" : "supersampled";
}

const char *gv_renderer_backend(const gv_renderer *r)
{
    return gv_fb_backend_name(r->fb);
}

void gv_renderer_film_layout(const gv_renderer *r, const gv_film_style *st, gv_film_layout *l)
{
    gv_film_layout_get(&r->canvas, r->setup.width, r->setup.height, st, l);
}

void gv_renderer_column_layout(const gv_renderer *r, const gv_scale *b_scale,
                               gv_column_layout *l)
{
    gv_column_layout_get(&r->canvas, r->setup.width, r->setup.height, b_scale, l);
}
