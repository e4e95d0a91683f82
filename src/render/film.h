/* The frame of the paper's Movies S1 and S2 (and Fig. 3): the 2D film from x = 0 to L
 * across; the gel (0 < z < 1 H, linear) in the lower half of the plot and the supernatant
 * (1 H < z < 1 H + alpha, compressed logarithmically) in the upper half; the gel drawn as
 * its mesh moved by u; a colour map per region; red streamlines of the lab-frame flow with
 * arrowheads; axes, colour bars and the time as title. Builds a gv_canvas, no GL. */
#ifndef GV_FILM_H
#define GV_FILM_H

#include "canvas.h"
#include "gel_fields.h"
#include "gel_config.h"

typedef struct {
    int gel_field, sup_field;       /* gel_render_field */
    double exaggerate;              /* on u */
    gv_scale scale[GEL_RFIELD_COUNT];
    double alpha;                   /* supernatant height, H */
    double spacing;                 /* between streamlines, fraction of the plot height */
} gv_film_style;

/* The style of cfg's render.* keys, with each field's range from the model (b and c up to
 * phi_star/2, a up to the larger phi_i, speed on render.speed_min..max, the pressure
 * +-1 pbar around its value at t = 0). */
void gv_film_style_from_config(const gel_config *cfg, gv_film_style *st);

typedef struct {
    float plot[4];     /* x0, y0 (top), x1, y1 (bottom) */
    float ymid;        /* z = 1 H: the gel below, the supernatant above */
    float sup_bar[4], gel_bar[4];
} gv_film_layout;

void gv_film_layout_get(const gv_canvas *c, int w, int h, const gv_film_style *st,
                        gv_film_layout *l);
/* Fills c (cleared first) for the fields f; GEL_ENOMEM if memory ran out. */
gel_status gv_film_build(gv_canvas *c, int w, int h, const gel_fields *f,
                         const gv_film_style *st, gel_error *err);

/* Field names for colour-bar labels, and their symbols for small frames. */
const char *gv_field_label(int field);
const char *gv_field_symbol(int field);
gv_cmap_id gv_field_cmap(int field);

#endif
