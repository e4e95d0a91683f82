/* The entry point of the renderer module (render_api.h). */
#include "render_api.h"

__attribute__((visibility("default"))) const gv_render_api *gelview_render_api(void)
{
    static const gv_render_api api = {
        .version = GV_RENDER_API_VERSION,
        .job_open = render_job_open,
        .job_advance = render_job_advance,
        .job_close = render_job_close,
        .job_frames = render_job_frames,
        .snapshot = render_snapshot,
    };
    return &api;
}
