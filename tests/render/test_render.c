/* The renderer, headless, on small frames (320x128): frames render at the right size; the
 * gel is blue at t = 0 and pale once the copper is released (synthetic 2D fields, and the
 * real 1D solver's column view, and the real 2D film); red streamlines show above the gel
 * where the fluid flows;
 * the same state renders to the same bytes, multisampled, supersampled or neither; the
 * OSMesa and EGL backends draw the same frames (within BACKEND_TOL); a missing shader or
 * font fails with a message naming the paths tried. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "png_out.h"
#include "renderer.h"
#include "sim.h"
#include "synth.h"

enum { W = 320, H = 128 };
static int failures;

static void check(int ok, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void check(int ok, const char *fmt, ...)
{
    if (ok)
        return;
    va_list ap;
    va_start(ap, fmt);
    fputs("FAIL: ", stdout);
    vprintf(fmt, ap);
    putchar('\n');
    va_end(ap);
    failures++;
}

/* Mean colour over the pixel rectangle [x0, x1) x [y0, y1). */
static void mean_rgb(const unsigned char *rgb, float x0, float y0, float x1, float y1, double m[3])
{
    long n = 0;
    m[0] = m[1] = m[2] = 0;
    for (int y = (int)ceilf(y0); y < (int)y1; y++)
        for (int x = (int)ceilf(x0); x < (int)x1; x++, n++)
            for (int c = 0; c < 3; c++)
                m[c] += rgb[3 * ((size_t)y * W + (size_t)x) + c];
    for (int c = 0; c < 3 && n; c++)
        m[c] /= (double)n;
}

static int blue_dominant(const double m[3]) { return m[2] > m[0] + 60 && m[2] > m[1] + 20; }
static int pale(const double m[3]) { return (m[0] + m[1] + m[2]) / 3 > 200 && m[2] - m[0] < 40; }

static long red_pixels(const unsigned char *rgb, float x0, float y0, float x1, float y1)
{
    long n = 0;
    for (int y = (int)ceilf(y0); y < (int)y1; y++)
        for (int x = (int)ceilf(x0); x < (int)x1; x++) {
            const unsigned char *p = rgb + 3 * ((size_t)y * W + (size_t)x);
            n += p[0] > 170 && p[1] < 90 && p[2] < 90;
        }
    return n;
}

static gv_renderer *renderer_on(int backend, int ss, const gv_search *shaders,
                                const gv_search *fonts, gel_error *err)
{
    gv_setup s = { .width = W, .height = H, .supersample = ss, .backend = backend,
                   .shaders = shaders, .fonts = fonts };
    gv_renderer *r = NULL;
    gv_renderer_create(&s, &r, err);
    return r;
}

static gv_renderer *renderer_ss(int ss, const gv_search *shaders, const gv_search *fonts,
                                gel_error *err)
{
    return renderer_on(GEL_RBACKEND_AUTO, ss, shaders, fonts, err);
}

static gv_renderer *renderer(const gv_search *shaders, const gv_search *fonts, gel_error *err)
{
    return renderer_ss(2, shaders, fonts, err);
}

static void film_at(gv_renderer *r, const gel_config *cfg, double t, unsigned char *rgb)
{
    gel_fields f;
    gel_error err;
    gv_film_style st;
    gv_film_style_from_config(cfg, &st);
    check(synth_fields(cfg, 128, t, &f, &err) == GEL_OK, "synth: %s", err.msg);
    check(gv_render_film(r, &f, &st, rgb, &err) == GEL_OK, "film t = %g: %s", t, err.msg);
    gel_fields_free(&f);
}

