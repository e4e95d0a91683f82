/* Where finished frames go: numbered PNG files in a directory and/or an ffmpeg process
 * encoding a movie, both written by a second thread, so that encoding frame k overlaps
 * with rendering frame k + 1. Two frame buffers alternate between the threads. */
#ifndef GV_SINK_H
#define GV_SINK_H

#include <stddef.h>

#include "gel_error.h"

typedef struct {
    const char *dir;          /* NULL: no PNG files; else DIR/frame_00000.png, ... */
    const char *movie;        /* NULL: no movie; else the file ffmpeg writes */
    int width, height;
    double fps;               /* movie frame rate */
    int keep_partial;         /* keep a movie whose encoding failed (else it is removed) */
    const char *preset;       /* PNG metadata */
    const char *version;
    const char *settings;     /* PNG metadata: the --set values (NULL: none) */
    const char *provenance;   /* PNG metadata: the run's record (NULL: none) */
    long first_index;         /* the first frame's number: a resumed run continues the
                                 numbering of the frames before its checkpoint */
} gv_sink_opts;

typedef struct gv_sink gv_sink;

/* Creates the directory (if missing) and starts ffmpeg (if a movie is wanted); says so
 * clearly when ffmpeg is not installed. */
gel_status gv_sink_open(const gv_sink_opts *o, gv_sink **out, gel_error *err);
/* The buffer to render the next frame into (width * height * 3 bytes); waits until the
 * writer is done with it. */
unsigned char *gv_sink_buffer(gv_sink *s);
/* Hands the buffer over as the frame at time t. Returns an error of an earlier frame, if
 * the writer hit one (the frame is then dropped). */
gel_status gv_sink_submit(gv_sink *s, double t, gel_error *err);
/* Writes what is pending, stops the thread, finishes the movie; the first error wins. */
gel_status gv_sink_close(gv_sink **s, gel_error *err);
long gv_sink_frames(const gv_sink *s);

/* The ffmpeg executable on PATH, into path; 0 if found. */
int gv_find_ffmpeg(char *path, size_t size);

/* Whether --movie can work: a name ending in .mp4 (H.264), .webm (VP9) or .gif, and ffmpeg
 * on PATH with that encoder (GEL_EINVAL naming what is missing). Starts ffmpeg once, writes
 * nothing. ffmpeg writes MOVIE.partial, renamed to MOVIE when it succeeded. */
gel_status gv_movie_check(const char *movie, gel_error *err);

#endif
