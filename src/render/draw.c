#include "draw.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "gl.h"

enum { PROG_SOLID, PROG_FIELD, PROG_TEXT, PROG_GRID, PROG_COUNT };

static const char *const shader_files[PROG_COUNT][2] = {
    { "solid.vert", "solid.frag" },
    { "field.vert", "field.frag" },
    { "text.vert", "text.frag" },
    { "grid.vert", "grid.frag" },
};
static const int strides[PROG_COUNT] = { GV_SOLID_STRIDE, GV_FIELD_STRIDE, GV_TEXT_STRIDE,
                                         GV_GRID_STRIDE };

struct gv_draw {
    GLuint prog[PROG_COUNT];
    GLint size_loc[PROG_COUNT];
    GLuint vao[PROG_COUNT], vbo[PROG_COUNT], ebo[PROG_COUNT];
    GLint missing_loc[PROG_COUNT];
    GLuint cmap[GV_CMAP_COUNT];
    GLuint values;   /* a gv_grid's values (R32F) */
    GLuint font[2];
    int w, h, ss;    /* ss: framebuffer pixels per output pixel (gv_fb_scale) */
};

static gel_status compile(GLenum type, const char *path, GLuint *out, gel_error *err)
{
    char *src = gv_read_text(path, err);
    if (!src)
        return err->code;
    GLuint sh = glCreateShader(type);
    const char *s = src;
    glShaderSource(sh, 1, &s, NULL);
    glCompileShader(sh);
    free(src);
    GLint ok;
    glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[200];
        glGetShaderInfoLog(sh, sizeof log, NULL, log);
        glDeleteShader(sh);
        return gel_fail(err, GEL_EINVAL, NAN, "shader %s does not compile: %s", path, log);
    }
    *out = sh;
    return GEL_OK;
}

static gel_status link_program(const gv_search *dirs, int k, GLuint *out, gel_error *err)
{
    GLuint sh[2] = { 0, 0 };
    char path[GV_PATH_MAX];
    for (int i = 0; i < 2; i++) {
        if (gv_find_file(dirs, shader_files[k][i], "shader", path, sizeof path, err) ||
            compile(i ? GL_FRAGMENT_SHADER : GL_VERTEX_SHADER, path, &sh[i], err)) {
            if (sh[0])
                glDeleteShader(sh[0]);
            return err->code;
        }
    }
    GLuint p = glCreateProgram();
    glAttachShader(p, sh[0]);
    glAttachShader(p, sh[1]);
    glLinkProgram(p);
    glDeleteShader(sh[0]);
    glDeleteShader(sh[1]);
    GLint ok;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[200];
        glGetProgramInfoLog(p, sizeof log, NULL, log);
        glDeleteProgram(p);
        return gel_fail(err, GEL_EINVAL, NAN, "shaders %s + %s do not link: %s",
                        shader_files[k][0], shader_files[k][1], log);
    }
    *out = p;
    return GEL_OK;
}

/* Vertex layouts: position first, then the per-kind attributes. */
static void setup_vertex_array(gv_draw *d, int k)
{
    static const int sizes[PROG_COUNT][3] = { { 2, 4, 0 }, { 2, 1, 0 }, { 2, 2, 4 }, { 2, 2, 0 } };
    glGenVertexArrays(1, &d->vao[k]);
    glGenBuffers(1, &d->vbo[k]);
    glGenBuffers(1, &d->ebo[k]);
    glBindVertexArray(d->vao[k]);
    glBindBuffer(GL_ARRAY_BUFFER, d->vbo[k]);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, d->ebo[k]);  /* part of the vertex array's state */
    GLsizei stride = (GLsizei)(strides[k] * sizeof(float));
    size_t offset = 0;
    for (GLuint a = 0; a < 3 && sizes[k][a]; a++) {
        glEnableVertexAttribArray(a);
        glVertexAttribPointer(a, sizes[k][a], GL_FLOAT, GL_FALSE, stride, (const void *)offset);
        offset += (size_t)sizes[k][a] * sizeof(float);
    }
}

