/* Benchmark: milliseconds per 1280x512 frame of the 2D film (synthetic fields with flow),
 * render + PNG write, with the PNG encoding on the writer thread as in a real run. Prints
 * the median over the frames, and the median render time alone. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "bench_util.h"
#include "renderer.h"
#include "sink.h"
#include "synth.h"

enum { FRAMES = 40 };

int main(void)
{
    gel_config cfg;
    gel_config_defaults(&cfg);
    gel_error err;
    gv_setup su = { .width = cfg.render.width, .height = cfg.render.height,
                    .supersample = cfg.render.supersample };
    char dir[] = "/tmp/gelview_bench_XXXXXX";
    gv_renderer *r;
    gv_sink *sink;
    gv_film_style st;
    gv_film_style_from_config(&cfg, &st);
    gv_sink_opts so = { .dir = mkdtemp(dir), .width = su.width, .height = su.height,
                        .fps = 20, .preset = "bench", .version = "bench" };
    if (!so.dir || gv_renderer_create(&su, &r, &err) || gv_sink_open(&so, &sink, &err)) {
        fprintf(stderr, "bench_render: %s\n", so.dir ? err.msg : "mkdtemp failed");
        return 1;
    }
    gel_fields f[FRAMES];
    double frame[FRAMES], render[FRAMES];
    for (int i = 0; i < FRAMES; i++)
        if (synth_fields(&cfg, 512, 0.05 * i, &f[i], &err))
            return 1;
    double t0 = 1e3 * bench_seconds();
    for (int i = 0; i < FRAMES; i++) {
        unsigned char *rgb = gv_sink_buffer(sink);
        double a = 1e3 * bench_seconds();
        if (gv_render_film(r, &f[i], &st, rgb, &err) || gv_sink_submit(sink, f[i].t, &err)) {
            fprintf(stderr, "bench_render: %s\n", err.msg);
            return 1;
        }
        double b = 1e3 * bench_seconds();
        render[i] = b - a;
        frame[i] = b - t0;
        t0 = b;
    }
    double c = 1e3 * bench_seconds();
    if (gv_sink_close(&sink, &err)) {
        fprintf(stderr, "bench_render: %s\n", err.msg);
        return 1;
    }
    double drain = 1e3 * bench_seconds() - c;
    printf("bench_render: %dx%d, %dx%d samples per pixel (%s), llvmpipe: median %.1f ms per "
           "frame (render + PNG write, overlapped), median render alone %.1f ms; last PNG "
           "drained in %.1f ms\n", su.width, su.height, su.supersample, su.supersample,
           gv_renderer_antialiasing(r), bench_median(frame, FRAMES), bench_median(render, FRAMES), drain);
    for (int i = 0; i < FRAMES; i++) {
        char path[128];
        snprintf(path, sizeof path, "%s/frame_%05d.png", dir, i);
        remove(path);
        gel_fields_free(&f[i]);
    }
    rmdir(dir);
    gv_renderer_free(&r);
    return 0;
}
