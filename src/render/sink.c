#include "sink.h"

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "png_out.h"

extern char **environ;

/* The movie kinds, by the file's extension. H.264 and VP9 get 4:2:0 video converted with
 * the BT.709 matrix (the filter) and tagged so (the colour options), so that players show the
 * frames' colours; MP4 moves its index to the front (+faststart) for playback while loading.
 * A GIF gets a palette made from the whole movie (palettegen, then paletteuse). */
#define YUV_FILTER "pad=ceil(iw/2)*2:ceil(ih/2)*2,scale=out_color_matrix=bt709:out_range=tv," \
                   "format=yuv420p"
#define COLOUR_TAGS "-color_primaries", "bt709", "-color_trc", "bt709", "-colorspace", "bt709", \
                    "-color_range", "tv"
static const char *const MP4_ARGS[] = { "-vf", YUV_FILTER, "-c:v", "libx264", "-crf", "18",
                                        COLOUR_TAGS, "-movflags", "+faststart", "-f", "mp4",
                                        NULL };
static const char *const WEBM_ARGS[] = { "-vf", YUV_FILTER, "-c:v", "libvpx-vp9", "-crf", "31",
                                         "-b:v", "0", "-row-mt", "1", COLOUR_TAGS, "-f", "webm",
                                         NULL };
static const char *const GIF_ARGS[] = { "-filter_complex",
                                        "split[a][b];[a]palettegen[p];[b][p]paletteuse",
                                        "-c:v", "gif", "-f", "gif", NULL };
static const struct movie_kind {
    const char *ext, *encoder;
    const char *const *args;
} KINDS[] = {
    { ".mp4", "libx264", MP4_ARGS },
    { ".webm", "libvpx-vp9", WEBM_ARGS },
    { ".gif", "gif", GIF_ARGS },
};
enum { N_KINDS = sizeof KINDS / sizeof KINDS[0], MOVIE_ARGS_MAX = 48 };
static const char PARTIAL[] = ".partial";  /* ffmpeg writes NAME.partial, renamed when done */

/* The kind of movie the name asks for (by its extension, in any case), or NULL. */
static const struct movie_kind *movie_kind_of(const char *movie)
{
    const char *dot = strrchr(movie, '.');
    for (int i = 0; dot && i < N_KINDS; i++)
        if (strcasecmp(dot, KINDS[i].ext) == 0)
            return &KINDS[i];
    return NULL;
}

struct gv_sink {
    gv_sink_opts o;
    unsigned char *buf[2];
    int cur;                  /* the buffer the renderer fills next */
    int in_use[2];            /* handed to the writer and not yet written */
    int pending;              /* buffer waiting for the writer, -1 if none */
    double pending_t;
    long next_index, written; /* the writer's counts (under lock) */
    long submitted;           /* the renderer's count (its thread only) */
    int closing, thread_started;
    gel_error first_err;      /* the writer's first error (code GEL_OK if none) */
    pthread_t thread;
    pthread_mutex_t lock;
    pthread_cond_t cond;
    int movie_fd;             /* our end of ffmpeg's standard input, -1 if none */
    pid_t ffmpeg;
    char *partial;            /* the file ffmpeg writes, renamed to the movie when done */
};

int gv_find_ffmpeg(char *path, size_t size)
{
    const char *p = getenv("PATH");
    if (!p)
        p = "/usr/bin:/bin";
    while (*p) {
        size_t n = strcspn(p, ":");
        snprintf(path, size, "%.*s/ffmpeg", (int)n, n ? p : ".");
        if (access(path, X_OK) == 0)
            return 0;
        p += n + (p[n] == ':');
    }
    return -1;
}