static void upload_cmaps(gv_draw *d)
{
    unsigned char texels[GV_CMAP_SIZE * 3];
    glGenTextures(GV_CMAP_COUNT, d->cmap);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int i = 0; i < GV_CMAP_COUNT; i++) {
        gv_cmap_texels(gv_cmap_get((gv_cmap_id)i), texels);
        glBindTexture(GL_TEXTURE_1D, d->cmap[i]);
        glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB8, GV_CMAP_SIZE, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
        glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    }
}

gel_status gv_draw_create(const gv_search *shaders, gv_draw **out, gel_error *err)
{
    gv_draw *d = calloc(1, sizeof *d);
    *out = NULL;
    if (!d)
        return gel_fail(err, GEL_ENOMEM, NAN, "draw: out of memory");
    for (int k = 0; k < PROG_COUNT; k++) {
        if (link_program(shaders, k, &d->prog[k], err)) {
            gv_draw_free(&d);
            return err->code;
        }
        d->size_loc[k] = glGetUniformLocation(d->prog[k], "u_size");
        d->missing_loc[k] = glGetUniformLocation(d->prog[k], "u_missing");
        setup_vertex_array(d, k);
    }
    upload_cmaps(d);
    glGenTextures(1, &d->values);
    glBindTexture(GL_TEXTURE_2D, d->values);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    for (int k = PROG_FIELD; k <= PROG_GRID; k += PROG_GRID - PROG_FIELD) {
        glUseProgram(d->prog[k]);
        glUniform1i(glGetUniformLocation(d->prog[k], "u_cmap"), 0);
        glUniform1f(glGetUniformLocation(d->prog[k], "u_texels"), GV_CMAP_SIZE);
    }
    glUniform1i(glGetUniformLocation(d->prog[PROG_GRID], "u_values"), 1);
    glUseProgram(d->prog[PROG_TEXT]);
    glUniform1i(glGetUniformLocation(d->prog[PROG_TEXT], "u_atlas"), 0);
    *out = d;
    return gv_draw_check(d, err);
}

void gv_draw_free(gv_draw **pd)
{
    gv_draw *d = *pd;
    if (!d)
        return;
    for (int k = 0; k < PROG_COUNT; k++) {
        if (d->prog[k])
            glDeleteProgram(d->prog[k]);
        if (d->vao[k]) {
            glDeleteVertexArrays(1, &d->vao[k]);
            glDeleteBuffers(1, &d->vbo[k]);
            glDeleteBuffers(1, &d->ebo[k]);
        }
    }
    if (d->values)
        glDeleteTextures(1, &d->values);
    if (d->cmap[0])
        glDeleteTextures(GV_CMAP_COUNT, d->cmap);
    for (int i = 0; i < 2; i++)
        if (d->font[i])
            glDeleteTextures(1, &d->font[i]);
    free(d);
    *pd = NULL;
}

gel_status gv_draw_font(gv_draw *d, int slot, const gv_font *f, gel_error *err)
{
    int w, h;
    const unsigned char *atlas = gv_font_atlas(f, &w, &h);
    GLint max = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
    if (w > max || h > max)
        return gel_fail(err, GEL_EINVAL, NAN, "a font atlas of %dx%d texels is beyond this "
                        "OpenGL's GL_MAX_TEXTURE_SIZE of %d", w, h, (int)max);
    if (!d->font[slot])
        glGenTextures(1, &d->font[slot]);
    glBindTexture(GL_TEXTURE_2D, d->font[slot]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, w, h, 0, GL_RED, GL_UNSIGNED_BYTE, atlas);
    /* horizontal glyphs land on whole framebuffer pixels (one texel each), where linear is
     * exact; rotated ones may not, and linear keeps them smooth */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return gv_draw_check(d, err);
}