static void test_film(gv_renderer *r, const gel_config *cfg)
{
    unsigned char *a = malloc(W * H * 3), *b = malloc(W * H * 3);
    gv_film_style st;
    gv_film_layout l;
    gv_film_style_from_config(cfg, &st);
    gv_renderer_film_layout(r, &st, &l);
    double m[3];
    /* the lower part of the gel, under the surface wherever the bump is */
    float gy0 = l.ymid + 0.3f * (l.plot[3] - l.ymid), gy1 = l.plot[3] - 1;
    film_at(r, cfg, 0, a);
    mean_rgb(a, l.plot[0] + 1, gy0, l.plot[2] - 1, gy1, m);
    check(blue_dominant(m), "t = 0: gel not blue: mean %.0f %.0f %.0f", m[0], m[1], m[2]);
    film_at(r, cfg, 3, a);
    mean_rgb(a, l.plot[0] + 1, gy0, l.plot[2] - 1, gy1, m);
    check(pale(m), "t = 3: gel not pale: mean %.0f %.0f %.0f", m[0], m[1], m[2]);

    film_at(r, cfg, 0.3, a);
    long red = red_pixels(a, l.plot[0] + 1, l.plot[1] + 1, l.plot[2] - 1, l.ymid - 1);
    check(red > 20, "t = 0.3: %ld red streamline pixels above the gel, want > 20", red);
    long red_gel = red_pixels(a, l.plot[0] + 1, gy0, l.plot[2] - 1, gy1);
    check(red_gel == 0, "t = 0.3: %ld red pixels in the still gel", red_gel);

    film_at(r, cfg, 0.3, b);
    check(memcmp(a, b, W * H * 3) == 0, "the same state rendered twice differs");
    free(a);
    free(b);
}

/* Both backends are llvmpipe here (the tests run with LIBGL_ALWAYS_SOFTWARE=1, so that EGL
 * does not pick a GPU): they may differ only by rounding, in a few edge pixels. */
enum { BACKEND_LEVELS = 2 };           /* per channel, of 255 */
static const double BACKEND_TOL = 0.005;  /* the fraction of pixels allowed beyond that */

#if defined(GV_HAVE_OSMESA) && defined(GV_HAVE_EGL)
/* The film at t = 0.3 (the gel, the flow, streamlines, text) from each backend, with ss
 * samples per axis (2: multisampled; 3: supersampled). */
static void test_backends(const gel_config *cfg, int ss)
{
    const int backend[2] = { GEL_RBACKEND_OSMESA, GEL_RBACKEND_EGL };
    unsigned char *rgb[2] = { malloc(W * H * 3), malloc(W * H * 3) };
    gel_error err;
    for (int i = 0; i < 2; i++) {
        gv_renderer *r = renderer_on(backend[i], ss, NULL, NULL, &err);
        check(r != NULL, "renderer on backend %d: %s", backend[i], r ? "" : err.msg);
        if (!r)
            goto out;
        check(strcmp(gv_renderer_backend(r), i ? "egl" : "osmesa") == 0, "backend %d is %s",
              backend[i], gv_renderer_backend(r));
        film_at(r, cfg, 0.3, rgb[i]);
        gv_renderer_free(&r);
    }
    long beyond = 0;
    for (long p = 0; p < W * H; p++) {
        int d = 0;
        for (int c = 0; c < 3; c++)
            d |= abs(rgb[0][3 * p + c] - rgb[1][3 * p + c]) > BACKEND_LEVELS;
        beyond += d;
    }
    check(beyond <= BACKEND_TOL * W * H, "ss %d: %ld of %d pixels differ between OSMesa and "
          "EGL by more than %d levels", ss, beyond, W * H, BACKEND_LEVELS);
out:
    free(rgb[0]);
    free(rgb[1]);
}
#endif