/* Runs ffmpeg's help for the encoder: it prints "Encoder libx264 ..." only if it has it. */
static int has_encoder(const char *exe, const char *encoder)
{
    char arg[64], out[4096];
    snprintf(arg, sizeof arg, "encoder=%s", encoder);
    char *const argv[] = { (char *)exe, "-hide_banner", "-loglevel", "error", "-h", arg, NULL };
    int fd[2];
    if (pipe(fd))
        return 0;
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, fd[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&fa, fd[0]);
    pid_t pid;
    int rc = posix_spawn(&pid, exe, &fa, NULL, argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    close(fd[1]);
    size_t n = 0;
    ssize_t k;
    while (rc == 0 && n + 1 < sizeof out && (k = read(fd[0], out + n, sizeof out - 1 - n)) != 0)
        if (k > 0)
            n += (size_t)k;
        else if (errno != EINTR)
            break;
    close(fd[0]);
    out[n] = '\0';
    int status = 0;
    while (rc == 0 && waitpid(pid, &status, 0) < 0 && errno == EINTR)
        continue;
    char want[80];
    snprintf(want, sizeof want, "Encoder %s ", encoder);
    return rc == 0 && strstr(out, want) != NULL;
}

gel_status gv_movie_check(const char *movie, gel_error *err)
{
    char exe[1024];
    const struct movie_kind *k = movie_kind_of(movie);
    if (!k)
        return gel_fail(err, GEL_EINVAL, NAN, "--movie %s: the name must end in .mp4 (H.264), "
                        ".webm (VP9) or .gif", movie);
    if (gv_find_ffmpeg(exe, sizeof exe))
        return gel_fail(err, GEL_EINVAL, NAN, "--movie %s: ffmpeg is not installed (not found "
                        "on PATH); install it (apt-get install ffmpeg) or use --frames DIR",
                        movie);
    if (!has_encoder(exe, k->encoder))
        return gel_fail(err, GEL_EINVAL, NAN, "--movie %s: %s has no %s encoder (ffmpeg -h "
                        "encoder=%s); install a full ffmpeg or use --frames DIR", movie, exe,
                        k->encoder, k->encoder);
    return GEL_OK;
}

/* ffmpeg's arguments for the movie: raw RGB frames of the sink's size and rate on its
 * standard input, the kind's encoder, out as the output file. */
static void movie_argv(const gv_sink *s, char *exe, char *size, char *fps, char *out,
                       char *argv[MOVIE_ARGS_MAX])
{
    char *const head[] = { exe, "-loglevel", "error", "-y", "-f", "rawvideo", "-pix_fmt",
                           "rgb24", "-s", size, "-r", fps, "-i", "-" };
    int n = 0;
    for (size_t i = 0; i < sizeof head / sizeof head[0]; i++)
        argv[n++] = head[i];
    for (const char *const *a = movie_kind_of(s->o.movie)->args; *a; a++)
        argv[n++] = (char *)*a;
    argv[n++] = out;
    argv[n] = NULL;
}

/* ffmpeg reads raw RGB frames on its standard input: an argument vector, no shell. Its stdin
 * is a socket rather than a pipe so that a dead ffmpeg makes our writes fail with EPIPE
 * (send with MSG_NOSIGNAL) instead of killing gelview with SIGPIPE. */
static gel_status start_ffmpeg(gv_sink *s, gel_error *err)
{
    char exe[1024], size[32], fps[32], *argv[MOVIE_ARGS_MAX];
    gel_status st = gv_movie_check(s->o.movie, err);
    if (st != GEL_OK)
        return st;
    if (!(s->partial = malloc(strlen(s->o.movie) + sizeof PARTIAL)))
        return gel_fail(err, GEL_ENOMEM, NAN, "--movie: out of memory");
    strcat(strcpy(s->partial, s->o.movie), PARTIAL);
    gv_find_ffmpeg(exe, sizeof exe);
    snprintf(size, sizeof size, "%dx%d", s->o.width, s->o.height);
    snprintf(fps, sizeof fps, "%g", s->o.fps);
    movie_argv(s, exe, size, fps, s->partial, argv);
    int sv[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv))
        return gel_fail(err, GEL_EINVAL, NAN, "--movie: socketpair: %s", strerror(errno));
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, sv[1], STDIN_FILENO);
    int rc = posix_spawn(&s->ffmpeg, exe, &fa, NULL, argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    close(sv[1]);
    if (rc) {
        close(sv[0]);
        return gel_fail(err, GEL_EINVAL, NAN, "--movie: cannot run %s: %s", exe, strerror(rc));
    }
    shutdown(sv[0], SHUT_RD);
    s->movie_fd = sv[0];
    return GEL_OK;
}