void gv_draw_begin(gv_draw *d, int w, int h, int ss)
{
    d->w = w;
    d->h = h;
    d->ss = ss;
    glViewport(0, 0, w * ss, h * ss);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    for (int k = 0; k < PROG_COUNT; k++) {
        glUseProgram(d->prog[k]);
        glUniform2f(d->size_loc[k], (float)w, (float)h);
    }
}

void gv_draw_clip(gv_draw *d, const float *r)
{
    if (!r) {
        glDisable(GL_SCISSOR_TEST);
        return;
    }
    /* GL's scissor box counts framebuffer pixels from the bottom */
    int x0 = (int)lroundf(r[0] * d->ss), x1 = (int)lroundf(r[2] * d->ss);
    int y0 = (int)lroundf((d->h - r[3]) * d->ss), y1 = (int)lroundf((d->h - r[1]) * d->ss);
    glEnable(GL_SCISSOR_TEST);  /* an inverted box clips everything (GL refuses it) */
    glScissor(x0, y0, x1 > x0 ? x1 - x0 : 0, y1 > y0 ? y1 - y0 : 0);
}

static void draw_batch(gv_draw *d, int k, const gv_batch *b)
{
    if (b->ni == 0)
        return;
    glUseProgram(d->prog[k]);
    glBindVertexArray(d->vao[k]);
    glBindBuffer(GL_ARRAY_BUFFER, d->vbo[k]);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(b->n * sizeof(float)), b->v, GL_STREAM_DRAW);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(b->ni * sizeof(unsigned)), b->idx,
                 GL_STREAM_DRAW);
    glDrawElements(GL_TRIANGLES, (GLsizei)b->ni, GL_UNSIGNED_INT, NULL);
}

/* The colour map as texture unit 0 and its missing-data colour; opaque drawing, and one
 * sample per pixel: the fields are the large fills (most of llvmpipe's time would go into
 * their samples) and their edges are the plot's and the colour bars' frames and the gel
 * surface, each drawn over them as an anti-aliased line. end_fill() restores the state. */
static void use_cmap(gv_draw *d, int k, gv_cmap_id map)
{
    const unsigned char *m = gv_cmap_get(map)->missing;
    glUseProgram(d->prog[k]);
    glUniform3f(d->missing_loc[k], m[0] / 255.0f, m[1] / 255.0f, m[2] / 255.0f);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_1D, d->cmap[map]);
    glDisable(GL_BLEND);
    glDisable(GL_MULTISAMPLE);
}

static void end_fill(void)
{
    glEnable(GL_BLEND);
    glEnable(GL_MULTISAMPLE);
}

void gv_draw_solid(gv_draw *d, const gv_batch *b)
{
    draw_batch(d, PROG_SOLID, b);
}

void gv_draw_field(gv_draw *d, const gv_batch *b, gv_cmap_id map)
{
    if (b->ni == 0)
        return;
    use_cmap(d, PROG_FIELD, map);
    draw_batch(d, PROG_FIELD, b);
    end_fill();
}

void gv_draw_grid(gv_draw *d, const gv_grid *g, gv_cmap_id map)
{
    if (g->quads.ni == 0 || g->w < 1 || g->h < 1)
        return;
    use_cmap(d, PROG_GRID, map);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, d->values);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, g->w, g->h, 0, GL_RED, GL_FLOAT, g->s);
    glActiveTexture(GL_TEXTURE0);
    draw_batch(d, PROG_GRID, &g->quads);
    end_fill();
}

void gv_draw_text(gv_draw *d, const gv_batch *b, int slot)
{
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, d->font[slot]);
    draw_batch(d, PROG_TEXT, b);
}

gel_status gv_draw_check(gv_draw *d, gel_error *err)
{
    (void)d;
    GLenum e = glGetError(), first = e;
    while (e != GL_NO_ERROR)
        e = glGetError();
    if (first != GL_NO_ERROR)
        return gel_fail(err, GEL_EINVAL, NAN, "OpenGL error 0x%04x", (unsigned)first);
    return GEL_OK;
}