/* The 1D column view of the real solver at t = 0 and t = 3. */
static void test_column(gv_renderer *r, const gel_config *cfg)
{
    gel_sim *s;
    gel_error err;
    gel_config c = *cfg;
    check(gel_sim_create(&c, &s, &err) == GEL_OK, "1D solver: %s", err.msg);
    unsigned char *rgb = malloc(W * H * 3);
    const gv_scale bs = { 0, c.model.phi_star / 2, 0 };
    gv_column_layout l;
    gv_renderer_column_layout(r, &bs, &l);
    /* the lower 70 % of the column panel: gel at every time */
    float y0 = l.col[3] - 0.7f * (l.col[3] - l.col[1]);
    double m[3], ht[2] = { 0, 0 }, hh[2] = { 0.9057, 0.9057 };
    for (int k = 0; k < 2; k++) {
        if (k == 1)
            check(gel_sim_advance(s, 3.0, &err) == GEL_OK, "advance: %s", err.msg);
        gel_fields f;
        check(gel_sim_fields(s, &f, &err) == GEL_OK && f.nx == 1, "1D fields: %s", err.msg);
        gel_outputs out;
        gel_sim_outputs(s, &out);
        check(f.uz[0] == 0 && fabs(1 + f.uz[f.z.n_gel] - out.h) < 1e-12 && f.t == out.t &&
              f.chem->n == GEL_SP_DEFAULT_COUNT, "1D snapshot: u_z(0) = %g, 1 + u_z(1) = %.15g, "
              "h = %.15g", f.uz[0], 1 + f.uz[f.z.n_gel], out.h);
        ht[1] = gel_sim_time(s);
        gv_column col = { .z = &f.z, .u = f.uz + 1, .b = f.sp[GEL_SP_B],
                          .beta = f.sp[GEL_SP_BETA], .c = f.sp[GEL_SP_C], .a = f.sp[GEL_SP_A],
                          .t = gel_sim_time(s), .t_end = 12, .ht = ht, .hh = hh, .nh = k + 1,
                          .phi_star = c.model.phi_star, .b_scale = bs };
        check(gv_render_column(r, &col, rgb, &err) == GEL_OK, "column: %s", err.msg);
        mean_rgb(rgb, l.col[0] + 1, y0, l.col[2] - 1, l.col[3] - 1, m);
        if (k == 0)
            check(blue_dominant(m), "1D t = 0: column not blue: %.0f %.0f %.0f", m[0], m[1], m[2]);
        else
            check(pale(m), "1D t = 3: column not pale: %.0f %.0f %.0f", m[0], m[1], m[2]);
        gel_fields_free(&f);
    }
    free(rgb);
    gel_sim_free(&s);
}

/* Frames of the real 2D solver (the strong-acid scene at a coarse nx): a blue gel at t = 0,
 * red streamlines above it at t = 0.3, a pale gel at t = 3. */
static void test_real_film(gv_renderer *r)
{
    gel_config c;
    gel_config_defaults(&c);
    c.dimension = 2;
    c.grid.nx = 32;
    c.front.Gamma = 8000;
    c.front.z0 = 1.04158;
    c.front.dip_depth = 0.03158;
    gel_sim *s;
    gel_error err;
    check(gel_sim_create(&c, &s, &err) == GEL_OK, "2D solver: %s", err.msg);
    unsigned char *rgb = malloc(W * H * 3);
    gv_film_style st;
    gv_film_layout l;
    gv_film_style_from_config(&c, &st);
    gv_renderer_film_layout(r, &st, &l);
    float gy0 = l.ymid + 0.3f * (l.plot[3] - l.ymid), gy1 = l.plot[3] - 1;
    const double times[3] = { 0, 0.3, 3 };
    for (int k = 0; k < 3; k++) {
        gel_fields f;
        double m[3];
        check(gel_sim_advance(s, times[k], &err) == GEL_OK, "2D advance: %s", err.msg);
        check(gel_sim_fields(s, &f, &err) == GEL_OK, "2D fields: %s", err.msg);
        check(gv_render_film(r, &f, &st, rgb, &err) == GEL_OK, "2D film: %s", err.msg);
        gel_fields_free(&f);
        mean_rgb(rgb, l.plot[0] + 1, gy0, l.plot[2] - 1, gy1, m);
        if (k == 0)
            check(blue_dominant(m), "2D t = 0: gel not blue: %.0f %.0f %.0f", m[0], m[1], m[2]);
        if (k == 1) {
            long red = red_pixels(rgb, l.plot[0] + 1, l.plot[1] + 1, l.plot[2] - 1, l.ymid - 1);
            check(red > 20, "2D t = 0.3: %ld red streamline pixels above the gel, want > 20", red);
        }
        if (k == 2)
            check(pale(m), "2D t = 3: gel not pale: %.0f %.0f %.0f", m[0], m[1], m[2]);
    }
    free(rgb);
    gel_sim_free(&s);
}

