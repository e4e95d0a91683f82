/* Frames of a run, for the command line: `gelview --headless PRESET --frames DIR
 * [--size WxH] [--movie FILE.mp4]`, as an output of the driver's run loop (io/out_sink.h):
 * the job asks for a stop at every multiple of render.frame_every, is handed a snapshot at
 * every stop (the h(t) history of the 1D column view), renders the scene at its frame times
 * (the 2D film, or the 1D column view for a 1D run) and hands the frame to the writer thread
 * (sink.h). It never advances the simulation and holds no solver: what it gets are the
 * snapshot's values (render_snap) and the run's configuration. */
#ifndef RENDER_JOB_H
#define RENDER_JOB_H

#include "gel_config.h"
#include "gel_error.h"
#include "gel_fields.h"
#include "gel_outputs.h"

/* A snapshot of the run: its outputs (t, h) and, at a frame time, its fields. */
typedef struct {
    const gel_outputs *out;
    const gel_fields *fields;  /* NULL except where render_job_needs_fields said so */
} render_snap;

typedef struct {
    const char *frames_dir;   /* NULL: no PNG frames */
    const char *movie;        /* NULL: no movie */
    const char *preset;       /* for the PNG metadata */
    const char *version;
    const char *settings;     /* the --set values on one line, for the PNG metadata */
    const char *provenance;   /* the run's record (provenance.h), for the PNG metadata */
    double fps;               /* movie frame rate (0: 20) */
    int keep_partial;         /* keep a movie whose encoding failed */
} render_job_opts;

typedef struct render_job render_job;

/* Sets up the renderer and the outputs for a run of cfg from time t0. Fails with a message
 * naming what is missing (shader, font, ffmpeg) or cannot be created. */
gel_status render_job_open(const render_job_opts *o, const gel_config *cfg, double t0,
                           render_job **out, gel_error *err);
/* The time the job wants next, the run being at now before a row at t_row: now for the
 * first snapshot; the next frame time if it is before t_row (a frame within 1e-9
 * frame_every after t_row is t_row's); else t_row (h(t) at every row). */
double render_job_next(render_job *j, double now, double t_row);
/* Whether the snapshot at t is a frame's (it then needs the fields). */
int render_job_needs_fields(const render_job *j, double t);
/* The snapshot at time s->out->t: into h(t), and rendered if it is a frame's. */
gel_status render_job_write(render_job *j, const render_snap *s, gel_error *err);
/* Waits for the last frames to be written and the movie to be finished. */
gel_status render_job_close(render_job **j, gel_error *err);
long render_job_frames(const render_job *j);

/* One PNG of a snapshot (fields required) of a run of cfg at path (temporary name, then
 * renamed), for the control panel's 'p'. It makes a renderer for the call: GL contexts
 * belong to one thread, and the panel calls this on its solver thread. The 1D view's h(t)
 * then shows the current point. */
gel_status render_snapshot(const gel_config *cfg, const render_snap *s, const char *path,
                           const char *preset, const char *version, gel_error *err);

#endif
