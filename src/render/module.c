/* The entry point of the renderer module (render_api.h); the linker exports nothing else
 * (module.map). */
#include "render_api.h"
#include "sink.h"

/* GV_STAMP_TEST_MISMATCH builds the module of the stamp test: one layout entry more, as
 * if its core had a type the driver's has not. */
static const size_t layout[] = {
    GV_RENDER_LAYOUT,
#ifdef GV_STAMP_TEST_MISMATCH
    0,
#endif
};

static const gv_render_stamp stamp = {
    .version = GELVIEW_VERSION,
    .api = GV_RENDER_API_VERSION,
    .n_layout = (int)(sizeof layout / sizeof layout[0]),
    .layout = layout,
};

const gv_render_api *gelview_render_api(void)
{
    static const gv_render_api api = {
        .version = GV_RENDER_API_VERSION,
        .stamp = &stamp,
        .job_open = render_job_open,
        .job_next = render_job_next,
        .job_needs_fields = render_job_needs_fields,
        .job_write = render_job_write,
        .job_close = render_job_close,
        .job_frames = render_job_frames,
        .snapshot = render_snapshot,
        .movie_check = gv_movie_check,
    };
    return &api;
}
