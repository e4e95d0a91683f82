/* Parts of fb.h that do not depend on the backend. */
#include "fb.h"

#include <stddef.h>

void gv_fb_downsample(const unsigned char *src, int w, int h, int ss, unsigned char *dst)
{
    size_t stride = (size_t)w * (size_t)ss * 4;
    int n = ss * ss;
    if (ss == 1) {  /* a copy: RGBA to RGB, rows flipped */
        for (int y = 0; y < h; y++) {
            const unsigned char *p = src + (size_t)(h - 1 - y) * stride;
            unsigned char *out = dst + (size_t)y * (size_t)w * 3;
            for (int x = 0; x < w; x++, p += 4, out += 3) {
                out[0] = p[0];
                out[1] = p[1];
                out[2] = p[2];
            }
        }
        return;
    }
    for (int y = 0; y < h; y++) {
        /* output row y (from the top) is made of source rows counted from the bottom */
        const unsigned char *block = src + (size_t)(h - 1 - y) * (size_t)ss * stride;
        unsigned char *out = dst + (size_t)y * (size_t)w * 3;
        for (int x = 0; x < w; x++) {
            unsigned sum[3] = { 0, 0, 0 };
            for (int j = 0; j < ss; j++) {
                const unsigned char *p = block + (size_t)j * stride + (size_t)x * ss * 4;
                for (int i = 0; i < ss; i++, p += 4) {
                    sum[0] += p[0];
                    sum[1] += p[1];
                    sum[2] += p[2];
                }
            }
            for (int c = 0; c < 3; c++)
                out[3 * x + c] = (unsigned char)((sum[c] + (unsigned)n / 2) / (unsigned)n);
        }
    }
}
