/* Colour maps as pure tables: a list of evenly spaced RGB stops, interpolated linearly,
 * plus an explicit colour for missing data (NaN values, or a field a region does not have).
 * The renderer uploads each table as a 1D texture; the value-to-[0, 1] scaling is separate
 * (gv_scale), so one table serves linear and logarithmic scales. */
#ifndef GV_COLORMAP_H
#define GV_COLORMAP_H

enum { GV_CMAP_SIZE = 256 };  /* texels per uploaded table */

typedef enum {
    GV_CMAP_BLUES,     /* bound copper, as in the paper's Fig. 3 */
    GV_CMAP_YLORBR,    /* fluid speed, as in Movie S1 */
    GV_CMAP_GREENS,
    GV_CMAP_PURPLES,
    GV_CMAP_RDBU,      /* diverging, for the pressure */
    GV_CMAP_COUNT
} gv_cmap_id;

typedef struct {
    const char *name;
    int n;                       /* stops */
    const unsigned char (*stop)[3];
    unsigned char missing[3];
} gv_cmap;

const gv_cmap *gv_cmap_get(gv_cmap_id id);
/* The colour at s in [0, 1] (clamped) as 8-bit RGB. */
void gv_cmap_eval(const gv_cmap *m, double s, unsigned char rgb[3]);
/* GV_CMAP_SIZE RGB texels of the table. */
void gv_cmap_texels(const gv_cmap *m, unsigned char *rgb);

/* Value to colour-map coordinate. */
typedef struct {
    double lo, hi;
    int log;        /* 1: logarithmic between lo > 0 and hi */
} gv_scale;

/* s in [0, 1], clamped; values at or below 0 on a log scale map to 0; NaN maps to
 * GV_MISSING, which the shader draws in the map's missing colour. */
#define GV_MISSING (-1.0f)
float gv_scale_map(const gv_scale *sc, double v);

#endif