/* A frame written as PNG reads back at its size, with its metadata key. */
static void test_png(gv_renderer *r, const gel_config *cfg)
{
    unsigned char *rgb = malloc(W * H * 3), *back;
    char path[] = "/tmp/gelview_test_png_XXXXXX";
    int fd = mkstemp(path), w = 0, h = 0;
    gel_error err;
    close(fd);
    film_at(r, cfg, 0.3, rgb);
    const gv_png_text meta[] = { { "t", "0.3" } };
    check(gv_png_write(path, rgb, W, H, meta, 1, &err) == GEL_OK, "png: %s", err.msg);
    check(gv_png_read(path, &back, &w, &h, &err) == GEL_OK, "png read: %s", err.msg);
    check(w == W && h == H, "png is %dx%d, want %dx%d", w, h, W, H);
    check(back && memcmp(back, rgb, W * H * 3) == 0, "png pixels differ from the frame");
    remove(path);
    free(back);
    free(rgb);
}

static void test_missing(void)
{
    gel_error err;
    char dir[] = "/tmp/gelview_test_shaders_XXXXXX";
    check(mkdtemp(dir) != NULL, "mkdtemp");
    gv_search sh = { .dir = { dir }, .n = 1 };
    gv_renderer *r = renderer(&sh, NULL, &err);
    check(!r, "renderer created without shaders");
    check(strstr(err.msg, "solid.vert") && strstr(err.msg, dir), "missing shader: '%s'", err.msg);
    gv_renderer_free(&r);
    rmdir(dir);

    gv_search fonts = { .dir = { "/nonexistent/gelview/font.ttf" }, .n = 1 };
    r = renderer(NULL, &fonts, &err);
    check(!r, "renderer created without a font");
    check(strstr(err.msg, "font") && strstr(err.msg, "/nonexistent/gelview/font.ttf"),
          "missing font: '%s'", err.msg);
    gv_renderer_free(&r);
}

int main(void)
{
    gel_config cfg;
    gel_error err;
    gel_config_defaults(&cfg);
    cfg.grid.gel_cells = 24;
    cfg.grid.sup_cells = 60;
    gv_renderer *r = renderer(NULL, NULL, &err);
    check(r != NULL, "renderer: %s", err.msg);
    if (r) {
        test_film(r, &cfg);
        test_column(r, &cfg);
        test_real_film(r);
        test_png(r, &cfg);
    }
    gv_renderer_free(&r);
    /* 2x2 samples are multisampled (llvmpipe has 4); 3x3 fall back to supersampling with the
     * box filter, 1 is no anti-aliasing: the same frames either way */
    const int other[2] = { 1, 3 };
    for (int i = 0; i < 2; i++) {
        r = renderer_ss(other[i], NULL, NULL, &err);
        check(r != NULL, "renderer with %d samples per axis: %s", other[i], err.msg);
        if (r)
            test_film(r, &cfg);
        gv_renderer_free(&r);
    }
    test_missing();
#if defined(GV_HAVE_OSMESA) && defined(GV_HAVE_EGL)
    test_backends(&cfg, 2);
    test_backends(&cfg, 3);
    r = renderer(NULL, NULL, &err);
    check(r && strcmp(gv_renderer_backend(r), "osmesa") == 0, "auto is not OSMesa");
    gv_renderer_free(&r);
#else
    printf("one backend built: OSMesa and EGL not compared\n");
#endif
    if (failures)
        printf("%d check(s) failed\n", failures);
    return failures != 0;
}
