#include "font.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The characters the frames need: printable ASCII, Greek letters of the model, and the
 * superscripts, subscripts and signs of the tick labels. */
static const unsigned extra_chars[] = {
    0x03C4 /* tau */, 0x03B2 /* beta */, 0x03C6 /* phi */, 0x03B1 /* alpha */,
    0x039B /* Lambda */, 0x03B3 /* gamma */, 0x03B6 /* zeta */, 0x00B5 /* micro */,
    0x00B7, 0x00D7, 0x2212 /* minus */, 0x2070, 0x00B9, 0x00B2, 0x00B3, 0x2074, 0x2075,
    0x2076, 0x2077, 0x2078, 0x2079, 0x207B /* superscript minus */, 0x2080 /* sub 0 */,
    0x2081, 0x2082, 0x2090, 0x2022 /* bullet */, 0x2013 /* en dash */,
};
enum { N_ASCII = 95, N_GLYPHS = N_ASCII + sizeof extra_chars / sizeof extra_chars[0] };

typedef struct {
    unsigned code;
    int x, y, w, h;        /* in the atlas */
    int left, top;         /* bearing from the pen position (top: up from the baseline) */
    float advance;
} glyph;

struct gv_font {
    glyph g[N_GLYPHS];
    unsigned char *atlas;
    int aw, ah;
    float ascent;
};

static unsigned code_at(int i)
{
    return i < N_ASCII ? (unsigned)(32 + i) : extra_chars[i - N_ASCII];
}

/* Copies one rendered glyph into the atlas at the shelf position (*x, *y). */
static int place(gv_font *f, FT_GlyphSlot s, glyph *g, int *x, int *y, int *shelf)
{
    int w = (int)s->bitmap.width, h = (int)s->bitmap.rows;
    if (*x + w + 1 > f->aw) {
        *x = 1;
        *y += *shelf + 1;
        *shelf = 0;
    }
    if (*y + h + 1 > f->ah)
        return -1;
    for (int r = 0; r < h; r++)
        memcpy(f->atlas + (size_t)(*y + r) * f->aw + *x, s->bitmap.buffer + r * s->bitmap.pitch,
               (size_t)w);
    *g = (glyph){ g->code, *x, *y, w, h, s->bitmap_left, s->bitmap_top,
                  (float)s->advance.x / 64.0f };
    *x += w + 1;
    if (h > *shelf)
        *shelf = h;
    return 0;
}

static gel_status rasterize(gv_font *f, FT_Face face, int px, gel_error *err)
{
    /* shelves of glyphs no wider than px + 2 and no taller than 1.5 px (generous; below
     * 8 px hinting rounds glyphs up by a pixel or two, so the shelves are sized for 8 px),
     * about as many shelves as glyphs per shelf at large sizes, so that neither side of
     * the atlas outgrows the GL's largest texture before the other */
    int cell = px > 8 ? px : 8, square = (int)ceil(sqrt((double)N_GLYPHS)) * (cell + 2);
    f->aw = square > 1024 ? square : 1024;
    int per_row = f->aw / (cell + 2), rows = N_GLYPHS / per_row + 2;
    f->ah = rows * (3 * cell / 2 + 2);
    f->atlas = calloc((size_t)f->aw * (size_t)f->ah, 1);
    if (!f->atlas)
        return gel_fail(err, GEL_ENOMEM, NAN, "font atlas: out of memory");
    int x = 1, y = 1, shelf = 0;
    for (int i = 0; i < N_GLYPHS; i++) {
        f->g[i].code = code_at(i);
        FT_UInt index = FT_Get_Char_Index(face, f->g[i].code);
        int bad = FT_Load_Glyph(face, index, FT_LOAD_RENDER);
        const FT_Bitmap *bm = &face->glyph->bitmap;
        if (bad || (bm->rows > 0 && bm->pixel_mode != FT_PIXEL_MODE_GRAY) ||
            place(f, face->glyph, &f->g[i], &x, &y, &shelf))
            return gel_fail(err, GEL_EINVAL, NAN, "font: cannot rasterize U+%04X at %d px",
                            f->g[i].code, px);
    }
    f->ascent = (float)face->size->metrics.ascender / 64.0f * 0.72f;
    return GEL_OK;
}

