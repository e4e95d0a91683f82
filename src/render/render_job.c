#include "render_job.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "png_out.h"
#include "renderer.h"
#include "sink.h"

enum { MOVIE_FPS = 20 };  /* Movie S1: 241 frames, 12 s */

struct render_job {
    gv_renderer *r;
    gv_sink *sink;
    gv_film_style film;
    double t_end, phi_star;     /* for the column view */
    double frame_every;
    long next_frame;            /* index of the next frame to render */
    double frame_at;            /* the stop asked for the next frame (INFINITY: none yet) */
    int started;                /* the first snapshot was handed in */
    double *ht, *hh;            /* the 1D view's h(t) history */
    int nh, caph;
};

/* h(t) so far, for the column view (kept for either scene: a few doubles per stop). */
static int push_h(render_job *j, const gel_outputs *out)
{
    if (j->nh == j->caph) {
        int cap = j->caph ? 2 * j->caph : 1024;
        double *t = realloc(j->ht, sizeof(double) * (size_t)cap);
        if (t)
            j->ht = t;
        double *h = realloc(j->hh, sizeof(double) * (size_t)cap);
        if (h)
            j->hh = h;
        if (!t || !h)
            return -1;
        j->caph = cap;
    }
    j->ht[j->nh] = out->t;
    j->hh[j->nh++] = out->h;
    return 0;
}

static void job_config(render_job *j, const gel_config *cfg)
{
    j->t_end = cfg->run.t_end;
    j->phi_star = cfg->model.phi_star;
    j->frame_every = cfg->render.frame_every;
    j->frame_at = INFINITY;
    gv_film_style_from_config(cfg, &j->film);
}

gel_status render_job_open(const render_job_opts *o, const gel_config *cfg, double t0,
                           render_job **out, gel_error *err)
{
    const gel_render_opts *ro = &cfg->render;
    *out = NULL;
    render_job *j = calloc(1, sizeof *j);
    if (!j)
        return gel_fail(err, GEL_ENOMEM, NAN, "render: out of memory");
    job_config(j, cfg);
    j->next_frame = (long)ceil(t0 / ro->frame_every - 1e-9);
    gv_setup setup = { .width = ro->width, .height = ro->height,
                       .supersample = ro->supersample, .backend = ro->backend };
    gv_sink_opts so = { .dir = o->frames_dir, .movie = o->movie, .width = ro->width,
                        .height = ro->height, .fps = o->fps > 0 ? o->fps : MOVIE_FPS,
                        .keep_partial = o->keep_partial, .preset = o->preset,
                        .version = o->version, .settings = o->settings,
                        .provenance = o->provenance, .first_index = j->next_frame };
    if (gv_renderer_create(&setup, &j->r, err) || gv_sink_open(&so, &j->sink, err)) {
        gel_error ignored;
        gel_status st = err->code;
        render_job_close(&j, &ignored);
        return st;
    }
    *out = j;
    return GEL_OK;
}

/* The column view (profiles and h(t)) of a snapshot one point wide. */
static gel_status render_column(render_job *j, const gel_fields *f, unsigned char *rgb,
                                gel_error *err)
{
    gv_column col = { .z = &f->z, .u = f->uz + 1, .b = f->sp[GEL_SP_B],
                      .beta = f->sp[GEL_SP_BETA], .c = f->sp[GEL_SP_C], .a = f->sp[GEL_SP_A],
                      .t = f->t, .t_end = j->t_end, .ht = j->ht, .hh = j->hh,
                      .nh = j->nh, .phi_star = j->phi_star,
                      .b_scale = j->film.scale[GEL_RFIELD_B] };
    return gv_render_column(j->r, &col, rgb, err);
}

/* The fields into rgb: the column view for one x-point, else the film. */
static gel_status render_fields(render_job *j, const gel_fields *f, unsigned char *rgb,
                                gel_error *err)
{
    return f->nx == 1 ? render_column(j, f, rgb, err)
                      : gv_render_film(j->r, f, &j->film, rgb, err);
}

double render_job_next(render_job *j, double now, double t_row)
{
    const double slack = 1e-9 * j->frame_every;  /* a frame time this close to t_row is it */
    double tf = j->next_frame * j->frame_every;
    if (!j->started) {  /* h(t0), and the frame at t0 if there is one */
        j->frame_at = tf <= now ? now : INFINITY;
        return now;
    }
    j->frame_at = tf <= t_row + slack ? fmin(tf, t_row) : INFINITY;
    return fmin(j->frame_at, t_row);
}

int render_job_needs_fields(const render_job *j, double t)
{
    return j->frame_at <= t;
}

gel_status render_job_write(render_job *j, const render_snap *s, gel_error *err)
{
    j->started = 1;
    if (push_h(j, s->out))
        return gel_fail(err, GEL_ENOMEM, s->out->t, "render: out of memory");
    if (!render_job_needs_fields(j, s->out->t))
        return GEL_OK;
    if (!s->fields)
        return gel_fail(err, GEL_EINVAL, s->out->t, "render: a frame without its fields");
    j->frame_at = INFINITY;
    j->next_frame++;
    unsigned char *rgb = gv_sink_buffer(j->sink);
    if (render_fields(j, s->fields, rgb, err))
        return err->code;
    return gv_sink_submit(j->sink, s->out->t, err);
}

gel_status render_job_close(render_job **pj, gel_error *err)
{
    render_job *j = *pj;
    if (!j)
        return GEL_OK;
    gel_status st = gv_sink_close(&j->sink, err);
    gv_renderer_free(&j->r);
    free(j->ht);
    free(j->hh);
    free(j);
    *pj = NULL;
    return st;
}

long render_job_frames(const render_job *j)
{
    return gv_sink_frames(j->sink);
}

gel_status render_snapshot(const gel_config *cfg, const render_snap *s, const char *path,
                           const char *preset, const char *version, gel_error *err)
{
    const gel_render_opts *ro = &cfg->render;
    render_job j = { 0 };
    job_config(&j, cfg);
    gv_setup setup = { .width = ro->width, .height = ro->height, .supersample = ro->supersample,
                       .backend = ro->backend };
    unsigned char *rgb = malloc((size_t)ro->width * (size_t)ro->height * 3);
    gel_status st = rgb ? GEL_OK : gel_fail(err, GEL_ENOMEM, NAN, "render: out of memory");
    if (st == GEL_OK)
        st = gv_renderer_create(&setup, &j.r, err);
    if (st == GEL_OK && push_h(&j, s->out))
        st = gel_fail(err, GEL_ENOMEM, NAN, "render: out of memory");
    if (st == GEL_OK)
        st = render_fields(&j, s->fields, rgb, err);
    if (st == GEL_OK) {
        char t[32];
        snprintf(t, sizeof t, "%.6g", s->out->t);
        gv_png_text meta[] = { { "Software", version }, { "preset", preset }, { "t", t } };
        st = gv_png_write(path, rgb, ro->width, ro->height, meta, 3, err);
    }
    gv_renderer_free(&j.r);
    free(j.ht);
    free(j.hh);
    free(rgb);
    return st;
}
