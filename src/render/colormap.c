#include "colormap.h"

#include <math.h>

/* ColorBrewer sequential and diverging schemes (Cynthia Brewer, Penn State), 9 classes. */
static const unsigned char blues[][3] = {
    { 247, 251, 255 }, { 222, 235, 247 }, { 198, 219, 239 }, { 158, 202, 225 },
    { 107, 174, 214 }, { 66, 146, 198 }, { 33, 113, 181 }, { 8, 81, 156 }, { 8, 48, 107 },
};
static const unsigned char ylorbr[][3] = {
    { 255, 255, 229 }, { 255, 247, 188 }, { 254, 227, 145 }, { 254, 196, 79 },
    { 254, 153, 41 }, { 236, 112, 20 }, { 204, 76, 2 }, { 153, 52, 4 }, { 102, 37, 6 },
};
static const unsigned char greens[][3] = {
    { 247, 252, 245 }, { 229, 245, 224 }, { 199, 233, 192 }, { 161, 217, 155 },
    { 116, 196, 118 }, { 65, 171, 93 }, { 35, 139, 69 }, { 0, 109, 44 }, { 0, 68, 27 },
};
static const unsigned char purples[][3] = {
    { 252, 251, 253 }, { 239, 237, 245 }, { 218, 218, 235 }, { 188, 189, 220 },
    { 158, 154, 200 }, { 128, 125, 186 }, { 106, 81, 163 }, { 84, 39, 143 }, { 63, 0, 125 },
};
static const unsigned char rdbu[][3] = {  /* low = blue, high = red */
    { 33, 102, 172 }, { 67, 147, 195 }, { 146, 197, 222 }, { 209, 229, 240 },
    { 247, 247, 247 }, { 253, 219, 199 }, { 244, 165, 130 }, { 214, 96, 77 }, { 178, 24, 43 },
};

/* Missing data is a mid grey that none of the tables contains. */
static const gv_cmap maps[GV_CMAP_COUNT] = {
    [GV_CMAP_BLUES] = { "blues", 9, blues, { 150, 150, 150 } },
    [GV_CMAP_YLORBR] = { "ylorbr", 9, ylorbr, { 150, 150, 150 } },
    [GV_CMAP_GREENS] = { "greens", 9, greens, { 150, 150, 150 } },
    [GV_CMAP_PURPLES] = { "purples", 9, purples, { 150, 150, 150 } },
    [GV_CMAP_RDBU] = { "rdbu", 9, rdbu, { 120, 120, 120 } },
};

const gv_cmap *gv_cmap_get(gv_cmap_id id)
{
    return &maps[id];
}

void gv_cmap_eval(const gv_cmap *m, double s, unsigned char rgb[3])
{
    s = s < 0 ? 0 : s > 1 ? 1 : s;
    double pos = s * (m->n - 1);
    int i = (int)pos;
    if (i >= m->n - 1)
        i = m->n - 2;
    double f = pos - i;
    for (int c = 0; c < 3; c++)
        rgb[c] = (unsigned char)lround((1 - f) * m->stop[i][c] + f * m->stop[i + 1][c]);
}

void gv_cmap_texels(const gv_cmap *m, unsigned char *rgb)
{
    for (int i = 0; i < GV_CMAP_SIZE; i++)
        gv_cmap_eval(m, i / (double)(GV_CMAP_SIZE - 1), rgb + 3 * i);
}

float gv_scale_map(const gv_scale *sc, double v)
{
    if (isnan(v))
        return GV_MISSING;
    double s;
    if (sc->log)
        s = v <= 0 ? 0 : log(v / sc->lo) / log(sc->hi / sc->lo);
    else
        s = (v - sc->lo) / (sc->hi - sc->lo);
    return (float)(s < 0 ? 0 : s > 1 ? 1 : s);
}