static int send_all(int fd, const unsigned char *p, size_t n)
{
    while (n > 0) {
        ssize_t k = send(fd, p, n, MSG_NOSIGNAL);
        if (k < 0 && errno == EINTR)
            continue;
        if (k <= 0)
            return -1;
        p += k;
        n -= (size_t)k;
    }
    return 0;
}

static gel_status write_png(gv_sink *s, const unsigned char *rgb, long index, double t,
                            gel_error *err)
{
    char path[1100], tbuf[32], soft[64];
    snprintf(path, sizeof path, "%s/frame_%05ld.png", s->o.dir, index);
    snprintf(tbuf, sizeof tbuf, "%.6g", t);
    snprintf(soft, sizeof soft, "gelview %s", s->o.version ? s->o.version : "unknown");
    const gv_png_text meta[] = {
        { "Software", soft }, { "preset", s->o.preset ? s->o.preset : "" }, { "t", tbuf },
        { "set", s->o.settings ? s->o.settings : "" },
        { "provenance", s->o.provenance ? s->o.provenance : "" },
    };
    return gv_png_write(path, rgb, s->o.width, s->o.height, meta, 5, err);
}

static void write_frame(gv_sink *s, int b, long index, double t)
{
    gel_error err = { .code = GEL_OK };
    size_t bytes = (size_t)s->o.width * (size_t)s->o.height * 3;
    if (s->o.dir)
        write_png(s, s->buf[b], index, t, &err);
    if (err.code == GEL_OK && s->movie_fd >= 0 && send_all(s->movie_fd, s->buf[b], bytes))
        gel_fail(&err, GEL_EINVAL, t, "--movie %s: ffmpeg stopped reading frames (%s)",
                 s->o.movie, strerror(errno));
    pthread_mutex_lock(&s->lock);
    if (err.code != GEL_OK && s->first_err.code == GEL_OK)
        s->first_err = err;
    s->in_use[b] = 0;
    s->written++;
    pthread_cond_broadcast(&s->cond);
    pthread_mutex_unlock(&s->lock);
}

static void *writer(void *arg)
{
    gv_sink *s = arg;
    pthread_mutex_lock(&s->lock);
    for (;;) {
        while (s->pending < 0 && !s->closing)
            pthread_cond_wait(&s->cond, &s->lock);
        if (s->pending < 0)
            break;
        int b = s->pending;
        long index = s->next_index++;
        double t = s->pending_t;
        s->pending = -1;
        pthread_cond_broadcast(&s->cond);
        pthread_mutex_unlock(&s->lock);
        write_frame(s, b, index, t);
        pthread_mutex_lock(&s->lock);
    }
    pthread_mutex_unlock(&s->lock);
    return NULL;
}

static gel_status make_dir(const char *dir, gel_error *err)
{
    struct stat st;
    if (mkdir(dir, 0777) == 0 || (errno == EEXIST && stat(dir, &st) == 0 && S_ISDIR(st.st_mode)))
        return GEL_OK;
    return gel_fail(err, GEL_EINVAL, NAN, "--frames %s: cannot create the directory: %s", dir,
                    errno == EEXIST ? "a file of that name exists" : strerror(errno));
}

gel_status gv_sink_open(const gv_sink_opts *o, gv_sink **out, gel_error *err)
{
    *out = NULL;
    gv_sink *s = calloc(1, sizeof *s);
    size_t bytes = (size_t)o->width * (size_t)o->height * 3;
    if (!s)
        return gel_fail(err, GEL_ENOMEM, NAN, "frames: out of memory");
    *s = (gv_sink){ .o = *o, .pending = -1, .movie_fd = -1, .ffmpeg = -1,
                    .next_index = o->first_index, .first_err = { .code = GEL_OK } };
    s->buf[0] = malloc(bytes);
    s->buf[1] = malloc(bytes);
    pthread_mutex_init(&s->lock, NULL);
    pthread_cond_init(&s->cond, NULL);
    gel_status st = !s->buf[0] || !s->buf[1]
                  ? gel_fail(err, GEL_ENOMEM, NAN, "frames: out of memory") : GEL_OK;
    if (st == GEL_OK && o->dir)
        st = make_dir(o->dir, err);
    if (st == GEL_OK && o->movie)
        st = start_ffmpeg(s, err);
    if (st == GEL_OK && pthread_create(&s->thread, NULL, writer, s) != 0)
        st = gel_fail(err, GEL_ENOMEM, NAN, "frames: cannot start the writer thread");
    s->thread_started = st == GEL_OK;
    if (st != GEL_OK) {
        gel_error ignored;
        gv_sink_close(&s, &ignored);
        return st;
    }
    *out = s;
    return GEL_OK;
}