gel_status gv_font_open(const char *path, int px, gv_font **out, gel_error *err)
{
    *out = NULL;
    FT_Library lib;
    FT_Face face;
    if (FT_Init_FreeType(&lib))
        return gel_fail(err, GEL_EINVAL, NAN, "FreeType could not start");
    gel_status st = GEL_OK;
    if (FT_New_Face(lib, path, 0, &face))
        st = gel_fail(err, GEL_EINVAL, NAN, "font %s: not a font FreeType can read", path);
    else if (FT_Set_Pixel_Sizes(face, 0, (FT_UInt)px))
        st = gel_fail(err, GEL_EINVAL, NAN, "font %s: cannot scale to %d px", path, px);
    gv_font *f = st == GEL_OK ? calloc(1, sizeof *f) : NULL;
    if (st == GEL_OK && !f)
        st = gel_fail(err, GEL_ENOMEM, NAN, "font: out of memory");
    if (f && (st = rasterize(f, face, px, err)) != GEL_OK)
        gv_font_free(&f);
    FT_Done_FreeType(lib);  /* also frees the face; the atlas is all we keep */
    *out = f;
    return st;
}

void gv_font_free(gv_font **pf)
{
    if (!*pf)
        return;
    free((*pf)->atlas);
    free(*pf);
    *pf = NULL;
}

const unsigned char *gv_font_atlas(const gv_font *f, int *w, int *h)
{
    *w = f->aw;
    *h = f->ah;
    return f->atlas;
}

/* Decodes one UTF-8 character; invalid bytes come out as '?'. */
static unsigned next_char(const char **s)
{
    const unsigned char *p = (const unsigned char *)*s;
    unsigned c = p[0];
    int n = c < 0x80 ? 0 : (c & 0xE0) == 0xC0 ? 1 : (c & 0xF0) == 0xE0 ? 2 : (c & 0xF8) == 0xF0 ? 3 : -1;
    if (n < 0) {
        (*s)++;
        return '?';
    }
    c = n == 0 ? c : c & (0x3F >> n);
    for (int i = 1; i <= n; i++) {
        if ((p[i] & 0xC0) != 0x80) {
            *s += i;
            return '?';
        }
        c = (c << 6) | (p[i] & 0x3F);
    }
    *s += n + 1;
    return c;
}

static const glyph *find_glyph(const gv_font *f, unsigned code)
{
    if (code >= 32 && code < 32 + N_ASCII)
        return &f->g[code - 32];
    for (int i = N_ASCII; i < N_GLYPHS; i++)
        if (f->g[i].code == code)
            return &f->g[i];
    return &f->g['?' - 32];
}

float gv_text_width(const gv_font *f, const char *s, float scale)
{
    float w = 0;
    while (*s)
        w += find_glyph(f, next_char(&s))->advance;
    return w * scale;
}

float gv_font_ascent(const gv_font *f, float scale) { return f->ascent * scale; }

/* One glyph quad; (ox, oy) is the anchor, (px, py) the pen in the unrotated text frame. */
static void glyph_quad(gv_batch *b, const gv_font *f, const glyph *g, float ox, float oy,
                       float px, float py, float scale, int vertical, gv_rgba c)
{
    float x0 = px + g->left * scale, y0 = py - g->top * scale;
    float x1 = x0 + g->w * scale, y1 = y0 + g->h * scale;
    float u0 = (float)g->x / f->aw, v0 = (float)g->y / f->ah;
    float u1 = (float)(g->x + g->w) / f->aw, v1 = (float)(g->y + g->h) / f->ah;
    const float cx[4] = { x0, x1, x1, x0 }, cy[4] = { y0, y0, y1, y1 };
    const float cu[4] = { u0, u1, u1, u0 }, cv[4] = { v0, v0, v1, v1 };
    unsigned k[4];
    for (int i = 0; i < 4; i++) {
        /* rotation by +90 degrees on screen (y down): (dx, dy) -> (dy, -dx) */
        float X = vertical ? ox + cy[i] : ox + cx[i];
        float Y = vertical ? oy - cx[i] : oy + cy[i];
        const float v[GV_TEXT_STRIDE] = { X, Y, cu[i], cv[i], c.r, c.g, c.b, c.a };
        k[i] = gv_batch_vertex(b, v);
    }
    gv_batch_quad(b, k[0], k[1], k[2], k[3]);
}

void gv_text(gv_batch *b, const gv_font *f, const char *s, float x, float y, float scale,
             gv_halign ha, gv_valign va, int vertical, gv_rgba c)
{
    float w = gv_text_width(f, s, scale), asc = gv_font_ascent(f, scale);
    float px = ha == GV_CENTER ? -0.5f * w : ha == GV_RIGHT ? -w : 0;
    float py = va == GV_MIDDLE ? 0.5f * asc : va == GV_TOP ? asc : va == GV_BOTTOM ? -0.3f * asc : 0;
    /* start on a whole framebuffer pixel so that glyphs stay crisp */
    px = roundf((x + px) / scale) * scale - x;
    py = roundf((y + py) / scale) * scale - y;
    while (*s) {
        const glyph *g = find_glyph(f, next_char(&s));
        glyph_quad(b, f, g, x, y, px, py, scale, vertical, c);
        px += g->advance * scale;
    }
}
