/* Frames of a run, for the command line: `gelview --headless PRESET --frames DIR
 * [--size WxH] [--movie FILE.mp4]`. The driver owns the run loop and calls
 * render_job_advance() instead of gel_sim_advance(); the job stops at every multiple of
 * render.frame_every on the way, renders the scene there (the 2D film, or the 1D column
 * view for a 1D run) and hands the frame to the writer thread (sink.h). */
#ifndef RENDER_JOB_H
#define RENDER_JOB_H

#include "sim.h"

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

/* Sets up the renderer and the outputs for the simulation s at its current time. Fails
 * with a message naming what is missing (shader, font, ffmpeg) or cannot be created. */
gel_status render_job_open(const render_job_opts *o, const gel_sim *s, render_job **out,
                           gel_error *err);
/* Advances s to t_out, rendering every frame time up to and including t_out. */
gel_status render_job_advance(render_job *j, gel_sim *s, double t_out, gel_error *err);
/* Waits for the last frames to be written and the movie to be finished. */
gel_status render_job_close(render_job **j, gel_error *err);
long render_job_frames(const render_job *j);

/* One PNG of s's current state at path (temporary name, then renamed), for the control
 * panel's 'p'. It makes a renderer for the call: GL contexts belong to one thread, and the
 * panel calls this on its solver thread. The 1D view's h(t) then shows the current point. */
gel_status render_snapshot(const gel_sim *s, const char *path, const char *preset,
                           const char *version, gel_error *err);

#endif