unsigned char *gv_sink_buffer(gv_sink *s)
{
    pthread_mutex_lock(&s->lock);
    while (s->in_use[s->cur])
        pthread_cond_wait(&s->cond, &s->lock);
    pthread_mutex_unlock(&s->lock);
    return s->buf[s->cur];
}

gel_status gv_sink_submit(gv_sink *s, double t, gel_error *err)
{
    pthread_mutex_lock(&s->lock);
    while (s->pending >= 0)
        pthread_cond_wait(&s->cond, &s->lock);
    gel_error e = s->first_err;
    if (e.code == GEL_OK) {
        s->pending = s->cur;
        s->pending_t = t;
        s->in_use[s->cur] = 1;
        s->cur ^= 1;
        s->submitted++;
        pthread_cond_broadcast(&s->cond);
    }
    pthread_mutex_unlock(&s->lock);
    if (e.code != GEL_OK && err)
        *err = e;
    return e.code;
}

/* Closes ffmpeg's input and waits for it; its exit status decides. */
static gel_status wait_ffmpeg(gv_sink *s, gel_error *err)
{
    int status = 0;
    if (s->movie_fd >= 0)
        close(s->movie_fd);
    s->movie_fd = -1;
    if (s->ffmpeg <= 0)
        return GEL_OK;
    while (waitpid(s->ffmpeg, &status, 0) < 0 && errno == EINTR)
        continue;
    s->ffmpeg = -1;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0)
        return GEL_OK;
    return gel_fail(err, GEL_EINVAL, NAN, "--movie %s: ffmpeg failed (%s %d)%s%s", s->o.movie,
                    WIFEXITED(status) ? "exit status" : "signal",
                    WIFEXITED(status) ? WEXITSTATUS(status) : WTERMSIG(status),
                    s->o.keep_partial ? "; the partial movie is kept as " : "",
                    s->o.keep_partial ? s->partial : "");
}

/* The finished movie renamed into place; a failed one removed, or kept if asked
 * (keep_partial) under its partial name: a broken movie must not pass for a finished one. */
static gel_status finish_ffmpeg(gv_sink *s, int failed, gel_error *err)
{
    gel_status st = wait_ffmpeg(s, err);
    if (!s->partial)
        return st;
    if (st == GEL_OK && !failed && rename(s->partial, s->o.movie) != 0)
        st = gel_fail(err, GEL_EINVAL, NAN, "--movie %s: cannot rename %s into place: %s",
                      s->o.movie, s->partial, strerror(errno));
    if (!((st != GEL_OK || failed) && s->o.keep_partial))
        remove(s->partial);  /* nothing left when renamed */
    free(s->partial);
    s->partial = NULL;
    return st;
}

gel_status gv_sink_close(gv_sink **ps, gel_error *err)
{
    gv_sink *s = *ps;
    if (!s)
        return GEL_OK;
    if (s->thread_started) {
        pthread_mutex_lock(&s->lock);
        s->closing = 1;
        pthread_cond_broadcast(&s->cond);
        pthread_mutex_unlock(&s->lock);
        pthread_join(s->thread, NULL);
    }
    gel_status st = s->first_err.code;
    if (st != GEL_OK && err)
        *err = s->first_err;
    gel_error ferr;
    if (finish_ffmpeg(s, st != GEL_OK, &ferr) != GEL_OK && st == GEL_OK) {
        st = ferr.code;
        if (err)
            *err = ferr;
    }
    pthread_cond_destroy(&s->cond);
    pthread_mutex_destroy(&s->lock);
    free(s->buf[0]);
    free(s->buf[1]);
    free(s);
    *ps = NULL;
    return st;
}

long gv_sink_frames(const gv_sink *s)
{
    return s->submitted;
}
