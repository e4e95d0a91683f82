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
    double frame_every;
    long next_frame;            /* index of the next frame to render */
    double *ht, *hh;            /* the 1D view's h(t) history */
    int nh, caph;
};

/* h(t) so far, for the column view (kept for either scene: a few doubles per row). */
static int push_h(render_job *j, const gel_sim *s)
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
    gel_outputs out;
    gel_sim_outputs(s, &out);
    j->ht[j->nh] = out.t;
    j->hh[j->nh++] = out.h;
    return 0;
}

gel_status render_job_open(const render_job_opts *o, const gel_sim *s, render_job **out,
                           gel_error *err)
{
    const gel_config *cfg = gel_sim_config(s);
    const gel_render_opts *ro = &cfg->render;
    *out = NULL;
    render_job *j = calloc(1, sizeof *j);
    if (!j)
        return gel_fail(err, GEL_ENOMEM, NAN, "render: out of memory");
    j->frame_every = ro->frame_every;
    j->next_frame = (long)ceil(gel_sim_time(s) / ro->frame_every - 1e-9);
    gv_film_style_from_config(cfg, &j->film);
    gv_setup setup = { .width = ro->width, .height = ro->height,
                       .supersample = ro->supersample, .backend = ro->backend };
    gv_sink_opts so = { .dir = o->frames_dir, .movie = o->movie, .width = ro->width,
                        .height = ro->height, .fps = o->fps > 0 ? o->fps : MOVIE_FPS,
                        .keep_partial = o->keep_partial, .preset = o->preset,
                        .version = o->version, .settings = o->settings,
                        .provenance = o->provenance, .first_index = j->next_frame };
    if (gv_renderer_create(&setup, &j->r, err) || gv_sink_open(&so, &j->sink, err) ||
        (push_h(j, s) && gel_fail(err, GEL_ENOMEM, NAN, "render: out of memory"))) {
        gel_error ignored;
        gel_status st = err->code;
        render_job_close(&j, &ignored);
        return st;
    }
    *out = j;
    return GEL_OK;
}

/* The column view (profiles and h(t)) of a snapshot one point wide. */
static gel_status render_column(render_job *j, const gel_sim *s, const gel_fields *f,
                                unsigned char *rgb, gel_error *err)
{
    const gel_config *cfg = gel_sim_config(s);
    gv_column col = { .z = &f->z, .u = f->uz + 1, .b = f->sp[GEL_SP_B],
                      .beta = f->sp[GEL_SP_BETA], .c = f->sp[GEL_SP_C], .a = f->sp[GEL_SP_A],
                      .t = f->t, .t_end = cfg->run.t_end, .ht = j->ht, .hh = j->hh,
                      .nh = j->nh, .phi_star = cfg->model.phi_star,
                      .b_scale = j->film.scale[GEL_RFIELD_B] };
    return gv_render_column(j->r, &col, rgb, err);
}

/* The current state into rgb: the column view for one x-point, else the film. */
static gel_status render_state(render_job *j, const gel_sim *s, unsigned char *rgb,
                               gel_error *err)
{
    gel_fields f;
    if (gel_sim_fields(s, &f, err))
        return err->code;
    gel_status st = f.nx == 1 ? render_column(j, s, &f, rgb, err)
                              : gv_render_film(j->r, &f, &j->film, rgb, err);
    gel_fields_free(&f);
    return st;
}

static gel_status render_now(render_job *j, const gel_sim *s, gel_error *err)
{
    unsigned char *rgb = gv_sink_buffer(j->sink);
    gel_status st = render_state(j, s, rgb, err);
    if (st == GEL_OK)
        st = gv_sink_submit(j->sink, gel_sim_time(s), err);
    return st;
}

static gel_status step_to(render_job *j, gel_sim *s, double t, gel_error *err)
{
    if (gel_sim_advance(s, t, err))
        return err->code;
    if (push_h(j, s))
        return gel_fail(err, GEL_ENOMEM, t, "render: out of memory");
    return GEL_OK;
}

gel_status render_job_advance(render_job *j, gel_sim *s, double t_out, gel_error *err)
{
    const double slack = 1e-9 * j->frame_every;  /* a frame time this close to t_out is it */
    for (;;) {
        double tf = j->next_frame * j->frame_every;
        if (tf > t_out + slack)
            break;
        if (tf > gel_sim_time(s) && step_to(j, s, fmin(tf, t_out), err))
            return err->code;
        if (render_now(j, s, err))
            return err->code;
        j->next_frame++;
    }
    if (t_out > gel_sim_time(s) && step_to(j, s, t_out, err))
        return err->code;
    return GEL_OK;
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

gel_status render_snapshot(const gel_sim *s, const char *path, const char *preset,
                           const char *version, gel_error *err)
{
    const gel_render_opts *ro = &gel_sim_config(s)->render;
    render_job j = { 0 };
    gv_film_style_from_config(gel_sim_config(s), &j.film);
    gv_setup setup = { .width = ro->width, .height = ro->height, .supersample = ro->supersample,
                       .backend = ro->backend };
    unsigned char *rgb = malloc((size_t)ro->width * (size_t)ro->height * 3);
    gel_status st = rgb ? GEL_OK : gel_fail(err, GEL_ENOMEM, NAN, "render: out of memory");
    if (st == GEL_OK)
        st = gv_renderer_create(&setup, &j.r, err);
    if (st == GEL_OK && push_h(&j, s))
        st = gel_fail(err, GEL_ENOMEM, NAN, "render: out of memory");
    if (st == GEL_OK)
        st = render_state(&j, s, rgb, err);
    if (st == GEL_OK) {
        char t[32];
        snprintf(t, sizeof t, "%.6g", gel_sim_time(s));
        gv_png_text meta[] = { { "Software", version }, { "preset", preset }, { "t", t } };
        st = gv_png_write(path, rgb, ro->width, ro->height, meta, 3, err);
    }
    gv_renderer_free(&j.r);
    free(j.ht);
    free(j.hh);
    free(rgb);
    return st;
}
